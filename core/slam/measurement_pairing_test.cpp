#include "core/slam/measurement_pairing.h"

#include <gtest/gtest.h>

#include <vector>

namespace slamr {
namespace {

LaserScan unpairedScanAt(double t) {
  LaserScan s;
  s.time_s = t;
  s.has_odometry = false;
  return s;
}

OdometryReading readingAt(double t) {
  OdometryReading r;
  r.time_s = t;
  r.pose = {t, 0.0, 0.0};
  return r;
}

// The base starts streaming after the laser: its first readings are older than scans that already went on
// without odometry. Written as they came, they made a recording step back in time (seen under load in
// devices_sim_test); they still pair the later scans, but are not handed on out of order.
TEST(MeasurementPairing, OdometryOlderThanWhatWentOnIsNotHandedOnOutOfOrder) {
  std::vector<double> times;
  std::vector<bool> paired;
  MeasurementPairing pairing([&](const Measurement& m) {
    times.push_back(measurementTime_s(m));
    if (const auto* scan = std::get_if<LaserScan>(&m)) paired.push_back(scan->has_odometry);
  });
  for (int k = 0; k <= 10; ++k) pairing.push(unpairedScanAt(0.1 * k));  // the laser alone for a second
  for (int k = 0; k <= 30; ++k) {
    pairing.push(readingAt(0.05 + 0.1 * k));  // the base, from 0.05 s on
    if (k >= 11) pairing.push(unpairedScanAt(0.1 * k));
  }
  pairing.finish();
  ASSERT_FALSE(times.empty());
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GE(times[i], times[i - 1]) << "item " << i;
  EXPECT_GT(pairing.stats().odometry_late, 0u);
  // The late readings were not wasted: the scans the base's stream brackets got the odometry of their own time.
  ASSERT_GE(paired.size(), 20u);
  EXPECT_TRUE(paired.back());
  EXPECT_FALSE(paired.front());
}

}  // namespace
}  // namespace slamr
