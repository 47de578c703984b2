#pragma once
// The runner's trajectory in the form every output of the command line writes.
#include <utility>
#include <vector>

#include "core/io/trajectory_io.h"

namespace slamr::cli {

std::vector<TimedPose> timedPoses(const std::vector<std::pair<double, Pose2D>>& poses);

}  // namespace slamr::cli
