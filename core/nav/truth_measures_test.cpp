// The truth measures on synthetic grids: a known shortest path around a wall, no path into a closed room, and
// coverage counting only the floor the robot can reach.
#include <gtest/gtest.h>

#include <cmath>

#include "core/nav/testing/synthetic_grid.h"
#include "core/nav/truth_measures.h"

namespace slamr::nav {
namespace {

using testing::makeGrid;
using testing::paintBox;

// 10 m x 6 m at 5 cm, walled round, with a wall across x = 5 from y = 0 up to y = 4 (a gap above it).
GridSnapshot wallWithGap() {
  GridSnapshot g = makeGrid(200, 120, 0.05);
  paintBox(g, 0.0, 0.0, 10.0, 0.05, GridSnapshot::kOccupied);
  paintBox(g, 0.0, 5.95, 10.0, 6.0, GridSnapshot::kOccupied);
  paintBox(g, 0.0, 0.0, 0.05, 6.0, GridSnapshot::kOccupied);
  paintBox(g, 9.95, 0.0, 10.0, 6.0, GridSnapshot::kOccupied);
  paintBox(g, 5.0, 0.0, 5.05, 4.0, GridSnapshot::kOccupied);
  return g;
}

TEST(TruthMeasures, ShortestPathGoesRoundTheWallTightly) {
  const GridSnapshot g = wallWithGap();
  const auto length = shortestPathLength_m(g, 2.0, 1.0, 8.0, 1.0, 0.25);
  ASSERT_TRUE(length);
  // Over the wall's end (4.0 m plus the radius) and down again: two legs of hypot(3, 3.25) at the least.
  const double taut = 2.0 * std::hypot(3.0, 3.25);
  EXPECT_GT(*length, taut - 0.05);
  EXPECT_LT(*length, taut * 1.08);  // 8-connected cells: at most the octile excess over the taut string
  const auto straight = shortestPathLength_m(g, 2.0, 5.0, 8.0, 5.0, 0.25);
  ASSERT_TRUE(straight);
  EXPECT_NEAR(*straight, 6.0, 0.1);
}

TEST(TruthMeasures, NoShortestPathIntoAClosedRoom) {
  GridSnapshot g = wallWithGap();
  paintBox(g, 5.0, 4.0, 5.05, 6.0, GridSnapshot::kOccupied);  // close the gap
  EXPECT_FALSE(shortestPathLength_m(g, 2.0, 1.0, 8.0, 1.0, 0.25));
  EXPECT_FALSE(shortestPathLength_m(g, 2.0, 1.0, 5.02, 1.0, 0.25));  // a goal on the wall
}

TEST(TruthMeasures, CoverageCountsTheReachableFloorOnly) {
  GridSnapshot truth = wallWithGap();
  paintBox(truth, 5.0, 4.0, 5.05, 6.0, GridSnapshot::kOccupied);  // the right half is cut off
  // The map (in a frame shifted by (1, 0) from the truth's) knows the left room's lower 3 m only.
  GridSnapshot map = makeGrid(220, 120, 0.05, GridSnapshot::kUnknown);
  map.origin_x_m = -2.0;
  paintBox(map, -1.0, 0.0, 4.0, 3.0, GridSnapshot::kFree);
  const Coverage c = reachableCoverage(truth, 2.0, 1.0, map, Pose2D{1.0, 0.0, 0.0});
  // Reachable: the left room less 0.36 m along each wall, (5 - 0.05 - 0.72) x (6 - 0.1 - 0.72) m.
  EXPECT_NEAR(c.reachable_cells * 0.0025, 4.23 * 5.18, 1.0);
  // Known: y up to 3 m of it, (3 - 0.05 - 0.36) of the 5.18 m height.
  EXPECT_NEAR(c.fraction(), 2.59 / 5.18, 0.03);
  const Coverage none = reachableCoverage(truth, 2.0, 1.0, makeGrid(10, 10, 0.05, GridSnapshot::kUnknown), Pose2D{});
  EXPECT_EQ(none.known_cells, 0);
  EXPECT_EQ(none.reachable_cells, c.reachable_cells);
}

}  // namespace
}  // namespace slamr::nav
