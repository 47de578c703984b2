#include "core/render/layout/crop_box.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace slamr::render {

namespace {

// Grows box to hold (col, row).
void include(CellBox& box, bool& any, int col, int row) {
  if (!any) {
    box = {col, col + 1, row, row + 1};
    any = true;
    return;
  }
  box.col_begin = std::min(box.col_begin, col);
  box.col_end = std::max(box.col_end, col + 1);
  box.row_begin = std::min(box.row_begin, row);
  box.row_end = std::max(box.row_end, row + 1);
}

}  // namespace

bool isKnownCell(std::uint16_t cell) { return std::abs(int(cell) - int(GridSnapshot::kUnknown)) > kKnownCellTolerance; }

std::optional<CellBox> knownCellBox(const GridSnapshot& grid, const std::vector<Pose2D>& points, double margin_m) {
  const bool valid = grid.width_cells > 0 && grid.height_cells > 0 && grid.resolution_m > 0.0 &&
                     grid.cells.size() == std::size_t(grid.width_cells) * std::size_t(grid.height_cells);
  if (!valid) return std::nullopt;
  CellBox box;
  bool any = false;
  for (int row = 0; row < grid.height_cells; ++row)
    for (int col = 0; col < grid.width_cells; ++col)
      if (isKnownCell(grid.at(col, row))) include(box, any, col, row);
  for (const Pose2D& p : points) {
    const double col = std::floor((p.x_m - grid.origin_x_m) / grid.resolution_m);
    const double row = std::floor((p.y_m - grid.origin_y_m) / grid.resolution_m);
    // Only points on the grid: a stray pose kilometres away must not shrink the map to a dot.
    const bool on_grid = col >= 0 && row >= 0 && col < grid.width_cells && row < grid.height_cells;
    if (on_grid) include(box, any, int(col), int(row));
  }
  if (!any) return std::nullopt;
  const int margin = std::max(0, int(std::ceil(margin_m / grid.resolution_m - 1e-9)));
  return CellBox{box.col_begin - margin, box.col_end + margin, box.row_begin - margin, box.row_end + margin};
}

}  // namespace slamr::render
