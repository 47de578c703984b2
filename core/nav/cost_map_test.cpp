#include "core/nav/cost_map.h"

#include <gtest/gtest.h>

#include "core/nav/testing/synthetic_grid.h"

namespace slamr::nav {
namespace {

using testing::makeGrid;
using testing::paintOccupied;

TEST(CostMap, ClassifiesCellsByTheirTinySlamValue) {
  GridSnapshot grid = makeGrid(3, 1, 0.1);
  grid.cells = {GridSnapshot::kOccupied, GridSnapshot::kUnknown, GridSnapshot::kFree};
  const auto map = CostMap::build(grid, {});
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_EQ(map->cellClass(0, 0), CellClass::Occupied);
  EXPECT_EQ(map->cellClass(1, 0), CellClass::Unknown);
  EXPECT_EQ(map->cellClass(2, 0), CellClass::Free);
}

TEST(CostMap, InflatesObstaclesByRadiusPlusMargin) {
  // A wall along x = 2.0 m on a 5 cm grid; radius 0.26 + margin 0.10 = 0.36 m of lethal cells beside it.
  GridSnapshot grid = makeGrid(80, 40, 0.05);
  paintOccupied(grid, 2.0, 0.0, 2.0, 2.0);
  const auto map = CostMap::build(grid, {});
  ASSERT_TRUE(map) << map.error().message;
  const double y = 1.0;
  EXPECT_FALSE(map->traversableAt(2.0 + 0.30, y));  // inside the inflation
  EXPECT_FALSE(map->traversableAt(2.0 - 0.30, y));
  EXPECT_TRUE(map->traversableAt(2.0 + 0.45, y));
  EXPECT_NEAR(map->clearanceAt_m(2.0 + 0.50, y), 0.50, 0.051);
}

TEST(CostMap, CostGrowsTowardsObstacles) {
  GridSnapshot grid = makeGrid(100, 20, 0.05);
  paintOccupied(grid, 0.0, 0.0, 0.0, 1.0);
  const auto map = CostMap::build(grid, {});
  ASSERT_TRUE(map);
  int prev = CostMap::kLethal + 1;
  for (double x = 0.40; x < 4.5; x += 0.2) {
    int col = 0, row = 0;
    ASSERT_TRUE(map->worldToCell(x, 0.5, col, row));
    const int c = map->cost(col, row);
    EXPECT_LE(c, prev) << "at x = " << x;
    prev = c;
  }
  EXPECT_EQ(prev, 0);  // far away the cost vanishes
}

TEST(CostMap, UnknownIsLethalUnlessExploring) {
  GridSnapshot grid = makeGrid(40, 40, 0.05, GridSnapshot::kUnknown);
  CostMapOptions options;
  const auto mapping = CostMap::build(grid, options);
  ASSERT_TRUE(mapping);
  EXPECT_FALSE(mapping->traversable(20, 20));
  options.allow_unknown = true;
  const auto exploring = CostMap::build(grid, options);
  ASSERT_TRUE(exploring);
  EXPECT_TRUE(exploring->traversable(20, 20));
  EXPECT_EQ(exploring->cost(20, 20), options.unknown_cost);
}

TEST(CostMap, RefusesAnInconsistentSnapshot) {
  GridSnapshot grid = makeGrid(10, 10, 0.05);
  grid.cells.resize(7);
  const auto map = CostMap::build(grid, {});
  ASSERT_FALSE(map);
  EXPECT_NE(map.error().message.find("cost map"), std::string::npos);
}

TEST(CostMap, OutsideTheMapIsUnknownAndLethal) {
  const auto map = CostMap::build(makeGrid(10, 10, 0.1), {});
  ASSERT_TRUE(map);
  EXPECT_EQ(map->classAt(-0.5, 0.5), CellClass::Unknown);
  EXPECT_FALSE(map->traversableAt(5.0, 0.5));
}

}  // namespace
}  // namespace slamr::nav
