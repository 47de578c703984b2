#include "core/nav/frontier_watch.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/nav/frontiers.h"
#include "core/nav/line_of_sight.h"

namespace slamr::nav {
namespace {

double wrapped(double angle_rad) { return std::remainder(angle_rad, 2.0 * std::numbers::pi); }

}  // namespace

void FrontierWatch::look(const CostMap& map, const Pose2D& robot, double dt_s) {
  int rc = 0, rr = 0;
  if (dt_s <= 0.0 || !map.worldToCell(robot.x_m, robot.y_m, rc, rr)) return;
  const double add_s = std::min(dt_s, m_options.max_look_s);
  const int reach = static_cast<int>(std::ceil(m_options.radius_m / map.resolution_m()));
  for (int r = rr - reach; r <= rr + reach; ++r)
    for (int c = rc - reach; c <= rc + reach; ++c) {
      if (!map.contains(c, r) || std::hypot(c - rc, r - rr) > reach || !isFrontierCell(map, c, r)) continue;
      double x = 0.0, y = 0.0;
      map.cellCentre(c, r, x, y);
      const double bearing = wrapped(std::atan2(y - robot.y_m, x - robot.x_m) - robot.heading_rad);
      if (std::abs(bearing) > m_options.half_fov_rad || !unknownNeighbourInSight(map, rc, rr, c, r)) continue;
      m_watched_s[key(map, c, r)] += add_s;
    }
}

bool FrontierWatch::retired(const CostMap& map, int col, int row) const {
  return watched_s(map, col, row) >= m_options.retire_after_s;
}

double FrontierWatch::watched_s(const CostMap& map, int col, int row) const {
  const auto it = m_watched_s.find(key(map, col, row));
  return it == m_watched_s.end() ? 0.0 : it->second;
}

// The laser would have had to cross no occupied cell to reach the unknown beyond the frontier cell.
bool FrontierWatch::unknownNeighbourInSight(const CostMap& map, int robot_col, int robot_row, int col, int row) const {
  constexpr int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int c = col + dx[k], r = row + dy[k];
    if (map.contains(c, r) && map.cellClass(c, r) == CellClass::Unknown && inSight(map, robot_col, robot_row, c, r))
      return true;
  }
  return false;
}

std::int64_t FrontierWatch::key(const CostMap& map, int col, int row) {
  double x = 0.0, y = 0.0;
  map.cellCentre(col, row, x, y);
  const auto ix = static_cast<std::int64_t>(std::floor(x / map.resolution_m()));
  const auto iy = static_cast<std::int64_t>(std::floor(y / map.resolution_m()));
  return (ix << 32) ^ (iy & 0xffffffff);
}

}  // namespace slamr::nav
