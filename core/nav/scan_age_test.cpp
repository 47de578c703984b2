#include "core/nav/scan_age.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/nav/safety_layer.h"
#include "core/nav/testing/fake_scan.h"

namespace slamr::nav {
namespace {

TEST(ScanAge, IsNowLessTheStampNeverNegative) {
  EXPECT_NEAR(scanAge_s(100.25, 100.0), 0.25, 1e-12);
  EXPECT_EQ(scanAge_s(99.9999, 100.0), 0.0);  // two threads' reads of one clock crossed
  EXPECT_EQ(scanAge_s(100.0, std::numeric_limits<double>::quiet_NaN()), 0.0);
}

TEST(ScanAge, TheStepRunsAtTheScansHostTimePlusItsAge) {
  LaserScan scan;
  scan.time_s = 50.0;
  scan.sensor_time_s = 12.0;  // another clock: the age was measured on it
  EXPECT_DOUBLE_EQ(agedStepTime_s(scan, 0.3), 50.3);
}

// What the age is for: the safety layer stepped at the aged time refuses to translate on a scan older than
// max_scan_age_s, and brakes earlier for a younger one that is not fresh.
TEST(ScanAge, AnOldScanAtItsAgedTimeStopsTranslationAFreshOneDoesNot) {
  const SafetyLayer safety;
  const LaserScan scan = testing::fakeScan({}, {{0.8, -2.0, 0.8, 2.0}}, 10.0);
  const SafetyVerdict old_scan = safety.apply({0.4, 0.0}, &scan, agedStepTime_s(scan, scanAge_s(10.8, 10.0)));
  EXPECT_TRUE(old_scan.stopped);
  EXPECT_EQ(old_scan.command.linear_mps, 0.0);
  const SafetyVerdict fresh = safety.apply({0.4, 0.0}, &scan, agedStepTime_s(scan, scanAge_s(10.0, 10.0)));
  EXPECT_FALSE(fresh.stopped);
  EXPECT_GT(fresh.command.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(fresh.command.linear_mps, 0.4);  // 0.4 m/s stops within the wall's 0.54 m
  // 0.45 s old: still evidence, but the base goes on that much longer before a command can brake it.
  const SafetyVerdict aged = safety.apply({0.4, 0.0}, &scan, agedStepTime_s(scan, scanAge_s(10.45, 10.0)));
  EXPECT_TRUE(aged.limited);
  EXPECT_FALSE(aged.stopped);
  EXPECT_LT(aged.command.linear_mps, 0.4);
}

TEST(ScanAgeMeter, KeepsTheLastTheMeanAndTheLargest) {
  ScanAgeMeter meter;
  EXPECT_FALSE(meter.last_s());
  EXPECT_EQ(meter.count(), 0);
  EXPECT_EQ(meter.mean_s(), 0.0);
  EXPECT_NEAR(meter.measure(10.1, 10.0), 0.1, 1e-12);
  EXPECT_NEAR(meter.measure(10.5, 10.2), 0.3, 1e-12);
  EXPECT_NEAR(meter.measure(10.6, 10.6), 0.0, 1e-12);
  ASSERT_TRUE(meter.last_s());
  EXPECT_NEAR(*meter.last_s(), 0.0, 1e-12);
  EXPECT_EQ(meter.count(), 3);
  EXPECT_NEAR(meter.mean_s(), 0.4 / 3.0, 1e-12);
  EXPECT_NEAR(meter.max_s(), 0.3, 1e-12);
  meter.reset();
  EXPECT_FALSE(meter.last_s());
  EXPECT_EQ(meter.max_s(), 0.0);
}

}  // namespace
}  // namespace slamr::nav
