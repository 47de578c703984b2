#pragma once
// Grids for navigation tests: a free (or unknown) field, then walls, boxes and unknown patches painted in
// world metres. Header-only test helper.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/types/grid_snapshot.h"

namespace slamr::nav::testing {

inline GridSnapshot makeGrid(int width_cells, int height_cells, double resolution_m,
                             std::uint16_t fill = GridSnapshot::kFree) {
  GridSnapshot grid;
  grid.width_cells = width_cells;
  grid.height_cells = height_cells;
  grid.resolution_m = resolution_m;
  grid.cells.assign(static_cast<std::size_t>(width_cells) * static_cast<std::size_t>(height_cells), fill);
  return grid;
}

inline void setCell(GridSnapshot& grid, int col, int row, std::uint16_t value) {
  if (col < 0 || row < 0 || col >= grid.width_cells || row >= grid.height_cells) return;
  grid.cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(grid.width_cells) +
             static_cast<std::size_t>(col)] = value;
}

// Every cell that overlaps [x0, x1] x [y0, y1] (metres) gets value: a wall at x = 5.0 paints the column 5.0..5.1.
inline void paintBox(GridSnapshot& grid, double x0_m, double y0_m, double x1_m, double y1_m, std::uint16_t value) {
  const auto cell = [&](double v, double origin) { return static_cast<int>(std::floor((v - origin) / grid.resolution_m)); };
  const int col0 = std::max(0, cell(x0_m, grid.origin_x_m)), col1 = std::min(grid.width_cells - 1, cell(x1_m, grid.origin_x_m));
  const int row0 = std::max(0, cell(y0_m, grid.origin_y_m)), row1 = std::min(grid.height_cells - 1, cell(y1_m, grid.origin_y_m));
  for (int row = row0; row <= row1; ++row)
    for (int col = col0; col <= col1; ++col) setCell(grid, col, row, value);
}

inline void paintOccupied(GridSnapshot& grid, double x0_m, double y0_m, double x1_m, double y1_m) {
  paintBox(grid, x0_m, y0_m, x1_m, y1_m, GridSnapshot::kOccupied);
}

// A closed room: walls one cell thick along the border of the grid.
inline void paintBorderWalls(GridSnapshot& grid) {
  for (int col = 0; col < grid.width_cells; ++col) {
    setCell(grid, col, 0, GridSnapshot::kOccupied);
    setCell(grid, col, grid.height_cells - 1, GridSnapshot::kOccupied);
  }
  for (int row = 0; row < grid.height_cells; ++row) {
    setCell(grid, 0, row, GridSnapshot::kOccupied);
    setCell(grid, grid.width_cells - 1, row, GridSnapshot::kOccupied);
  }
}

}  // namespace slamr::nav::testing
