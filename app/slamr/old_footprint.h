#pragma once
// Whether a carried object's old place is gone from the map (issue 18: "after at most three passes"). The cells
// that count are the ones the object covered (inside it or on its faces, where the laser's hits were) and that
// should now be free: far enough from every surface of the world as it is now, so the wall the object stood
// against, a neighbour or the object's own new place (a short carry along a wall can overlap the old one) never
// counts. Such a cell is gone when the map reads it free as the exported map does (map_server's free_thresh).
// Qt-free.
#include "core/common/pose2d.h"
#include "core/sim/world.h"
#include "core/types/grid_snapshot.h"

namespace slamr::cli {

struct OldFootprintOptions {
  double face_band_m = 0.03;               // a cell this close outside a face is still the face (its hits, their blur)
  double clear_of_now_m = 0.10;            // and it counts only this far from every surface of the world now
  double free_below_occupancy = 0.196;     // map_server's free_thresh: the exported map shows the cell free
  double obstacle_above_occupancy = 0.65;  // map_server's occupied_thresh: it still shows an obstacle
};

struct OldFootprintCells {
  int cells = 0;     // map cells of the old footprint that should read free now
  int free = 0;      // of those, read free
  int obstacle = 0;  // still read as an obstacle
  bool gone() const { return cells > 0 && free == cells; }
};

// old_place: the object where it stood (world frame); now: the world after the move; map_to_world: the map's frame
// into the world (the run's ATE alignment: truth ≈ map_to_world ⊕ estimate).
OldFootprintCells oldFootprintCells(const GridSnapshot& map, const Pose2D& map_to_world,
                                    const sim::WorldObject& old_place, const sim::World& now,
                                    const OldFootprintOptions& options = {});

}  // namespace slamr::cli
