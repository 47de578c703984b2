#pragma once
// An immutable copy of the occupancy grid, handed to exporters and to the GUI.
#include <cstdint>
#include <vector>

namespace slamr {

// Cell values follow tinySLAM: 0 is certainly occupied, 65535 certainly free, the midpoint unknown.
struct GridSnapshot {
  static constexpr std::uint16_t kOccupied = 0;
  static constexpr std::uint16_t kFree = 65535;
  static constexpr std::uint16_t kUnknown = 32768;

  int width_cells = 0;
  int height_cells = 0;
  double resolution_m = 0.05;
  double origin_x_m = 0.0;           // world x of the lower-left corner of cell (0, 0)
  double origin_y_m = 0.0;           // world y of that corner; row 0 is the lowest y
  std::vector<std::uint16_t> cells;  // row-major, width_cells * height_cells

  std::uint16_t at(int col, int row) const {
    return cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(width_cells) + static_cast<std::size_t>(col)];
  }
  // Probability that the cell is occupied, in [0, 1].
  double occupancy(int col, int row) const { return 1.0 - at(col, row) / 65535.0; }
};

}  // namespace slamr
