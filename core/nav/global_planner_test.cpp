#include "core/nav/global_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <queue>
#include <random>

#include "core/nav/testing/cost_map_of.h"
#include "core/nav/testing/synthetic_grid.h"

namespace slamr::nav {
namespace {

using testing::costMapOf;
using testing::makeGrid;
using testing::paintBox;
using testing::paintOccupied;

// The cell-centre world coordinate of a column or row on a grid with origin 0.
double centre(int cell, double resolution_m) { return (cell + 0.5) * resolution_m; }

// A plain Dijkstra with the same moves (8-connected, no corner cutting, unit cost per cell length): the
// reference the A* path length is checked against.
double referenceShortest_cells(const CostMap& map, int sc, int sr, int gc, int gr) {
  const int w = map.width(), h = map.height();
  std::vector<double> dist(static_cast<std::size_t>(w * h), 1e18);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[static_cast<std::size_t>(sr * w + sc)] = 0.0;
  open.push({0.0, sr * w + sc});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(i)]) continue;
    const int c = i % w, r = i / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        if (!map.traversable(c + dx, r + dy)) continue;
        if (dx != 0 && dy != 0 && (!map.traversable(c + dx, r) || !map.traversable(c, r + dy))) continue;
        const double nd = d + ((dx != 0 && dy != 0) ? std::numbers::sqrt2 : 1.0);
        const int n = (r + dy) * w + c + dx;
        if (nd < dist[static_cast<std::size_t>(n)]) {
          dist[static_cast<std::size_t>(n)] = nd;
          open.push({nd, n});
        }
      }
  }
  return dist[static_cast<std::size_t>(gr * w + gc)];
}

TEST(GlobalPlanner, OpenFieldPathHasTheOctileLength) {
  const CostMap map = costMapOf(makeGrid(100, 100, 0.1));
  GlobalPlanner planner;
  const auto path = planner.plan(map, centre(10, 0.1), centre(10, 0.1), centre(60, 0.1), centre(30, 0.1));
  ASSERT_TRUE(path) << describe(path.error());
  // 30 straight cells and 20 diagonal ones.
  EXPECT_NEAR(path->length_m(), (30.0 + 20.0 * std::numbers::sqrt2) * 0.1, 1e-6);
  EXPECT_DOUBLE_EQ(path->points.front().x_m, centre(10, 0.1));
  EXPECT_DOUBLE_EQ(path->points.back().y_m, centre(30, 0.1));
}

TEST(GlobalPlanner, MatchesAReferenceDijkstraAroundObstacles) {
  // A cluttered room: random boxes; with the cost weight at 0 A* must find a shortest 8-connected path.
  GridSnapshot grid = makeGrid(120, 120, 0.05);
  testing::paintBorderWalls(grid);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.5, 5.5), size(0.05, 0.6);
  for (int k = 0; k < 12; ++k) {
    const double x = pos(rng), y = pos(rng);
    paintOccupied(grid, x, y, x + size(rng), y + size(rng));
  }
  paintBox(grid, 0.2, 0.2, 0.9, 0.9, GridSnapshot::kFree);  // keep start and goal corners open
  paintBox(grid, 5.1, 5.1, 5.8, 5.8, GridSnapshot::kFree);
  const CostMap map = costMapOf(grid);
  GlobalPlanner optimal(PlannerOptions{.cost_weight = 0.0, .coarse_heuristic = false, .heuristic_weight = 1.0});
  const auto path = optimal.plan(map, centre(12, 0.05), centre(12, 0.05), centre(108, 0.05), centre(108, 0.05));
  ASSERT_TRUE(path) << describe(path.error());
  const double reference = referenceShortest_cells(map, 12, 12, 108, 108);
  ASSERT_LT(reference, 1e17);
  EXPECT_NEAR(path->length_m(), reference * 0.05, 1e-6);
  for (const PathPoint& p : path->points) EXPECT_TRUE(map.traversableAt(p.x_m, p.y_m));
  // The defaults (coarse heuristic, weight 1.2) trade exactness for speed: within 3 % here.
  GlobalPlanner fast(PlannerOptions{.cost_weight = 0.0});
  const auto near = fast.plan(map, centre(12, 0.05), centre(12, 0.05), centre(108, 0.05), centre(108, 0.05));
  ASSERT_TRUE(near) << describe(near.error());
  EXPECT_GE(near->length_m(), reference * 0.05 - 1e-6);
  EXPECT_LE(near->length_m(), 1.03 * reference * 0.05);
}

