#include "core/slam/local_trajectory_builder.h"

#include <gtest/gtest.h>

#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

TEST(LocalTrajectoryBuilder, FirstScanStartsAtOdometryWithoutMatching) {
  const auto walls = testing::syntheticRoom();
  LocalTrajectoryBuilder front{FrontEndOptions{}};
  InputGuard guard;
  const Pose2D start{0.5, -0.3, 0.2};
  const LocalScan placed = front.placeScan(testing::scanFrom(walls, start, 0.0, start), start, guard);
  EXPECT_FALSE(placed.matched);  // nothing to match against yet
  EXPECT_DOUBLE_EQ(front.pose().x_m, start.x_m);
  EXPECT_DOUBLE_EQ(front.pose().heading_rad, start.heading_rad);
  EXPECT_TRUE(front.integrate(placed.points));
  // The grid is centred on the start, and a rebuild is told so.
  EXPECT_DOUBLE_EQ(front.layout().centre_x_m, start.x_m);
  EXPECT_DOUBLE_EQ(front.layout().centre_y_m, start.y_m);
}

TEST(LocalTrajectoryBuilder, MatchCorrectsABadOdometryStep) {
  const auto walls = testing::syntheticRoom();
  LocalTrajectoryBuilder front{FrontEndOptions{}};
  InputGuard guard;
  const Pose2D start{-1.0, 0.0, 0.0};
  front.integrate(front.placeScan(testing::scanFrom(walls, start, 0.0, start), start, guard).points);
  // The robot moved 10 cm; odometry says 25 cm.
  const Pose2D truth{-0.9, 0.0, 0.0};
  const Pose2D odometry{-0.75, 0.0, 0.0};
  const LocalScan placed = front.placeScan(testing::scanFrom(walls, truth, 0.1, odometry), odometry, guard);
  EXPECT_TRUE(placed.matched);
  EXPECT_NEAR(front.pose().x_m, truth.x_m, 0.05);
  EXPECT_GT(front.travel_m(), 0.0);
}

TEST(LocalTrajectoryBuilder, IntegratesOnlyAfterEnoughMotion) {
  const auto walls = testing::syntheticRoom();
  FrontEndOptions options;
  options.min_travel_m = 0.2;
  LocalTrajectoryBuilder front{options};
  InputGuard guard;
  const Pose2D start{-1.0, 0.0, 0.0};
  EXPECT_TRUE(front.integrate(front.placeScan(testing::scanFrom(walls, start, 0.0, start), start, guard).points));
  const Pose2D near{-0.98, 0.0, 0.0};
  EXPECT_FALSE(front.integrate(front.placeScan(testing::scanFrom(walls, near, 0.1, near), near, guard).points));
}

TEST(LocalTrajectoryBuilder, FollowsTheBackEndsCorrection) {
  const auto walls = testing::syntheticRoom();
  LocalTrajectoryBuilder front{FrontEndOptions{}};
  InputGuard guard;
  const Pose2D start{-1.0, 0.0, 0.0};
  front.integrate(front.placeScan(testing::scanFrom(walls, start, 0.0, start), start, guard).points);
  GraphCorrection correction;
  correction.newest_keyframe_shift = {0.3, -0.1, 0.0};
  front.applyCorrection(correction);
  EXPECT_NEAR(front.pose().x_m, -0.7, 1e-12);
  EXPECT_NEAR(front.pose().y_m, -0.1, 1e-12);
}

}  // namespace
}  // namespace slamr
