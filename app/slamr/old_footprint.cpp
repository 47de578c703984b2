#include "app/slamr/old_footprint.h"

#include <algorithm>
#include <cmath>

#include "core/sim/world_geometry.h"

namespace slamr::cli {

namespace {

// The object alone, so its clearance says how far a point is inside it (negative) or outside it.
sim::World onlyObject(const sim::WorldObject& object) {
  sim::World w;
  w.objects.push_back(object);
  return w;
}

double reach_m(const sim::WorldObject& o) {
  return o.shape == sim::ShapeKind::Cylinder ? o.radius_m : 0.5 * std::hypot(o.width_m, o.height_m);
}

}  // namespace

OldFootprintCells oldFootprintCells(const GridSnapshot& map, const Pose2D& map_to_world,
                                    const sim::WorldObject& old_place, const sim::World& now,
                                    const OldFootprintOptions& options) {
  const sim::WorldGeometry old_geometry(onlyObject(old_place)), now_geometry(now);
  const Pose2D centre_map = map_to_world.inverse() * Pose2D{old_place.centre.x_m, old_place.centre.y_m, 0.0};
  const double reach = reach_m(old_place) + options.face_band_m + map.resolution_m;
  const int lo_col =
      std::max(0, static_cast<int>(std::floor((centre_map.x_m - reach - map.origin_x_m) / map.resolution_m)));
  const int lo_row =
      std::max(0, static_cast<int>(std::floor((centre_map.y_m - reach - map.origin_y_m) / map.resolution_m)));
  const int hi_col =
      std::min(map.width_cells - 1,
               static_cast<int>(std::floor((centre_map.x_m + reach - map.origin_x_m) / map.resolution_m)));
  const int hi_row =
      std::min(map.height_cells - 1,
               static_cast<int>(std::floor((centre_map.y_m + reach - map.origin_y_m) / map.resolution_m)));
  OldFootprintCells out;
  for (int row = lo_row; row <= hi_row; ++row) {
    for (int col = lo_col; col <= hi_col; ++col) {
      const Pose2D cell_map{map.origin_x_m + (col + 0.5) * map.resolution_m,
                            map.origin_y_m + (row + 0.5) * map.resolution_m, 0.0};
      const Pose2D w = map_to_world * cell_map;
      if (old_geometry.clearance_m({w.x_m, w.y_m}) > options.face_band_m) continue;
      if (now_geometry.clearance_m({w.x_m, w.y_m}) < options.clear_of_now_m) continue;
      ++out.cells;
      const double occupancy = map.occupancy(col, row);
      if (occupancy < options.free_below_occupancy) ++out.free;
      if (occupancy > options.obstacle_above_occupancy) ++out.obstacle;
    }
  }
  return out;
}

}  // namespace slamr::cli
