#pragma once
// A synthetic occupancy grid shaped like a mapped building: unknown all round, a large free floor
// cut into rooms by walls with doors, speckled free-space values as tinySLAM leaves them.
#include <memory>

#include "core/types/grid_snapshot.h"

namespace slamr::bench {

std::shared_ptr<GridSnapshot> makeSyntheticGrid(int side_cells, double resolution_m);

// A copy of `grid` with a short new wall (a few dozen cells) drawn near cell (col, row): what one
// scan adds between two snapshots.
std::shared_ptr<GridSnapshot> withSmallChange(const GridSnapshot& grid, int col, int row);

}  // namespace slamr::bench
