#include "core/nav/truth_measures.h"

#include <cmath>

#include "core/nav/distance_field.h"
#include "core/nav/global_planner.h"

namespace slamr::nav {

std::optional<double> shortestPathLength_m(const GridSnapshot& true_grid, double start_x_m, double start_y_m,
                                           double goal_x_m, double goal_y_m, double robot_radius_m) {
  CostMapOptions costs;
  costs.robot_radius_m = robot_radius_m;
  costs.inflation_margin_m = 0.0;
  auto map = CostMap::build(true_grid, costs);
  if (!map) return std::nullopt;
  // Length only: no penalty near walls, no weight, no coarse heuristic (which may overestimate), no escape.
  GlobalPlanner planner(
      {.cost_weight = 0.0, .escape_radius_m = 0.0, .coarse_heuristic = false, .heuristic_weight = 1.0});
  auto path = planner.plan(*map, start_x_m, start_y_m, goal_x_m, goal_y_m);
  if (!path) return std::nullopt;
  return path->length_m();
}

namespace {

bool known(const GridSnapshot& map, const Pose2D& map_point, const CostMapOptions& options) {
  const int col = static_cast<int>(std::floor((map_point.x_m - map.origin_x_m) / map.resolution_m));
  const int row = static_cast<int>(std::floor((map_point.y_m - map.origin_y_m) / map.resolution_m));
  if (col < 0 || row < 0 || col >= map.width_cells || row >= map.height_cells) return false;
  const std::uint16_t v = map.at(col, row);
  return v > options.free_above || v < options.occupied_below;
}

}  // namespace

Coverage reachableCoverage(const GridSnapshot& true_grid, double start_x_m, double start_y_m, const GridSnapshot& map,
                           const Pose2D& world_from_map, const CostMapOptions& options) {
  Coverage out;
  auto truth = CostMap::build(true_grid, options);
  if (!truth) return out;
  const DistanceField reach = pathDistances(*truth, start_x_m, start_y_m);
  if (reach.distance_cells.empty()) return out;
  const Pose2D map_from_world = world_from_map.inverse();
  for (int row = 0; row < truth->height(); ++row)
    for (int col = 0; col < truth->width(); ++col) {
      if (!reach.reached(col, row)) continue;
      ++out.reachable_cells;
      double x = 0.0, y = 0.0;
      truth->cellCentre(col, row, x, y);
      out.known_cells += known(map, map_from_world * Pose2D{x, y, 0.0}, options);
    }
  return out;
}

}  // namespace slamr::nav
