#pragma once
// Parsers for single CARMEN log lines, already split into fields (fields[0] is the message name).
// Each returns an error text without the file:line place; the reader adds that.
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/pose2d.h"
#include "core/common/result.h"
#include "core/types/measurements.h"

namespace slamr {

// FLASER and ROBOTLASER1 share this shape once parsed.
struct CarmenLaserLine {
  std::vector<float> ranges_m;
  double start_angle_rad = 0.0;
  double angle_increment_rad = 0.0;
  double max_range_m = 0.0;  // what the format states or CARMEN guesses (80 m for FLASER)
  Pose2D laser_pose;         // first triple: the laser in the world (odometry) frame
  Pose2D robot_pose;         // second triple: robot odometry
  double ipc_time_s = 0.0;
  double logger_time_s = 0.0;
};

// CARMEN readlog.c's guesses for FLASER, which carries no angles: start -pi/2 and these.
double carmenGuessFov_rad(std::size_t beams);
double carmenGuessAngleIncrement_rad(std::size_t beams);
inline constexpr double kCarmenFlaserMaxRange_m = 80.0;

using Fields = std::span<const std::string_view>;

Result<CarmenLaserLine> parseFlaserFields(Fields fields, std::size_t max_beams);
Result<CarmenLaserLine> parseRobotLaserFields(Fields fields, std::size_t max_beams);
Result<OdometryReading> parseOdomFields(Fields fields);
Result<TagRead> parseRfidFields(Fields fields);
// PARAM name value [ipc_timestamp host logger_timestamp]
Result<std::pair<std::string, std::string>> parseParamFields(Fields fields);

}  // namespace slamr
