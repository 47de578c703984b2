#pragma once
// Path distances from one cell to every cell it can reach over traversable cells (8-connected, no corner
// cutting): what frontiers are scored by. Dial's algorithm with buckets narrower than a step, so exact.
#include <limits>
#include <vector>

#include "core/nav/cost_map.h"

namespace slamr::nav {

struct DistanceField {
  static constexpr float kUnreached = std::numeric_limits<float>::infinity();
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  std::vector<float> distance_cells;  // kUnreached where no path

  double distance_m(int col, int row) const {
    return distance_cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col)] *
           resolution_m;
  }
  bool reached(int col, int row) const {
    return distance_cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col)] !=
           kUnreached;
  }
};

// From the world point (x_m, y_m). A start in an inflated or unknown cell is seeded at the traversable cells
// within escape_radius_m instead (the robot may stand close to a wall); an empty field when there are none.
DistanceField pathDistances(const CostMap& map, double x_m, double y_m, double escape_radius_m = 0.5);

}  // namespace slamr::nav
