#include "core/nav/tag_goal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/nav/testing/cost_map_of.h"
#include "core/nav/testing/synthetic_grid.h"

namespace slamr::nav {
namespace {

using testing::costMapOf;
using testing::makeGrid;
using testing::paintOccupied;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(TagGoal, ApproachesAFreeStandingObjectFacingIt) {
  GridSnapshot grid = makeGrid(80, 80, 0.05);
  paintOccupied(grid, 1.8, 1.8, 2.2, 2.2);  // a 0.4 m box at (2, 2)
  const CostMap map = costMapOf(grid);
  const auto pose = tagApproachPose(map, 2.0, 2.0);
  ASSERT_TRUE(pose) << pose.error().message;
  EXPECT_TRUE(map.traversableAt(pose->x_m, pose->y_m));
  const double bearing_to_object = std::atan2(2.0 - pose->y_m, 2.0 - pose->x_m);
  EXPECT_LT(std::abs(normalizeAngle(pose->heading_rad - bearing_to_object)), 1.0 * kDeg);
  // About 0.4 m from the surface: centre distance between 0.2 + 0.4 and the box's half diagonal + 0.4 + slack.
  const double d = std::hypot(pose->x_m - 2.0, pose->y_m - 2.0);
  EXPECT_GT(d, 0.55);
  EXPECT_LT(d, 0.95);
}

TEST(TagGoal, ChoosesTheOpenSideOfAnObjectAgainstAWall) {
  // As obj1 of square_8_objects: a box 0.52 m from the south wall; the robot fits only on its north side.
  GridSnapshot grid = makeGrid(80, 80, 0.05);
  testing::paintBorderWalls(grid);
  paintOccupied(grid, 1.4, 0.52, 1.8, 0.88);
  const CostMap map = costMapOf(grid);
  const auto pose = tagApproachPose(map, 1.6, 0.7);
  ASSERT_TRUE(pose) << pose.error().message;
  EXPECT_GT(pose->y_m, 0.88 + 0.35);                                           // north of the box...
  EXPECT_NEAR(pose->x_m, 1.6, 0.15);                                           // ...in front of it
  EXPECT_LT(std::abs(normalizeAngle(pose->heading_rad + 90.0 * kDeg)), 10.0 * kDeg);  // facing south
  EXPECT_NEAR(pose->y_m - 0.88, 0.4, 0.1);
}

TEST(TagGoal, FailsWhenNoSideCanBeStoodOn) {
  // A box in a closet 1 m square: 0.4 m round it, too little for the robot anywhere.
  GridSnapshot grid = makeGrid(80, 80, 0.05);
  paintOccupied(grid, 1.5, 1.5, 2.5, 1.5);
  paintOccupied(grid, 1.5, 1.5, 1.5, 2.5);
  paintOccupied(grid, 2.5, 1.5, 2.5, 2.5);
  paintOccupied(grid, 1.5, 2.5, 2.5, 2.5);
  paintOccupied(grid, 1.9, 1.9, 2.1, 2.1);
  const CostMap map = costMapOf(grid);
  const auto pose = tagApproachPose(map, 2.0, 2.0);
  ASSERT_FALSE(pose);
  EXPECT_NE(pose.error().message.find("no free side"), std::string::npos);
  EXPECT_NE(pose.error().message.find("(2.00, 2.00)"), std::string::npos);
}

// As gen_mixed_1's printer and gen_mixed_2's toolbox: a long cabinet against the room's south wall, its landmark
// placed 0.25 m behind that wall, in the unknown outside. No ray from the landmark finds a side to stand on; the
// cabinet nearest it still has one, its front.
TEST(TagGoal, FindsTheObjectsFreeSideWhenTheLandmarkLiesBehindTheWall) {
  GridSnapshot grid = makeGrid(100, 100, 0.05);
  testing::paintBox(grid, 0.0, 0.0, 5.0, 0.99, GridSnapshot::kUnknown);
  paintOccupied(grid, 0.5, 1.0, 4.5, 1.05);   // the wall
  paintOccupied(grid, 1.9, 1.05, 3.1, 1.32);  // the cabinet against it
  const CostMap map = costMapOf(grid);
  const auto pose = tagApproachPose(map, 2.5, 0.8);
  ASSERT_TRUE(pose) << pose.error().message;
  EXPECT_TRUE(map.traversableAt(pose->x_m, pose->y_m));
  EXPECT_NEAR(pose->y_m - 1.32, 0.4, 0.15);  // in front of the cabinet...
  EXPECT_GT(pose->x_m, 1.9);
  EXPECT_LT(pose->x_m, 3.1);
  EXPECT_LT(std::abs(normalizeAngle(pose->heading_rad + 90.0 * kDeg)), 10.0 * kDeg);  // ...facing it
}

// As gen_mixed_1's bin: the landmark 0.3 m beyond a cabinet's back, in unknown space; its front is open.
TEST(TagGoal, FindsTheObjectsFreeSideWhenTheLandmarkLiesBeyondItsFace) {
  GridSnapshot grid = makeGrid(100, 100, 0.05);
  testing::paintBox(grid, 0.0, 2.45, 5.0, 5.0, GridSnapshot::kUnknown);
  paintOccupied(grid, 1.9, 2.0, 3.1, 2.27);
  const CostMap map = costMapOf(grid);
  const auto pose = tagApproachPose(map, 2.4, 2.6);
  ASSERT_TRUE(pose) << pose.error().message;
  EXPECT_TRUE(map.traversableAt(pose->x_m, pose->y_m));
  EXPECT_LT(pose->y_m, 2.0);  // on the open side, south of the cabinet
  EXPECT_LT(std::hypot(pose->x_m - 2.5, pose->y_m - 2.1), 1.0);
}

TEST(TagGoal, FailsOutsideTheMap) {
  const CostMap map = costMapOf(makeGrid(20, 20, 0.05));
  const auto pose = tagApproachPose(map, 5.0, 5.0);
  ASSERT_FALSE(pose);
  EXPECT_NE(pose.error().message.find("outside the map"), std::string::npos);
}

}  // namespace
}  // namespace slamr::nav
