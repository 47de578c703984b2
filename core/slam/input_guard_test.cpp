#include "core/slam/input_guard.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace slamr {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Captured {
  std::vector<std::string> warnings;
  LogSink sink() {
    return [this](LogLevel level, const std::string& message) {
      if (level == LogLevel::Warning) warnings.push_back(message);
    };
  }
};

LaserScan goodScan(double time_s) {
  LaserScan scan;
  scan.time_s = time_s;
  scan.angle_increment_rad = 0.01;
  scan.range_min_m = 0.02f;
  scan.range_max_m = 5.6f;
  scan.ranges_m = {1.0f, 2.0f, 3.0f};
  return scan;
}

TEST(InputGuard, AcceptsFiniteInputSilently) {
  Captured log;
  InputGuard guard;
  guard.setLogSink(log.sink());
  EXPECT_TRUE(guard.acceptOdometry({1.0, {1.0, 2.0, 0.5}, 0.0, 0.0}));
  EXPECT_TRUE(guard.acceptScan(goodScan(1.0)));
  EXPECT_TRUE(guard.acceptScan(goodScan(1.1)));
  EXPECT_EQ(guard.stats(), BadInputStats{});
  EXPECT_TRUE(log.warnings.empty());
}

TEST(InputGuard, RefusesNonFiniteOdometryAndScanGeometry) {
  Captured log;
  InputGuard guard;
  guard.setLogSink(log.sink());
  EXPECT_FALSE(guard.acceptOdometry({1.0, {kNaN, 0.0, 0.0}, 0.0, 0.0}));
  EXPECT_FALSE(guard.acceptOdometry({kNaN, {0.0, 0.0, 0.0}, 0.0, 0.0}));
  LaserScan bad_angle = goodScan(1.0);
  bad_angle.angle_increment_rad = kNaN;
  EXPECT_FALSE(guard.acceptScan(bad_angle));
  LaserScan bad_odometry = goodScan(1.0);
  bad_odometry.has_odometry = true;
  bad_odometry.odometry_pose.heading_rad = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(guard.acceptScan(bad_odometry));
  LaserScan bad_offset = goodScan(1.0);
  bad_offset.laser_offset.x_m = kNaN;
  EXPECT_FALSE(guard.acceptScan(bad_offset));
  EXPECT_EQ(guard.stats().non_finite_odometry, 2u);
  EXPECT_EQ(guard.stats().non_finite_scans, 3u);
  ASSERT_EQ(log.warnings.size(), 2u);  // the first of each kind; the others only counted
  EXPECT_NE(log.warnings[0].find("odometry"), std::string::npos) << log.warnings[0];
  EXPECT_NE(log.warnings[1].find("dropped"), std::string::npos) << log.warnings[1];
}

TEST(InputGuard, KeepsScansWithNaNRangesOrAClockGoingBackButCountsThem) {
  Captured log;
  InputGuard guard;
  guard.setLogSink(log.sink());
  LaserScan nan_ranges = goodScan(5.0);
  nan_ranges.ranges_m[1] = std::numeric_limits<float>::quiet_NaN();
  nan_ranges.ranges_m[2] = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(guard.acceptScan(nan_ranges));
  EXPECT_TRUE(guard.acceptScan(goodScan(2.0)));  // 3 s back: a new time base, warned once
  EXPECT_TRUE(guard.acceptScan(goodScan(2.1)));
  EXPECT_EQ(guard.stats().non_finite_ranges, 1u);
  EXPECT_EQ(guard.stats().time_backwards, 1u);
  ASSERT_EQ(log.warnings.size(), 2u);
  EXPECT_NE(log.warnings[0].find("NaN/inf"), std::string::npos) << log.warnings[0];
  EXPECT_NE(log.warnings[1].find("goes back from 5.000 s to 2.000 s"), std::string::npos) << log.warnings[1];
}

TEST(InputGuard, WarnsOnThe1st10th100thOccurrenceOnly) {
  Captured log;
  InputGuard guard;
  guard.setLogSink(log.sink());
  for (int i = 0; i < 250; ++i) guard.noteEmptyScan(0.1 * i);
  EXPECT_EQ(guard.stats().empty_scans, 250u);
  EXPECT_EQ(guard.stats().total(), 250u);
  ASSERT_EQ(log.warnings.size(), 3u);
  EXPECT_NE(log.warnings[0].find("(1 so far)"), std::string::npos) << log.warnings[0];
  EXPECT_NE(log.warnings[1].find("(10 so far)"), std::string::npos) << log.warnings[1];
  EXPECT_NE(log.warnings[2].find("(100 so far)"), std::string::npos) << log.warnings[2];
}

TEST(InputGuard, NamesTheOdometryJump) {
  Captured log;
  InputGuard guard;
  guard.setLogSink(log.sink());
  guard.noteOdometryJump(2048.0, 5.0, 3.5);
  EXPECT_EQ(guard.stats().odometry_jumps, 1u);
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_NE(log.warnings[0].find("jumps 2048.0 m (limit 5.0 m)"), std::string::npos) << log.warnings[0];
  EXPECT_NE(log.warnings[0].find("re-anchored"), std::string::npos) << log.warnings[0];
}

}  // namespace
}  // namespace slamr