TEST(GlobalPlanner, GoesThroughTheGapInAWall) {
  GridSnapshot grid = makeGrid(100, 100, 0.1);
  paintOccupied(grid, 5.0, 0.0, 5.0, 3.0);
  paintOccupied(grid, 5.0, 7.0, 5.0, 10.0);
  const CostMap map = costMapOf(grid);
  GlobalPlanner planner;
  const auto path = planner.plan(map, 2.05, 1.05, 8.05, 1.05);
  ASSERT_TRUE(path) << describe(path.error());
  bool through_gap = false;
  for (const PathPoint& p : path->points) {
    EXPECT_TRUE(map.traversableAt(p.x_m, p.y_m));
    if (std::abs(p.x_m - 5.05) < 0.01) through_gap = p.y_m > 3.3 && p.y_m < 6.7;
  }
  EXPECT_TRUE(through_gap);
  // At least the straight lines to the inflated gap's corner; the cost keeps the path off that corner, towards
  // the middle of the gap, for a little more.
  const double lower = 2.0 * std::hypot(3.0, 3.36 - 1.05);
  EXPECT_GT(path->length_m(), lower);
  EXPECT_LT(path->length_m(), 1.2 * lower);
}

TEST(GlobalPlanner, NoPathThroughAClosedWall) {
  GridSnapshot grid = makeGrid(100, 100, 0.1);
  paintOccupied(grid, 5.0, 0.0, 5.0, 10.0);
  const CostMap map = costMapOf(grid);
  GlobalPlanner planner;
  const auto path = planner.plan(map, 2.05, 1.05, 8.05, 1.05);
  ASSERT_FALSE(path);
  EXPECT_EQ(path.error(), PlanFailure::Unreachable);
  EXPECT_EQ(describe(path.error()), "no path: unreachable");
}

TEST(GlobalPlanner, GoalInUnknownSpace) {
  GridSnapshot grid = makeGrid(100, 100, 0.1);
  paintBox(grid, 6.0, 6.0, 9.0, 9.0, GridSnapshot::kUnknown);
  const CostMap map = costMapOf(grid);
  GlobalPlanner planner;
  const auto path = planner.plan(map, 1.05, 1.05, 7.55, 7.55);
  ASSERT_FALSE(path);
  EXPECT_EQ(path.error(), PlanFailure::GoalInUnknownSpace);
  EXPECT_EQ(describe(path.error()), "no path: the goal is in unknown space");
  const auto outside = planner.plan(map, 1.05, 1.05, 20.0, 1.0);
  ASSERT_FALSE(outside);
  EXPECT_EQ(outside.error(), PlanFailure::GoalInUnknownSpace);
  // Exploring, the same goal is reachable across unknown cells.
  CostMapOptions exploring;
  exploring.allow_unknown = true;
  EXPECT_TRUE(planner.plan(costMapOf(grid, exploring), 1.05, 1.05, 7.55, 7.55));
}

TEST(GlobalPlanner, GoalInsideAnObstacleOrItsInflation) {
  GridSnapshot grid = makeGrid(100, 100, 0.1);
  paintOccupied(grid, 5.0, 5.0, 5.5, 5.5);
  const CostMap map = costMapOf(grid);
  GlobalPlanner planner;
  const auto inside = planner.plan(map, 1.05, 1.05, 5.25, 5.25);
  ASSERT_FALSE(inside);
  EXPECT_EQ(inside.error(), PlanFailure::GoalInObstacle);
  const auto beside = planner.plan(map, 1.05, 1.05, 5.25, 5.75);  // 0.2 m from the box: within the inflation
  ASSERT_FALSE(beside);
  EXPECT_EQ(beside.error(), PlanFailure::GoalInObstacle);
  EXPECT_EQ(describe(beside.error()), "no path: the goal is inside an obstacle");
}

