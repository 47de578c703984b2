#include "core/eval/trajectory_compare.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace slamr {

TrajectoryDifference compareByTime(const std::vector<std::pair<double, Pose2D>>& a,
                                   const std::vector<std::pair<double, Pose2D>>& b) {
  std::map<double, Pose2D> by_time(b.begin(), b.end());
  TrajectoryDifference d;
  for (const auto& [time_s, pose] : a) {
    const auto it = by_time.find(time_s);
    if (it == by_time.end()) continue;
    ++d.matched;
    d.max_position_m = std::max(d.max_position_m, std::hypot(pose.x_m - it->second.x_m, pose.y_m - it->second.y_m));
    d.max_heading_rad = std::max(d.max_heading_rad, std::abs(normalizeAngle(pose.heading_rad - it->second.heading_rad)));
  }
  return d;
}

}  // namespace slamr
