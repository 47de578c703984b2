#pragma once
// The map's cells as a raw little-endian uint16 blob; the grid's geometry lives in its own columns.
#include <cstdint>
#include <span>
#include <vector>

#include "core/common/result.h"
#include "core/types/grid_snapshot.h"

namespace slamr {

std::vector<std::uint8_t> encodeGridCells(const GridSnapshot& grid);
// Fails when the blob does not hold exactly width * height cells.
Result<std::vector<std::uint16_t>> decodeGridCells(int width_cells, int height_cells, std::span<const std::uint8_t> blob);

}  // namespace slamr
