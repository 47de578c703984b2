#include "core/nav/frontiers.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "core/nav/distance_field.h"
#include "core/nav/frontier_watch.h"
#include "core/nav/line_of_sight.h"

namespace slamr::nav {

bool isFrontierCell(const CostMap& map, int col, int row) {
  if (map.cellClass(col, row) != CellClass::Free) return false;
  constexpr int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int c = col + dx[k], r = row + dy[k];
    if (map.contains(c, r) && map.cellClass(c, r) == CellClass::Unknown) return true;
  }
  return false;
}

namespace {

struct Cluster {
  std::vector<std::pair<int, int>> cells;
};

std::vector<Cluster> clusterFrontierCells(const CostMap& map, const FrontierWatch* watch) {
  std::vector<std::uint8_t> state(static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height()), 0);
  for (int row = 0; row < map.height(); ++row)
    for (int col = 0; col < map.width(); ++col)
      if (isFrontierCell(map, col, row) && !(watch && watch->retired(map, col, row))) state[map.index(col, row)] = 1;
  std::vector<Cluster> clusters;
  for (int row = 0; row < map.height(); ++row)
    for (int col = 0; col < map.width(); ++col) {
      if (state[map.index(col, row)] != 1) continue;
      Cluster cluster;
      std::deque<std::pair<int, int>> open{{col, row}};
      state[map.index(col, row)] = 2;
      while (!open.empty()) {
        const auto [c, r] = open.front();
        open.pop_front();
        cluster.cells.push_back({c, r});
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (map.contains(c + dx, r + dy) && state[map.index(c + dx, r + dy)] == 1) {
              state[map.index(c + dx, r + dy)] = 2;
              open.push_back({c + dx, r + dy});
            }
      }
      clusters.push_back(std::move(cluster));
    }
  return clusters;
}

// The reached cell nearest the centroid among the cluster's cells and the cells within the search radius of
// them (frontier cells beside a wall lie in its inflation), from which the frontier cell is in sight: the free
// band the laser leaves behind a wall has cells within the radius on the room's side, yet standing there shows
// nothing beyond the wall, and explore toured those bands until its timeout.
bool chooseGoal(const CostMap& map, const DistanceField& field, const Cluster& cluster, double radius_m, Frontier& f) {
  const int reach = static_cast<int>(std::ceil(radius_m / map.resolution_m()));
  double best = 1e300;
  const int step = std::max(1, static_cast<int>(cluster.cells.size() / 64));  // a long frontier: sample it
  for (std::size_t k = 0; k < cluster.cells.size(); k += static_cast<std::size_t>(step)) {
    const auto [c0, r0] = cluster.cells[k];
    for (int r = r0 - reach; r <= r0 + reach; ++r)
      for (int c = c0 - reach; c <= c0 + reach; ++c) {
        if (!map.contains(c, r) || !field.reached(c, r) || std::hypot(c - c0, r - r0) > reach) continue;
        double x = 0.0, y = 0.0;
        map.cellCentre(c, r, x, y);
        const double d = std::hypot(x - f.centroid_x_m, y - f.centroid_y_m);
        if (d < best && inSight(map, c, r, c0, r0)) {
          best = d;
          f.goal_x_m = x;
          f.goal_y_m = y;
          f.path_distance_m = field.distance_m(c, r);
        }
      }
  }
  return best < 1e300;
}

// Breadth-first through unknown cells from those beside the cluster, 4-connected, never into an occupied cell,
// out to the radius (in steps): the area that standing at the frontier could reveal. Stops counting at the cap
// (enough to be worth it) so a frontier onto a large unknown region costs little.
double informationGain_m2(const CostMap& map, const Cluster& cluster, double radius_m, double cap_m2) {
  constexpr int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  const double cell_m2 = map.resolution_m() * map.resolution_m();
  const int max_steps = static_cast<int>(std::ceil(radius_m / map.resolution_m()));
  const std::size_t cap = static_cast<std::size_t>(cap_m2 / cell_m2) + 1;
  std::unordered_map<std::size_t, int> steps;  // cell index -> steps from the frontier
  std::deque<std::pair<int, int>> open;
  for (const auto& [c, r] : cluster.cells)
    for (int k = 0; k < 4; ++k) {
      const int nc = c + dx[k], nr = r + dy[k];
      if (map.contains(nc, nr) && map.cellClass(nc, nr) == CellClass::Unknown &&
          steps.emplace(map.index(nc, nr), 1).second)
        open.push_back({nc, nr});
    }
  while (!open.empty() && steps.size() < cap) {
    const auto [c, r] = open.front();
    open.pop_front();
    const int here = steps[map.index(c, r)];
    if (here >= max_steps) continue;
    for (int k = 0; k < 4; ++k) {
      const int nc = c + dx[k], nr = r + dy[k];
      if (!map.contains(nc, nr) || map.cellClass(nc, nr) != CellClass::Unknown) continue;
      if (steps.emplace(map.index(nc, nr), here + 1).second) open.push_back({nc, nr});
    }
  }
  return static_cast<double>(steps.size()) * cell_m2;
}

// The cluster's cells within the view radius of the goal and in sight of it: what standing there shows.
Cluster cellsSeenFromGoal(const CostMap& map, const Cluster& cluster, const Frontier& f, double view_radius_m) {
  Cluster seen;
  int gc = 0, gr = 0;
  if (!map.worldToCell(f.goal_x_m, f.goal_y_m, gc, gr)) return seen;
  const double reach = view_radius_m / map.resolution_m();
  for (const auto& [c, r] : cluster.cells)
    if (std::hypot(c - gc, r - gr) <= reach && inSight(map, gc, gr, c, r)) seen.cells.push_back({c, r});
  return seen;
}

}  // namespace

std::vector<Frontier> findFrontiers(const CostMap& map, const Pose2D& robot, const FrontierOptions& options,
                                    const FrontierWatch* watch) {
  const DistanceField field = pathDistances(map, robot.x_m, robot.y_m);
  std::vector<Frontier> out;
  for (const Cluster& cluster : clusterFrontierCells(map, watch)) {
    if (static_cast<int>(cluster.cells.size()) < options.min_cells ||
        static_cast<double>(cluster.cells.size()) * map.resolution_m() < options.min_size_m)
      continue;
    Frontier f;
    for (const auto& [c, r] : cluster.cells) {
      double x = 0.0, y = 0.0;
      map.cellCentre(c, r, x, y);
      f.centroid_x_m += x / static_cast<double>(cluster.cells.size());
      f.centroid_y_m += y / static_cast<double>(cluster.cells.size());
    }
    if (!chooseGoal(map, field, cluster, options.goal_search_radius_m, f)) continue;
    // Size and gain of what the goal sees, not of the whole cluster.
    const Cluster seen = cellsSeenFromGoal(map, cluster, f, options.view_radius_m);
    f.cells = static_cast<int>(seen.cells.size());
    f.size_m = f.cells * map.resolution_m();
    if (f.cells < options.min_cells || f.size_m < options.min_size_m) continue;
    f.gain_m2 = informationGain_m2(map, seen, options.gain_radius_m, options.min_gain_m2);
    if (f.gain_m2 < options.min_gain_m2) continue;
    f.score = options.size_weight * f.size_m - options.distance_weight * f.path_distance_m;
    out.push_back(f);
  }
  std::sort(out.begin(), out.end(), [](const Frontier& a, const Frontier& b) { return a.score > b.score; });
  return out;
}

}  // namespace slamr::nav
