#include "core/sim/true_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/world_geometry.h"

namespace slamr::sim {

namespace {

struct Extent {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -std::numeric_limits<double>::infinity(), max_y = max_x;
  void add(double x, double y, double r = 0.0) {
    min_x = std::min(min_x, x - r), min_y = std::min(min_y, y - r);
    max_x = std::max(max_x, x + r), max_y = std::max(max_y, y + r);
  }
};

// Walls, objects (by their enclosing circle, rotation included) and the start.
Extent worldExtent(const World& world) {
  Extent e;
  e.add(world.start.x_m, world.start.y_m);
  for (const Wall& w : world.walls) e.add(w.a.x_m, w.a.y_m), e.add(w.b.x_m, w.b.y_m);
  for (const WorldObject& o : world.objects) {
    const double r = o.shape == ShapeKind::Cylinder ? o.radius_m : 0.5 * std::hypot(o.width_m, o.height_m);
    e.add(o.centre.x_m, o.centre.y_m, r);
  }
  return e;
}

}  // namespace

GridSnapshot trueOccupancyGrid(const World& world, const TrueGridOptions& options) {
  const Extent e = worldExtent(world);
  const double res = options.resolution_m;
  GridSnapshot grid;
  grid.resolution_m = res;
  grid.origin_x_m = std::floor((e.min_x - options.border_m) / res) * res;
  grid.origin_y_m = std::floor((e.min_y - options.border_m) / res) * res;
  grid.width_cells = static_cast<int>(std::ceil((e.max_x + options.border_m - grid.origin_x_m) / res));
  grid.height_cells = static_cast<int>(std::ceil((e.max_y + options.border_m - grid.origin_y_m) / res));
  grid.cells.assign(static_cast<std::size_t>(grid.width_cells) * static_cast<std::size_t>(grid.height_cells),
                    GridSnapshot::kFree);
  const WorldGeometry geometry(world);
  const double surface_within_m = 0.5 * std::sqrt(2.0) * res;  // a surface crossing the cell anywhere
  for (int row = 0; row < grid.height_cells; ++row)
    for (int col = 0; col < grid.width_cells; ++col) {
      const Vec2 centre{grid.origin_x_m + (col + 0.5) * res, grid.origin_y_m + (row + 0.5) * res};
      if (geometry.clearance_m(centre) < surface_within_m)
        grid.cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(grid.width_cells) +
                   static_cast<std::size_t>(col)] = GridSnapshot::kOccupied;
    }
  return grid;
}

}  // namespace slamr::sim
