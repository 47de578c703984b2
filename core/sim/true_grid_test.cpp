// The true grid of a small world: walls and objects occupied where they are, the open floor free, nothing unknown.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/true_grid.h"
#include "core/sim/world_catalog.h"

namespace slamr::sim {
namespace {

std::uint16_t cellAt(const GridSnapshot& g, double x_m, double y_m) {
  const int col = static_cast<int>(std::floor((x_m - g.origin_x_m) / g.resolution_m));
  const int row = static_cast<int>(std::floor((y_m - g.origin_y_m) / g.resolution_m));
  return g.at(col, row);
}

TEST(TrueGrid, RasterisesWallsAndObjectsOfSquare8Objects) {
  auto world = loadWorldByName("square_8_objects");
  ASSERT_TRUE(world) << world.error().message;
  const GridSnapshot g = trueOccupancyGrid(*world);
  // The 4 m room and the 0.5 m border: about 5 m of 5 cm cells each way.
  EXPECT_NEAR(g.width_cells * g.resolution_m, 5.0, 0.1);
  EXPECT_NEAR(g.height_cells * g.resolution_m, 5.0, 0.1);
  EXPECT_EQ(cellAt(g, 2.0, 0.0), GridSnapshot::kOccupied);   // south wall
  EXPECT_EQ(cellAt(g, 4.0, 2.0), GridSnapshot::kOccupied);   // east wall
  EXPECT_EQ(cellAt(g, 1.6, 0.7), GridSnapshot::kOccupied);   // inside box obj1
  EXPECT_EQ(cellAt(g, 2.4, 0.73), GridSnapshot::kOccupied);  // inside cylinder obj2
  EXPECT_EQ(cellAt(g, 2.0, 2.0), GridSnapshot::kFree);       // the middle of the room
  EXPECT_EQ(cellAt(g, 1.2, 1.2), GridSnapshot::kFree);       // the start
  for (const std::uint16_t v : g.cells) ASSERT_TRUE(v == GridSnapshot::kFree || v == GridSnapshot::kOccupied);
}

TEST(TrueGrid, AWallIsClosedAtTheGridResolution) {
  World world;
  world.walls.push_back({{0.0, 0.0}, {3.0, 1.0}});  // slanted: every cell it crosses must be occupied
  const GridSnapshot g = trueOccupancyGrid(world);
  for (double t = 0.0; t <= 1.0; t += 0.01) EXPECT_EQ(cellAt(g, 3.0 * t, 1.0 * t), GridSnapshot::kOccupied) << t;
  EXPECT_EQ(cellAt(g, 1.5, 1.0), GridSnapshot::kFree);
}

}  // namespace
}  // namespace slamr::sim
