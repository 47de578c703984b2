#include "core/sim/urg_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace slamr::sim {
namespace {

constexpr double kPi = std::numbers::pi;

World squareRoom() {
  World w;
  w.walls = {{{0, 0}, {4, 0}}, {{4, 0}, {4, 4}}, {{4, 4}, {0, 4}}, {{0, 4}, {0, 0}}};
  return w;
}

UrgOptions noiseless() {
  UrgOptions o;
  o.sigma_near_m = 0.0;
  o.sigma_far_fraction = 0.0;
  o.dropout_probability = 0.0;
  o.mount = Pose2D{};
  return o;
}

TEST(UrgModel, StepGeometry) {
  const UrgOptions o;
  EXPECT_EQ(urgStepCount(o), 682u);
  EXPECT_DOUBLE_EQ(urgStepAngle_rad(o, 384), 0.0);
  EXPECT_NEAR(urgStepAngle_rad(o, 384 + 256), kPi / 2, 1e-12);  // counter-clockwise: left is positive
  EXPECT_NEAR(urgStepAngle_rad(o, 44), -340.0 * 2 * kPi / 1024, 1e-12);
  EXPECT_NEAR(urgStepAngle_rad(o, 725) - urgStepAngle_rad(o, 44), 681.0 * 2 * kPi / 1024, 1e-12);
}

TEST(UrgModel, FrontStepSeesStraightAheadAndLeftIsCounterClockwise) {
  const WorldGeometry g(squareRoom());
  UrgModel urg(noiseless(), 1);
  const UrgRawScan scan = urg.scan(g, {1.0, 1.0, 0.0}, 0.5);
  ASSERT_EQ(scan.ranges_mm.size(), 682u);
  EXPECT_EQ(scan.ranges_mm[384 - 44], 3000u);        // front: east wall
  EXPECT_EQ(scan.ranges_mm[384 + 256 - 44], 3000u);  // left: north wall
  EXPECT_EQ(scan.ranges_mm[384 - 256 - 44], 1000u);  // right: south wall
  EXPECT_EQ(scan.timestamp_ms, 500u);
}

TEST(UrgModel, MountOffsetMovesTheRayOrigin) {
  const WorldGeometry g(squareRoom());
  UrgOptions o = noiseless();
  o.mount = Pose2D{0.2, 0.0, 0.0};
  UrgModel urg(o, 1);
  // Robot facing north at (1, 1): the laser sits at (1, 1.2) and its front ray meets y = 4 at 2.8 m.
  const UrgRawScan scan = urg.scan(g, {1.0, 1.0, kPi / 2}, 0.0);
  EXPECT_EQ(scan.ranges_mm[384 - 44], 2800u);
}

TEST(UrgModel, NoReturnAndTooNearGiveErrorCodes) {
  World w;
  w.walls = {{{0.01, -1}, {0.01, 1}}, {{-10, -1}, {-10, 1}}};
  UrgModel urg(noiseless(), 1);
  const UrgRawScan scan = urg.scan(WorldGeometry(w), {0, 0, 0}, 0.0);
  EXPECT_EQ(scan.ranges_mm[384 - 44], urg.options().too_near_code);      // 10 mm < DMIN
  EXPECT_EQ(scan.ranges_mm[384 + 256 - 44], urg.options().no_return_code); // open to the left
  for (std::uint32_t r : scan.ranges_mm) EXPECT_TRUE(r < 20 || (r >= 20 && r <= 5600));
}

TEST(UrgModel, NoiseIsDeterministicPerSeedAndRoughlyTheRightSize) {
  const WorldGeometry g(squareRoom());
  UrgOptions o;
  o.mount = Pose2D{};
  o.dropout_probability = 0.0;
  UrgModel a(o, 42), b(o, 42), c(o, 43);
  const Pose2D pose{2.0, 2.0, 0.0};
  const auto sa = a.scan(g, pose, 0), sb = b.scan(g, pose, 0), sc = c.scan(g, pose, 0);
  EXPECT_EQ(sa.ranges_mm, sb.ranges_mm);
  EXPECT_NE(sa.ranges_mm, sc.ranges_mm);
  // Front ray hits at 2 m: sigma is 1 % = 20 mm. Over many scans the spread is of that size.
  double sum = 0, sum2 = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double r = a.scan(g, pose, 0).ranges_mm[384 - 44];
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 2000.0, 5.0);
  EXPECT_GT(sd, 14.0);
  EXPECT_LT(sd, 26.0);
}

TEST(UrgModel, DropoutsAppearAtTheConfiguredRate) {
  const WorldGeometry g(squareRoom());
  UrgOptions o = noiseless();
  o.dropout_probability = 0.1;
  UrgModel urg(o, 5);
  int dropouts = 0, total = 0;
  for (int i = 0; i < 20; ++i)
    for (std::uint32_t r : urg.scan(g, {2, 2, 0}, 0).ranges_mm) {
      dropouts += r == o.dropout_code;
      ++total;
    }
  EXPECT_NEAR(static_cast<double>(dropouts) / total, 0.1, 0.02);
}

TEST(UrgModel, ConvertsToLaserScan) {
  const WorldGeometry g(squareRoom());
  UrgOptions o = noiseless();
  o.mount = Pose2D{0.1, 0.0, 0.0};
  UrgModel urg(o, 1);
  UrgRawScan raw = urg.scan(g, {1.0, 2.0, 0.0}, 1.25);
  raw.ranges_mm[0] = 1;  // an error code
  const LaserScan scan = toLaserScan(raw, o);
  ASSERT_EQ(scan.ranges_m.size(), 682u);
  EXPECT_DOUBLE_EQ(scan.time_s, 1.25);
  EXPECT_NEAR(scan.bearing_rad(384 - 44), 0.0, 1e-12);
  EXPECT_NEAR(scan.ranges_m[384 - 44], 2.9f, 1e-6);
  EXPECT_TRUE(scan.isHit(384 - 44));
  EXPECT_FALSE(scan.isHit(0));
  EXPECT_EQ(scan.ranges_m[0], 0.0f);  // the no-return convention, not NaN (a bad value, issue 7)
  for (const float r : scan.ranges_m) EXPECT_TRUE(std::isfinite(r));
  EXPECT_EQ(scan.laser_offset, o.mount);
  // A reading at exactly DMAX is still a hit.
  raw.ranges_mm[1] = 5600;
  EXPECT_TRUE(toLaserScan(raw, o).isHit(1));
}

}  // namespace
}  // namespace slamr::sim
