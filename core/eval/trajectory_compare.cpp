#include "core/eval/trajectory_compare.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace slamr {

// A continued run has a clock of its own (a simulator's, or a device's restarted), so one time can occur once per
// run: the k-th pose at a time in `a` pairs with the k-th pose at that time in `b`, which keeps the runs apart.
TrajectoryDifference compareByTime(const std::vector<std::pair<double, Pose2D>>& a,
                                   const std::vector<std::pair<double, Pose2D>>& b) {
  std::map<double, std::vector<Pose2D>> by_time;
  for (const auto& [time_s, pose] : b) by_time[time_s].push_back(pose);
  std::map<double, std::size_t> seen;  // poses of `a` at each time so far
  TrajectoryDifference d;
  for (const auto& [time_s, pose] : a) {
    const std::size_t occurrence = seen[time_s]++;
    const auto it = by_time.find(time_s);
    if (it == by_time.end() || occurrence >= it->second.size()) continue;
    const Pose2D& other = it->second[occurrence];
    ++d.matched;
    d.max_position_m = std::max(d.max_position_m, std::hypot(pose.x_m - other.x_m, pose.y_m - other.y_m));
    d.max_heading_rad = std::max(d.max_heading_rad, std::abs(normalizeAngle(pose.heading_rad - other.heading_rad)));
  }
  return d;
}

}  // namespace slamr
