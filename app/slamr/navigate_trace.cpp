#include "app/slamr/navigate_trace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace slamr::cli {

double scanAhead_m(const LaserScan& scan) {
  constexpr double kHalfCone_rad = 60.0 * std::numbers::pi / 180.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i)
    if (scan.isHit(i) && std::abs(scan.bearing_rad(i)) <= kHalfCone_rad)
      nearest = std::min(nearest, static_cast<double>(scan.ranges_m[i]));
  return nearest;
}

void NavTrace::add(const TraceStep& s, const LaserScan* scan) {
  char line[400];
  std::snprintf(line, sizeof line,
                "%.2f %.3f %.3f %.3f %.3f %.3f %.3f %s %.3f %.3f %d %.3f %.3f %.3f %.3f %.3f %.3f %.3f %d\n", s.time_s,
                s.true_pose.x_m, s.true_pose.y_m, s.true_pose.heading_rad, s.estimate.x_m, s.estimate.y_m,
                s.estimate.heading_rad, std::string(nav::toString(s.out.state)).c_str(), s.out.command.linear_mps,
                s.out.command.angular_radps, s.out.safety_limited ? 1 : 0, s.real_linear_mps, s.real_angular_radps,
                s.true_clearance_m, scan ? scanAhead_m(*scan) : -1.0, s.out.free_distance_m,
                s.target ? s.target->x_m : 0.0, s.target ? s.target->y_m : 0.0, s.frontiers);
  m_text += line;
}

}  // namespace slamr::cli
