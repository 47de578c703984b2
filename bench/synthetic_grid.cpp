#include "bench/synthetic_grid.h"

#include <algorithm>
#include <random>

namespace slamr::bench {
namespace {
constexpr int kRoom_cells = 120;  // 6 m rooms at 5 cm
constexpr int kWall_cells = 3;
constexpr int kDoor_cells = 20;

void set(GridSnapshot& grid, int col, int row, std::uint16_t value) {
  if (col < 0 || row < 0 || col >= grid.width_cells || row >= grid.height_cells) return;
  grid.cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(grid.width_cells) + static_cast<std::size_t>(col)] = value;
}

bool onWall(int along, int across) {
  const int in_room = across % kRoom_cells;
  const bool door = along % kRoom_cells > kRoom_cells / 2 - kDoor_cells / 2 &&
                    along % kRoom_cells < kRoom_cells / 2 + kDoor_cells / 2;
  return in_room < kWall_cells && !door;
}
}  // namespace

std::shared_ptr<GridSnapshot> makeSyntheticGrid(int side_cells, double resolution_m) {
  auto grid = std::make_shared<GridSnapshot>();
  grid->width_cells = grid->height_cells = side_cells;
  grid->resolution_m = resolution_m;
  grid->origin_x_m = grid->origin_y_m = -0.5 * side_cells * resolution_m;
  grid->cells.assign(static_cast<std::size_t>(side_cells) * static_cast<std::size_t>(side_cells), GridSnapshot::kUnknown);
  std::mt19937 random(7);
  std::uniform_int_distribution<int> speckle(0, 12000);
  const int margin = side_cells / 20;  // the unknown border all round
  for (int row = margin; row < side_cells - margin; ++row) {
    for (int col = margin; col < side_cells - margin; ++col) {
      const int c = col - margin, r = row - margin;
      const bool wall = onWall(c, r) || onWall(r, c);
      set(*grid, col, row, wall ? std::uint16_t(speckle(random) / 8) : std::uint16_t(65535 - speckle(random)));
    }
  }
  return grid;
}

std::shared_ptr<GridSnapshot> withSmallChange(const GridSnapshot& grid, int col, int row) {
  auto next = std::make_shared<GridSnapshot>(grid);
  for (int i = 0; i < 40; ++i)
    for (int t = 0; t < kWall_cells; ++t) set(*next, col + i, row + t, GridSnapshot::kOccupied);
  return next;
}

}  // namespace slamr::bench
