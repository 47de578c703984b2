#pragma once
// The timestamped measurements every source produces (CARMEN logs, live devices, the simulator)
// and the estimator consumes. Times are host seconds (`time_s`); a device's own clock is kept apart.
#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "core/common/pose2d.h"

namespace slamr {

struct LaserScan {
  double time_s = 0.0;  // host timestamp (CARMEN ipc_timestamp, or arrival time for live devices)
  double sensor_time_s = std::numeric_limits<double>::quiet_NaN();  // device clock, NaN when unknown
  double angle_min_rad = 0.0;                                       // bearing of ranges_m[0] in the laser frame
  double angle_increment_rad = 0.0;                                 // bearing step between consecutive ranges
  float range_min_m = 0.0f;                                         // readings below are invalid
  float range_max_m = 0.0f;                                         // readings at or above are "no return"
  // <= 0 or < range_min: no return, no information (devices report their error codes as 0);
  // >= range_max: no echo within range (clears free space). NaN/inf are bad values, never a
  // convention: the estimator's input guard warns about them, counts them and ignores those beams.
  std::vector<float> ranges_m;
  Pose2D laser_offset;        // laser mount in the robot frame
  bool has_odometry = false;  // true when odometry_pose was sampled with the scan
  Pose2D odometry_pose;       // robot odometry at time_s (CARMEN FLASER's second triple)

  bool isHit(std::size_t i) const {
    const float r = ranges_m[i];
    return std::isfinite(r) && r > 0.0f && r >= range_min_m && r < range_max_m;
  }
  double bearing_rad(std::size_t i) const { return angle_min_rad + angle_increment_rad * static_cast<double>(i); }
};

struct OdometryReading {
  double time_s = 0.0;
  Pose2D pose;  // integrated wheel odometry, odometry frame
  double linear_velocity_mps = 0.0;
  double angular_velocity_radps = 0.0;
};

struct TagRead {
  double time_s = 0.0;
  std::string tag_id;   // as the reader reports it (ID-12: 10 hex digits)
  bool reread = false;  // the same tag, still in the field, reported again
};

using Measurement = std::variant<LaserScan, OdometryReading, TagRead>;

inline double measurementTime_s(const Measurement& m) {
  return std::visit([](const auto& v) { return v.time_s; }, m);
}

}  // namespace slamr
