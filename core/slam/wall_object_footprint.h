#pragma once
// An object standing against a wall (or in a corner) merges with the wall in the grid, so no bounded blob holds it.
// Here the wall lines are found and dropped, and the object is what protrudes from them: its front face and sides
// give its extent along the wall, the wall line its back, and the centre is the middle of that footprint.
#include <optional>

#include "core/common/pose2d.h"
#include "core/slam/occupancy_grid.h"

namespace slamr {

struct WallFootprintOptions {
  double window_m = 3.2;       // half-size of the square searched around the tag for the object and its walls
  double min_depth_m = 0.12;   // a wall line this far behind the front face, at least (past its blur)
  double max_depth_m = 2.5;    // and at most this far
  double wall_band_m = 0.035;  // cells this close to a wall line belong to the wall
  double touch_m = 0.07;       // an object's side this close to a side wall line stands against it
  int min_wall_cells = 12;     // a wall line is seen over at least this many cells
};

struct WallFootprint {
  double x_m = 0.0;
  double y_m = 0.0;
  double along_m = 0.0;  // extent along the wall
  double depth_m = 0.0;  // from the front face to the wall
  int walls = 0;         // wall lines dropped (1 against a wall, 2 in a corner)
  int cells = 0;         // obstacle cells left as the object
};

// seed: an obstacle cell of the object's front face near the tag; facing_rad: the direction from the reader
// towards the object (the reader faces the face it read). obstacle_below: cells under this value are obstacle.
// nullopt when no wall line stands behind the face (a plain wall, or a free object).
std::optional<WallFootprint> findWallFootprint(const OccupancyGrid& grid, int seed_col, int seed_row, double facing_rad,
                                               double obstacle_below, const WallFootprintOptions& options);

}  // namespace slamr
