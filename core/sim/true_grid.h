#pragma once
// The true world as an occupancy grid: what a perfect map would hold. Benchmarks and tests plan on it (the
// shortest collision-free path) and measure coverage against it; nothing in the simulator's own loop reads it.
#include "core/sim/world.h"
#include "core/types/grid_snapshot.h"

namespace slamr::sim {

struct TrueGridOptions {
  double resolution_m = 0.05;
  double border_m = 0.5;  // free cells kept around the world's extent, so the walls are inside the grid
};

// Cells whose centre lies within half a cell diagonal of a surface (or inside a box or cylinder) are occupied
// (GridSnapshot::kOccupied), every other cell free (kFree): nothing is unknown. World frame; row 0 is the lowest y.
GridSnapshot trueOccupancyGrid(const World& world, const TrueGridOptions& options = {});

}  // namespace slamr::sim
