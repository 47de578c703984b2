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

// A loaded machine: the laser's thread hands its scans over 0.4 s after the base's readings of the same time.
// Odometry handed on by the merge's 0.25 s bound made every scan late, and the recording stepped back in time
// (devices_sim_test, once in a CI rehearsal). The base's readings now wait for the lagging scans.
TEST(MeasurementPairing, ALaserLaggingBehindTheBaseIsNotLate) {
  std::vector<double> times;
  std::size_t scans = 0;
  MeasurementPairing pairing([&](const Measurement& m) {
    times.push_back(measurementTime_s(m));
    if (std::holds_alternative<LaserScan>(m)) ++scans;
  });
  for (int k = 0; k <= 100; ++k) {
    pairing.push(readingAt(0.02 * k));                                         // the base at 50 Hz
    if (k % 5 == 0 && k >= 20) pairing.push(unpairedScanAt(0.02 * (k - 20)));  // 10 Hz scans, 0.4 s behind
  }
  pairing.finish();
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GE(times[i], times[i - 1]) << "item " << i;
  EXPECT_EQ(scans, 17u);
  EXPECT_EQ(pairing.stats().scans_late, 0u);
  EXPECT_EQ(pairing.stats().odometry_late, 0u);
}

// Beyond every bound (a laser thread stalled for seconds), a scan older than what went on still goes on, as the
// scans of a public log whose lines are not in time order do, and is counted and described.
TEST(MeasurementPairing, AScanOlderThanWhatWentOnIsCountedAndStillHandedOn) {
  std::vector<double> times;
  MeasurementPairing pairing([&](const Measurement& m) { times.push_back(measurementTime_s(m)); });
  for (int k = 0; k <= 200; ++k) pairing.push(readingAt(0.02 * k));  // four seconds of the base alone
  pairing.push(unpairedScanAt(0.5));                                 // a scan from 3.5 s ago
  pairing.push(unpairedScanAt(4.0));
  pairing.finish();
  EXPECT_EQ(pairing.stats().scans_late, 1u);
  EXPECT_EQ(pairing.stats().scans, 2u);
  EXPECT_NE(describeLateData(pairing.stats()).find("1 scans were older than what had gone on already"),
            std::string::npos);
  EXPECT_EQ(describeLateData(MeasurementPairingStats{}), "");
}

}  // namespace
}  // namespace slamr
