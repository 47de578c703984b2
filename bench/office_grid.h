#pragma once
// A synthetic mapped office floor for the navigation benchmarks: a lattice of corridors, rooms opening onto them
// through narrow doors, desks and cabinets inside the rooms, unknown space all round and in a few unmapped rooms,
// and speckled cell values as tinySLAM leaves them.
#include "core/types/grid_snapshot.h"

namespace slamr::bench {

GridSnapshot makeOfficeGrid(int side_cells, double resolution_m);

}  // namespace slamr::bench
