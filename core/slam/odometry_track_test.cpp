#include "core/slam/odometry_track.h"

#include <gtest/gtest.h>

#include <numbers>

namespace slamr {
namespace {

OdometryReading reading(double time_s, double x_m, double heading_rad) {
  OdometryReading r;
  r.time_s = time_s;
  r.pose = {x_m, 0.0, heading_rad};
  return r;
}

TEST(OdometryTrack, InterpolatesBetweenTheReadingsAroundTheKey) {
  OdometryTrack track;
  track.add(1.0, reading(1.0, 0.0, 0.0));
  track.add(1.1, reading(1.1, 0.1, 0.2));
  const auto pose = track.poseAt(1.075);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->x_m, 0.075, 1e-12);
  EXPECT_NEAR(pose->heading_rad, 0.15, 1e-12);
  EXPECT_TRUE(track.covers(1.075));
  EXPECT_FALSE(track.covers(1.2));
}

TEST(OdometryTrack, TurnsTheShortWayRoundAcrossPi) {
  OdometryTrack track;
  track.add(0.0, reading(0.0, 0.0, std::numbers::pi - 0.1));
  track.add(1.0, reading(1.0, 0.0, -std::numbers::pi + 0.1));
  const auto pose = track.poseAt(0.5);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(std::abs(pose->heading_rad), std::numbers::pi, 1e-9);
}

TEST(OdometryTrack, CarriesTheNearestReadingOnlyWithinTheBound) {
  OdometryTrack track({.max_extrapolation_s = 0.25, .keep_s = 2.0});
  track.add(1.0, reading(1.0, 0.5, 0.0));
  ASSERT_TRUE(track.poseAt(0.8));
  EXPECT_EQ(track.poseAt(0.8)->x_m, 0.5);
  EXPECT_TRUE(track.poseAt(1.2));
  EXPECT_FALSE(track.poseAt(0.7));
  EXPECT_FALSE(track.poseAt(1.3));
}

TEST(OdometryTrack, LeavesOutAReadingThatGoesBackInTime) {
  OdometryTrack track;
  EXPECT_TRUE(track.add(1.0, reading(1.0, 0.0, 0.0)));
  EXPECT_FALSE(track.add(0.9, reading(0.9, 5.0, 0.0)));
  EXPECT_EQ(track.poseAt(1.0)->x_m, 0.0);
}

TEST(OdometryTrack, ForgetsOnlyWhatNoLaterScanNeeds) {
  OdometryTrack track({.max_extrapolation_s = 0.25, .keep_s = 1.0});
  for (int i = 0; i <= 50; ++i) track.add(0.1 * i, reading(0.1 * i, 0.1 * i, 0.0));
  track.forgetBefore(4.0);
  EXPECT_NEAR(track.poseAt(3.05)->x_m, 3.05, 1e-12);  // within keep_s: still interpolated
  EXPECT_NEAR(track.poseAt(4.95)->x_m, 4.95, 1e-12);
}

}  // namespace
}  // namespace slamr
