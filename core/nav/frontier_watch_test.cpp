#include "core/nav/frontier_watch.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/nav/frontiers.h"
#include "core/nav/testing/cost_map_of.h"
#include "core/nav/testing/synthetic_grid.h"

namespace slamr::nav {
namespace {

using testing::costMapOf;
using testing::makeGrid;
using testing::paintBox;
using testing::paintOccupied;

// A mapped 6 x 4 m room (2.5 cm cells) with a 1 x 1 m patch in the middle the laser never maps (glass, or a
// shiny object that gives no echo): its edge is a frontier onto a square metre of unknown, well worth a visit
// by size and gain.
GridSnapshot roomWithAnUnmappablePatch() {
  GridSnapshot grid = makeGrid(240, 160, 0.025);
  testing::paintBorderWalls(grid);
  paintBox(grid, 3.0, 1.5, 4.0, 2.5, GridSnapshot::kUnknown);
  return grid;
}

int frontierCellsRetired(const CostMap& map, const FrontierWatch& watch) {
  int n = 0;
  for (int row = 0; row < map.height(); ++row)
    for (int col = 0; col < map.width(); ++col)
      if (isFrontierCell(map, col, row) && watch.retired(map, col, row)) ++n;
  return n;
}

TEST(FrontierWatch, AFrontierTheLaserLookedAtFromCloseAndCouldNotMapIsRetired) {
  const CostMap map = costMapOf(roomWithAnUnmappablePatch());
  const Pose2D robot{2.6, 2.0, 0.0};  // 0.4 m before the patch, facing it: all of its edge within 1.5 m
  ASSERT_EQ(findFrontiers(map, robot).size(), 1u);
  FrontierWatch watch;
  watch.look(map, robot, 1.0);
  watch.look(map, robot, 1.0);
  EXPECT_FALSE(findFrontiers(map, robot, {}, &watch).empty());  // two seconds: the map may still catch up
  watch.look(map, robot, 1.0);
  for (const Frontier& f : findFrontiers(map, robot, {}, &watch))
    ADD_FAILURE() << "frontier left at " << f.centroid_x_m << ", " << f.centroid_y_m << " (" << f.cells << " cells)";
}

TEST(FrontierWatch, OnlyCellsInViewCloseByAndInSightCount) {
  GridSnapshot grid = roomWithAnUnmappablePatch();
  paintOccupied(grid, 3.5, 0.0, 3.55, 1.4);  // a wall south of the patch: its south edge is hidden behind it
  const CostMap map = costMapOf(grid);
  FrontierWatch watch;
  // Facing away: the patch is behind the laser.
  watch.look(map, {2.0, 2.0, std::numbers::pi}, 10.0);
  EXPECT_EQ(frontierCellsRetired(map, watch), 0);
  // Facing it from 2.5 m: beyond the watch radius.
  watch.look(map, {0.5, 2.0, 0.0}, 10.0);
  EXPECT_EQ(frontierCellsRetired(map, watch), 0);
  // From the south-east corner's side of the wall, close by: the patch's south edge west of the wall is hidden.
  const Pose2D robot{4.5, 0.7, std::numbers::pi / 2};
  for (int i = 0; i < 5; ++i) watch.look(map, robot, 1.0);
  EXPECT_GT(frontierCellsRetired(map, watch), 0);
  int col = 0, row = 0;
  ASSERT_TRUE(map.worldToCell(3.2, 1.49, col, row));  // the south edge, west of the wall
  ASSERT_TRUE(isFrontierCell(map, col, row));
  EXPECT_FALSE(watch.retired(map, col, row));
  ASSERT_TRUE(map.worldToCell(3.9, 1.49, col, row));  // the south edge, east of the wall, in sight
  ASSERT_TRUE(isFrontierCell(map, col, row));
  EXPECT_TRUE(watch.retired(map, col, row));
}

TEST(FrontierWatch, AFrontierTheMapFillsInLeavesNothingRetiredBehindIt) {
  // The laser looks through a doorway; the next map has the room beyond mapped: the new frontier further on
  // was never watched, so it is kept.
  GridSnapshot grid = makeGrid(240, 160, 0.025, GridSnapshot::kUnknown);
  paintBox(grid, 0.0, 0.0, 3.0, 4.0, GridSnapshot::kFree);
  testing::paintBorderWalls(grid);
  FrontierWatch watch;
  watch.look(costMapOf(grid), {2.0, 2.0, 0.0}, 1.0);
  paintBox(grid, 3.0, 0.0, 4.5, 4.0, GridSnapshot::kFree);
  testing::paintBorderWalls(grid);
  const CostMap later = costMapOf(grid);
  watch.look(later, {2.0, 2.0, 0.0}, 1.0);
  watch.look(later, {2.0, 2.0, 0.0}, 1.0);
  EXPECT_EQ(frontierCellsRetired(later, watch), 0);
  EXPECT_FALSE(findFrontiers(later, {2.0, 2.0, 0.0}, {}, &watch).empty());
}

TEST(FrontierWatch, ALongGapBetweenLooksCountsAsOneLookAndClearForgets) {
  const CostMap map = costMapOf(roomWithAnUnmappablePatch());
  FrontierWatch watch;
  watch.look(map, {2.0, 2.0, 0.0}, 100.0);
  EXPECT_EQ(frontierCellsRetired(map, watch), 0);
  watch.look(map, {2.0, 2.0, 0.0}, 1.5);
  EXPECT_GT(frontierCellsRetired(map, watch), 0);
  watch.clear();
  EXPECT_EQ(frontierCellsRetired(map, watch), 0);
}

}  // namespace
}  // namespace slamr::nav
