#pragma once
// Binary PGM (P5), 8-bit: the image format ROS map_server reads. Parsing is strict and bounded,
// so a damaged session file gives an error naming the byte offset, never a crash.
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

#include "core/common/result.h"

namespace slamr {

// grey must be CV_8UC1. comment (one line, may be empty) goes after the magic as "# comment".
std::string encodePgm(const cv::Mat& grey, std::string_view comment);

// Accepts P5 with maxval <= 255 (values are rescaled to 0..255 when maxval < 255). `source` names the
// file in error messages.
Result<cv::Mat> decodePgm(std::string_view bytes, const std::string& source);

}  // namespace slamr
