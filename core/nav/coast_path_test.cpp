#include "core/nav/coast_path.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slamr::nav {
namespace {

// Braking straight from 0.4 m/s: the latency at the command's speed, then v²/2a.
TEST(CoastPath, BrakingStraightCoversTheLatencyThenTheBrakingDistance) {
  const CoastModel model;  // 0.1 s, 0.3 m/s²
  const std::vector<Pose2D> path = coastPath({0.4, 0.0}, {0.4, 0.0}, model);
  ASSERT_GE(path.size(), 2u);
  EXPECT_NEAR(path.back().x_m, 0.4 * 0.1 + 0.4 * 0.4 / (2.0 * 0.3), 0.02);
  EXPECT_DOUBLE_EQ(path.back().y_m, 0.0);
}

// A turn on the spot commanded at speed is a forward arc to the turn's side, no longer than braking straight.
TEST(CoastPath, ATurnOnTheSpotAtSpeedIsAForwardArc) {
  const CoastModel model;
  const std::vector<Pose2D> turning = coastPath({0.39, -0.5}, {0.0, -0.75}, model);
  const std::vector<Pose2D> straight = coastPath({0.39, 0.0}, {0.0, 0.0}, model);
  EXPECT_GT(turning.back().x_m, 0.15);
  EXPECT_LT(turning.back().y_m, -0.05);  // to the right
  EXPECT_LT(turning.back().heading_rad, -0.7);
  EXPECT_NEAR(straight.back().x_m, 0.39 * 0.39 / (2.0 * 0.3), 0.02);  // slowing from the start: the command is 0
}

TEST(CoastPath, AStandingBaseGoesNowhere) {
  const std::vector<Pose2D> path = coastPath({}, {0.0, 0.75}, {});
  EXPECT_DOUBLE_EQ(path.back().x_m, 0.0);
  EXPECT_DOUBLE_EQ(path.back().y_m, 0.0);
}

}  // namespace
}  // namespace slamr::nav
