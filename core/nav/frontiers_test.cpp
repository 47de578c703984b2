#include "core/nav/frontiers.h"

#include <gtest/gtest.h>

#include "core/nav/distance_field.h"
#include "core/nav/testing/cost_map_of.h"
#include "core/nav/testing/synthetic_grid.h"

namespace slamr::nav {
namespace {

using testing::costMapOf;
using testing::makeGrid;
using testing::paintBox;
using testing::paintOccupied;

TEST(DistanceField, MeasuresAroundWalls) {
  GridSnapshot grid = makeGrid(100, 100, 0.1);
  paintOccupied(grid, 5.0, 0.0, 5.0, 8.0);  // a wall with the way round at the top
  const CostMap map = costMapOf(grid);
  const DistanceField field = pathDistances(map, 2.05, 2.05);
  int col = 0, row = 0;
  ASSERT_TRUE(map.worldToCell(8.05, 2.05, col, row));
  ASSERT_TRUE(field.reached(col, row));
  EXPECT_GT(field.distance_m(col, row), 2.0 * 6.0);  // up past y = 8.36 and back down
  ASSERT_TRUE(map.worldToCell(2.05, 6.05, col, row));
  EXPECT_NEAR(field.distance_m(col, row), 4.0, 1e-4);
}

TEST(Frontiers, FindsTheOpeningsOfAPartlyMappedRoom) {
  // Known free on the left half, unknown on the right; a wall with a doorway between them at x = 5.
  GridSnapshot grid = makeGrid(100, 100, 0.1, GridSnapshot::kUnknown);
  paintBox(grid, 0.0, 0.0, 5.0, 10.0, GridSnapshot::kFree);
  testing::paintBorderWalls(grid);
  paintOccupied(grid, 5.0, 0.0, 5.0, 4.0);
  paintOccupied(grid, 5.0, 6.0, 5.0, 10.0);
  const CostMap map = costMapOf(grid);
  const auto frontiers = findFrontiers(map, {2.0, 5.0, 0.0});
  ASSERT_EQ(frontiers.size(), 1u);
  const Frontier& f = frontiers.front();
  EXPECT_NEAR(f.centroid_x_m, 5.05, 0.11);
  EXPECT_NEAR(f.centroid_y_m, 5.0, 0.2);
  EXPECT_GT(f.size_m, 1.5);
  EXPECT_TRUE(map.traversableAt(f.goal_x_m, f.goal_y_m));
  EXPECT_NEAR(f.path_distance_m, std::hypot(f.goal_x_m - 2.0, f.goal_y_m - 5.0), 0.3);
}

TEST(Frontiers, PrefersTheLargeNearOneAndDropsTheUnreachable) {
  GridSnapshot grid = makeGrid(200, 100, 0.1, GridSnapshot::kUnknown);
  paintBox(grid, 0.0, 0.0, 12.0, 10.0, GridSnapshot::kFree);
  testing::paintBorderWalls(grid);
  // A sealed pocket of free space with its own frontier: the robot cannot get there.
  paintOccupied(grid, 8.0, 0.0, 8.0, 10.0);
  // The robot's side opens to unknown space on the left wall through a wide gap, and through a small one.
  paintBox(grid, 0.0, 2.0, 0.1, 6.0, GridSnapshot::kUnknown);
  paintBox(grid, 3.0, 9.9, 3.6, 10.0, GridSnapshot::kUnknown);
  const CostMap map = costMapOf(grid);
  const auto frontiers = findFrontiers(map, {4.0, 4.0, 0.0});
  ASSERT_GE(frontiers.size(), 1u);
  EXPECT_LT(frontiers.front().centroid_x_m, 0.5);  // the wide opening on the left
  for (const Frontier& f : frontiers) EXPECT_LT(f.goal_x_m, 8.0);  // never the sealed pocket's
  for (std::size_t i = 1; i < frontiers.size(); ++i) EXPECT_GE(frontiers[i - 1].score, frontiers[i].score);
}

// An object the laser saw from three sides: its inside is unknown, open to the floor on the fourth side. The
// frontier there is long enough to count, yet standing at it can reveal only the object's inside (closed in by
// occupied cells): not worth a visit. Touring such frontiers ran explore into its timeout with the map complete.
TEST(Frontiers, AnObjectsClosedInInsideIsNotWorthVisiting) {
  GridSnapshot grid = makeGrid(100, 100, 0.05);
  testing::paintBorderWalls(grid);
  paintBox(grid, 2.0, 2.0, 2.6, 2.4, GridSnapshot::kUnknown);
  paintOccupied(grid, 2.0, 2.0, 2.6, 2.0);
  paintOccupied(grid, 2.0, 2.0, 2.0, 2.4);
  paintOccupied(grid, 2.6, 2.0, 2.6, 2.4);
  const CostMap map = costMapOf(grid);
  EXPECT_TRUE(findFrontiers(map, {1.0, 4.0, 0.0}).empty());
  FrontierOptions any_gain;
  any_gain.min_gain_m2 = 0.0;
  const auto all = findFrontiers(map, {1.0, 4.0, 0.0}, any_gain);
  ASSERT_EQ(all.size(), 1u);  // the same frontier, kept when gain is not asked for
  EXPECT_GE(all.front().size_m, FrontierOptions{}.min_size_m);
  EXPECT_LT(all.front().gain_m2, 0.3);
}

// A mapped room whose east wall has a thin free band behind it, then unknown (what the laser leaves behind a
// wall): the band's edge is a long frontier onto a large unknown area, and room cells lie within the goal
// search radius of it, yet no cell of the room sees past the wall. Not a frontier to visit (gen_mixed_1 and 6
// toured such bands until explore's timeout).
TEST(Frontiers, NoneBehindAWallThatNoStandingPlaceSeesPast) {
  GridSnapshot grid = makeGrid(160, 120, 0.025, GridSnapshot::kUnknown);
  paintBox(grid, 0.0, 0.0, 3.05, 3.0, GridSnapshot::kFree);  // the room, and a band to x = 3.05 behind the wall
  paintOccupied(grid, 0.0, 0.0, 0.025, 3.0);
  paintOccupied(grid, 0.0, 0.0, 3.0, 0.025);
  paintOccupied(grid, 0.0, 2.975, 3.0, 3.0);
  paintOccupied(grid, 2.95, 0.0, 3.0, 3.0);  // the east wall, the band beyond it
  const CostMap map = costMapOf(grid);
  const auto frontiers = findFrontiers(map, {1.5, 1.5, 0.0});
  for (const Frontier& f : frontiers) ADD_FAILURE() << "frontier at " << f.centroid_x_m << ", " << f.centroid_y_m;
}

// The same band behind the east wall, but the wall stops 0.3 m short of the north wall: the band's frontier runs
// the wall's whole length and round its end into the gap, where the room sees a little of it. Its size is what
// the goal sees, a few decimetres at the gap (too few to count here), not the 3 m of the band (which outscored every
// real opening and sent gen_mixed_1's explore the length of its corridor for a glimpse through a gap).
TEST(Frontiers, ALongFrontierMostlyHiddenBehindAWallCountsOnlyWhatItsGoalSees) {
  GridSnapshot grid = makeGrid(160, 120, 0.025, GridSnapshot::kUnknown);
  paintBox(grid, 0.0, 0.0, 3.05, 3.0, GridSnapshot::kFree);
  paintOccupied(grid, 0.0, 0.0, 0.025, 3.0);
  paintOccupied(grid, 0.0, 0.0, 3.0, 0.025);
  paintOccupied(grid, 0.0, 2.975, 3.0, 3.0);
  paintOccupied(grid, 2.95, 0.0, 3.0, 2.65);  // the east wall, a gap to the north wall, the band beyond
  const CostMap map = costMapOf(grid);
  for (const Frontier& f : findFrontiers(map, {1.5, 1.5, 0.0}))
    EXPECT_LT(f.size_m, 1.0) << "frontier at " << f.centroid_x_m << ", " << f.centroid_y_m << ", " << f.size_m << " m";
}

TEST(Frontiers, NoneOnAFullyMappedRoom) {
  GridSnapshot grid = makeGrid(60, 60, 0.1);
  testing::paintBorderWalls(grid);
  EXPECT_TRUE(findFrontiers(costMapOf(grid), {3.0, 3.0, 0.0}).empty());
}

}  // namespace
}  // namespace slamr::nav