TEST(GlobalPlanner, NeverCutsACorner) {
  // Two occupied cells touching at a corner; with no inflation the diagonal between them is closed.
  GridSnapshot grid = makeGrid(10, 10, 0.1);
  testing::setCell(grid, 5, 5, GridSnapshot::kOccupied);
  testing::setCell(grid, 6, 6, GridSnapshot::kOccupied);
  CostMapOptions bare;
  bare.robot_radius_m = 0.0;
  bare.inflation_margin_m = 0.0;
  const CostMap map = costMapOf(grid, bare);
  GlobalPlanner planner(PlannerOptions{.cost_weight = 0.0, .heuristic_weight = 1.0});
  const auto path = planner.plan(map, centre(5, 0.1), centre(6, 0.1), centre(6, 0.1), centre(5, 0.1));
  ASSERT_TRUE(path) << describe(path.error());
  EXPECT_GT(path->length_m(), std::numbers::sqrt2 * 0.1 + 1e-6);
}

TEST(GlobalPlanner, LeavesAStartInsideTheInflation) {
  // The robot stands 0.2 m from a wall (inside the 0.36 m inflation): it may back out, and the path is found.
  GridSnapshot grid = makeGrid(100, 100, 0.1);
  paintOccupied(grid, 5.0, 0.0, 5.0, 10.0);
  const CostMap map = costMapOf(grid);
  ASSERT_FALSE(map.traversableAt(4.75, 5.05));
  GlobalPlanner planner;
  const auto path = planner.plan(map, 4.75, 5.05, 1.05, 5.05);
  ASSERT_TRUE(path) << describe(path.error());
  const auto into_wall = planner.plan(map, 4.75, 5.05, 5.05, 5.05);
  ASSERT_FALSE(into_wall);
  EXPECT_EQ(into_wall.error(), PlanFailure::GoalInObstacle);
}

TEST(GlobalPlanner, LeavesATraversableStartBoxedInByLethalCells) {
  // Seen live after the square_8_objects lap: the start between two inflated objects was a traversable cell
  // whose eight neighbours were all lethal, and every plan failed "unreachable" at once. Here a ring of unknown
  // cells boxes a free start in; crossing them within the escape radius gets the robot out.
  GridSnapshot grid = makeGrid(100, 100, 0.05);
  paintBox(grid, 2.4, 2.4, 2.64, 2.64, GridSnapshot::kUnknown);
  paintBox(grid, 2.5, 2.5, 2.54, 2.54, GridSnapshot::kFree);
  const CostMap map = costMapOf(grid);
  ASSERT_TRUE(map.traversableAt(2.525, 2.525));
  ASSERT_FALSE(map.traversableAt(2.475, 2.525));
  ASSERT_FALSE(map.traversableAt(2.525, 2.475));
  ASSERT_FALSE(map.traversableAt(2.475, 2.475));
  GlobalPlanner planner;
  const auto path = planner.plan(map, 2.525, 2.525, 4.0, 2.525);
  ASSERT_TRUE(path) << describe(path.error());
  EXPECT_NEAR(path->points.back().x_m, 4.0, 0.05);
  // A start enclosed further than the escape radius still has no way out.
  GridSnapshot walled = makeGrid(100, 100, 0.05);
  paintBox(walled, 1.5, 1.5, 3.5, 3.5, GridSnapshot::kUnknown);
  paintBox(walled, 2.45, 2.45, 2.6, 2.6, GridSnapshot::kFree);
  const CostMap walled_map = costMapOf(walled);
  ASSERT_TRUE(walled_map.traversableAt(2.525, 2.525));
  const auto none = planner.plan(walled_map, 2.525, 2.525, 4.0, 2.525);
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error(), PlanFailure::Unreachable);
}

TEST(GlobalPlanner, RepeatedPlansAgree) {
  GridSnapshot grid = makeGrid(100, 100, 0.1);
  paintOccupied(grid, 3.0, 2.0, 3.2, 9.0);
  const CostMap map = costMapOf(grid);
  GlobalPlanner planner;
  const auto first = planner.plan(map, 1.05, 5.05, 8.05, 5.05);
  const auto second = planner.plan(map, 1.05, 5.05, 8.05, 5.05);
  ASSERT_TRUE(first && second);
  EXPECT_DOUBLE_EQ(first->length_m(), second->length_m());
  EXPECT_EQ(first->points.size(), second->points.size());
}

}  // namespace
}  // namespace slamr::nav
