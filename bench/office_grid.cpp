#include "bench/office_grid.h"

#include <algorithm>
#include <random>

namespace slamr::bench {
namespace {

constexpr double kBlock_m = 20.0;     // corridor lattice pitch
constexpr double kCorridor_m = 2.4;   // corridor width
constexpr double kRoomWidth_m = 4.0;  // rooms along each corridor side
constexpr double kDoor_m = 0.9;
constexpr double kWall_m = 0.15;

class Painter {
 public:
  explicit Painter(GridSnapshot& grid) : m_grid(grid) {}
  int cells(double m) const { return static_cast<int>(m / m_grid.resolution_m + 0.5); }
  void box(int c0, int r0, int c1, int r1, std::uint16_t v) {
    c0 = std::max(c0, 0), r0 = std::max(r0, 0);
    c1 = std::min(c1, m_grid.width_cells - 1), r1 = std::min(r1, m_grid.height_cells - 1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        m_grid.cells[static_cast<std::size_t>(r) * static_cast<std::size_t>(m_grid.width_cells) + static_cast<std::size_t>(c)] = v;
  }

 private:
  GridSnapshot& m_grid;
};

// One block: a square of rooms bounded by corridors on its four sides. (c0, r0) is its lower-left corner.
void paintBlock(Painter& p, int c0, int r0, std::mt19937& rng) {
  const int block = p.cells(kBlock_m), corridor = p.cells(kCorridor_m), wall = p.cells(kWall_m);
  const int room = p.cells(kRoomWidth_m), door = p.cells(kDoor_m);
  const int in0 = c0 + corridor, in1 = c0 + block - 1;  // the block's interior, columns
  const int jn0 = r0 + corridor, jn1 = r0 + block - 1;  // rows
  const int mid = (jn0 + jn1) / 2;
  // Outer walls of the block, with a door into each room from the corridor below and above.
  p.box(in0, jn0, in1, jn0 + wall, GridSnapshot::kOccupied);
  p.box(in0, jn1 - wall, in1, jn1, GridSnapshot::kOccupied);
  p.box(in0, jn0, in0 + wall, jn1, GridSnapshot::kOccupied);
  p.box(in1 - wall, jn0, in1, jn1, GridSnapshot::kOccupied);
  p.box(in0, mid, in1, mid + wall, GridSnapshot::kOccupied);  // the back wall between the two rows of rooms
  std::uniform_int_distribution<int> offset(wall + 4, room - door - wall - 4);
  std::uniform_real_distribution<double> chance(0.0, 1.0);
  for (int rc = in0; rc + room <= in1; rc += room) {
    p.box(rc, jn0, rc + wall, jn1, GridSnapshot::kOccupied);  // partition
    const int d1 = rc + offset(rng), d2 = rc + offset(rng);
    p.box(d1, jn0, d1 + door, jn0 + wall, GridSnapshot::kFree);
    p.box(d2, jn1 - wall, d2 + door, jn1, GridSnapshot::kFree);
    // Some rooms also open into the room behind them.
    if (chance(rng) < 0.3) p.box(d1, mid, d1 + door, mid + wall, GridSnapshot::kFree);
    // A desk in each room, and now and then a room nobody has mapped yet.
    const int desk_c = rc + room / 2 - p.cells(0.6), desk_r1 = jn0 + (mid - jn0) / 2;
    p.box(desk_c, desk_r1, desk_c + p.cells(1.2), desk_r1 + p.cells(0.7), GridSnapshot::kOccupied);
    const int desk_r2 = mid + (jn1 - mid) / 2;
    p.box(desk_c, desk_r2, desk_c + p.cells(1.2), desk_r2 + p.cells(0.7), GridSnapshot::kOccupied);
    if (chance(rng) < 0.1) p.box(rc + wall + 1, mid + wall + 1, rc + room - 1, jn1 - wall - 1, GridSnapshot::kUnknown);
  }
}

// tinySLAM never leaves clean 0 / 65535: free cells a little below, walls a little above.
void speckle(GridSnapshot& grid, std::mt19937& rng) {
  std::uniform_int_distribution<int> noise(0, 9000);
  for (std::uint16_t& v : grid.cells) {
    if (v == GridSnapshot::kFree) v = static_cast<std::uint16_t>(65535 - noise(rng));
    else if (v == GridSnapshot::kOccupied) v = static_cast<std::uint16_t>(noise(rng) / 4);
  }
}

}  // namespace

GridSnapshot makeOfficeGrid(int side_cells, double resolution_m) {
  GridSnapshot grid;
  grid.width_cells = grid.height_cells = side_cells;
  grid.resolution_m = resolution_m;
  grid.cells.assign(static_cast<std::size_t>(side_cells) * static_cast<std::size_t>(side_cells), GridSnapshot::kUnknown);
  Painter p(grid);
  std::mt19937 rng(17);
  const int margin = side_cells / 40, block = p.cells(kBlock_m), corridor = p.cells(kCorridor_m);
  const int inner = side_cells - 2 * margin;
  p.box(margin, margin, margin + inner - 1, margin + inner - 1, GridSnapshot::kFree);
  for (int r0 = margin; r0 + block + corridor <= margin + inner; r0 += block)
    for (int c0 = margin; c0 + block + corridor <= margin + inner; c0 += block) paintBlock(p, c0, r0, rng);
  // The building's outer wall.
  const int wall = p.cells(kWall_m), last = margin + inner - 1;
  p.box(margin, margin, last, margin + wall, GridSnapshot::kOccupied);
  p.box(margin, last - wall, last, last, GridSnapshot::kOccupied);
  p.box(margin, margin, margin + wall, last, GridSnapshot::kOccupied);
  p.box(last - wall, margin, last, last, GridSnapshot::kOccupied);
  speckle(grid, rng);
  return grid;
}

}  // namespace slamr::bench
