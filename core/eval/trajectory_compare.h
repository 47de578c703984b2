#pragma once
// How far two runs over the same measurements are apart, pose by pose: the live trajectory against the rebuild of
// its session or `slamr map` of its recording. Poses are paired by their time (the scan's), so one run may be
// longer than the other (a session saved before the last scans came); no alignment: the same data must give the
// same poses in the same frame.
#include <cstddef>
#include <utility>
#include <vector>

#include "core/common/pose2d.h"

namespace slamr {

struct TrajectoryDifference {
  std::size_t matched = 0;  // poses with the same time in both
  double max_position_m = 0.0;
  double max_heading_rad = 0.0;
  bool within(double position_m, double heading_rad) const {
    return matched > 0 && max_position_m <= position_m && max_heading_rad <= heading_rad;
  }
};

// The tolerance that issue-level claims use: 1 mm and 0.05 degrees at every pose.
inline constexpr double kSameRunPosition_m = 0.001;
inline constexpr double kSameRunHeading_rad = 0.05 * 3.14159265358979323846 / 180.0;

TrajectoryDifference compareByTime(const std::vector<std::pair<double, Pose2D>>& a,
                                   const std::vector<std::pair<double, Pose2D>>& b);

}  // namespace slamr
