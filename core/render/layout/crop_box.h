#pragma once
// Which part of the grid a picture shows: the cells that were ever observed (not unknown), grown by a margin,
// so a 5 m room mapped on a 20 m grid fills the picture instead of a fifth of it.
#include <optional>
#include <vector>

#include "core/common/pose2d.h"
#include "core/types/grid_snapshot.h"

namespace slamr::render {

// A range of grid cells, [col_begin, col_end) x [row_begin, row_end); grid rows, so row 0 is the lowest y.
struct CellBox {
  int col_begin = 0;
  int col_end = 0;
  int row_begin = 0;
  int row_end = 0;
  int widthCells() const { return col_end - col_begin; }
  int heightCells() const { return row_end - row_begin; }
  bool empty() const { return col_end <= col_begin || row_end <= row_begin; }
  bool operator==(const CellBox&) const = default;
};

// A cell counts as known once its value left the unknown midpoint by more than this (tinySLAM's updates move
// cells by thousands; a few units are rounding, not an observation).
constexpr int kKnownCellTolerance = 256;

bool isKnownCell(std::uint16_t cell);

// The smallest box holding every known cell and every point given (trajectory, tags; world metres), grown by
// margin_m on each side. It may reach past the grid: the picture shows unknown there. nullopt when the grid has
// no known cell and no point falls on it.
std::optional<CellBox> knownCellBox(const GridSnapshot& grid, const std::vector<Pose2D>& points, double margin_m);

}  // namespace slamr::render
