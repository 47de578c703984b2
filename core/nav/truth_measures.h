#pragma once
// Navigation measured against a true map (an occupancy grid with nothing unknown, e.g. the simulator's world
// rasterised by core/sim/true_grid.h): the shortest collision-free path a run is compared with, and how much of
// the floor the robot could reach its own map has seen. For benchmarks and tests; the navigator never reads them.
#include <optional>

#include "core/common/pose2d.h"
#include "core/nav/cost_map.h"
#include "core/types/grid_snapshot.h"

namespace slamr::nav {

// Length of the shortest path for a round body of robot_radius_m between two points of the true grid: optimal
// A* (no heuristic weight, no coarse blocks), no extra cost near obstacles, no margin beyond the radius.
// nullopt when there is none (either end inside an obstacle, or cut off).
std::optional<double> shortestPathLength_m(const GridSnapshot& true_grid, double start_x_m, double start_y_m,
                                           double goal_x_m, double goal_y_m, double robot_radius_m = 0.26);

struct Coverage {
  int reachable_cells = 0;  // true-grid cells the robot's centre can reach from the start
  int known_cells = 0;      // of those, the ones the map classifies free or occupied
  double fraction() const { return reachable_cells > 0 ? static_cast<double>(known_cells) / reachable_cells : 0.0; }
};

// The floor the robot's centre can reach from (start_x_m, start_y_m) on the true grid, keeping the navigator's
// clearance (options: radius + margin), and the share of it that `map` has classified. world_from_map takes a map
// point into the true grid's frame (the simulator: the robot's start pose, as the map frame starts there).
Coverage reachableCoverage(const GridSnapshot& true_grid, double start_x_m, double start_y_m, const GridSnapshot& map,
                           const Pose2D& world_from_map, const CostMapOptions& options = {});

}  // namespace slamr::nav
