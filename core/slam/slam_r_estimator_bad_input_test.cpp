// Issue 7, bad values at the estimator's entry points: each is warned about and counted, and the map is
// exactly the map the same run gives without the bad input (or with the bad beams read as invalid).
#include "core/slam/slam_r_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
constexpr float kInff = std::numeric_limits<float>::infinity();
constexpr int kScans = 16;

// A straight run along +x in steps of 1/16 m at heading 0: every pose and odometry value is a binary
// fraction, so an odometry frame shifted by 2048 m gives bit-identical increments.
Pose2D truthAt(int k) { return {-1.0 + 0.0625 * k, 0.5, 0.0}; }

LaserScan scanAt(int k, bool with_odometry = true) {
  static const auto walls = testing::syntheticRoom();
  LaserScan scan = testing::scanFrom(walls, truthAt(k), 0.1 * k, truthAt(k));
  scan.has_odometry = with_odometry;
  return scan;
}

OdometryReading odometryAt(int k) { return {0.1 * k - 0.01, truthAt(k), 0.0, 0.0}; }

std::vector<Measurement> scansWithOdometry() {
  std::vector<Measurement> run;
  for (int k = 0; k < kScans; ++k) run.emplace_back(scanAt(k));
  return run;
}

struct Outcome {
  GridSnapshot map;
  Pose2D pose;
  BadInputStats bad;
  std::vector<std::string> warnings;
};

Outcome feed(const std::vector<Measurement>& run) {
  Outcome out;
  SlamREstimator estimator{SlamOptions{}};
  estimator.setLogSink([&out](LogLevel level, const std::string& message) {
    if (level == LogLevel::Warning) out.warnings.push_back(message);
  });
  for (const Measurement& m : run) {
    if (const auto* scan = std::get_if<LaserScan>(&m)) estimator.addScan(*scan);
    if (const auto* odometry = std::get_if<OdometryReading>(&m)) estimator.addOdometry(*odometry);
  }
  out.map = estimator.mapSnapshot();
  out.pose = estimator.pose();
  out.bad = estimator.badInputs();
  return out;
}

bool finite(const Pose2D& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.heading_rad); }

void expectSameMap(const Outcome& bad, const Outcome& reference) {
  EXPECT_EQ(bad.map.width_cells, reference.map.width_cells);
  EXPECT_EQ(bad.map.height_cells, reference.map.height_cells);
  EXPECT_EQ(bad.map.origin_x_m, reference.map.origin_x_m);
  EXPECT_EQ(bad.map.origin_y_m, reference.map.origin_y_m);
  EXPECT_TRUE(bad.map.cells == reference.map.cells) << "the bad input changed the map";
  EXPECT_TRUE(finite(bad.pose));
  EXPECT_EQ(bad.pose.x_m, reference.pose.x_m);
  EXPECT_EQ(bad.pose.y_m, reference.pose.y_m);
  EXPECT_EQ(bad.pose.heading_rad, reference.pose.heading_rad);
}

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const auto& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(SlamREstimatorBadInput, CleanRunRaisesNoWarning) {
  const Outcome clean = feed(scansWithOdometry());
  EXPECT_EQ(clean.bad, BadInputStats{});
  EXPECT_TRUE(clean.warnings.empty());
  EXPECT_NEAR(clean.pose.x_m, truthAt(kScans - 1).x_m, 0.05);  // the reference itself is sound
}

TEST(SlamREstimatorBadInput, NaNOdometryReadingIsIgnored) {
  std::vector<Measurement> reference, bad;
  for (int k = 0; k < kScans; ++k) {
    for (auto* run : {&reference, &bad}) run->emplace_back(odometryAt(k));
    if (k == 6) {
      bad.emplace_back(OdometryReading{0.6, {kNaN, 0.5, 0.0}, 0.0, 0.0});
      bad.emplace_back(OdometryReading{0.6, {0.0, 0.5, std::numeric_limits<double>::infinity()}, 0.0, 0.0});
    }
    for (auto* run : {&reference, &bad}) run->emplace_back(scanAt(k, /*with_odometry=*/false));
  }
  const Outcome out = feed(bad);
  expectSameMap(out, feed(reference));
  EXPECT_EQ(out.bad.non_finite_odometry, 2u);
  ASSERT_EQ(out.warnings.size(), 1u);  // counted twice, said once
  EXPECT_TRUE(mentions(out.warnings, "odometry at 0.600 s is not finite")) << out.warnings[0];
}

TEST(SlamREstimatorBadInput, ScanWithNonFiniteGeometryOrOdometryIsDropped) {
  std::vector<Measurement> bad = scansWithOdometry();
  LaserScan nan_angle = scanAt(7);
  nan_angle.angle_increment_rad = kNaN;
  LaserScan nan_odometry = scanAt(7);
  nan_odometry.odometry_pose.x_m = kNaN;
  LaserScan nan_time = scanAt(7);
  nan_time.time_s = kNaN;
  bad.insert(bad.begin() + 7, {nan_angle, nan_odometry, nan_time});
  const Outcome out = feed(bad);
  expectSameMap(out, feed(scansWithOdometry()));
  EXPECT_EQ(out.bad.non_finite_scans, 3u);
  EXPECT_EQ(out.bad.total(), 3u);
  EXPECT_TRUE(mentions(out.warnings, "dropped"));
}

TEST(SlamREstimatorBadInput, NaNAndInfRangesCountAsInvalidReadings) {
  std::vector<Measurement> reference = scansWithOdometry(), bad = scansWithOdometry();
  auto& with_nan = std::get<LaserScan>(bad[5]);
  auto& with_zero = std::get<LaserScan>(reference[5]);
  for (std::size_t i = 0; i < with_nan.ranges_m.size(); i += 7) {
    with_nan.ranges_m[i] = i % 2 ? kNaNf : (i % 3 ? kInff : -kInff);
    with_zero.ranges_m[i] = 0.0f;  // below range_min: a reading that carries no information
  }
  const Outcome out = feed(bad);
  expectSameMap(out, feed(reference));
  EXPECT_EQ(out.bad.non_finite_ranges, 1u);
  EXPECT_TRUE(mentions(out.warnings, "NaN/inf ranges"));
}

TEST(SlamREstimatorBadInput, ScanWithZeroValidBeamsLeavesTheMapAlone) {
  std::vector<Measurement> bad = scansWithOdometry();
  LaserScan blind = scanAt(8);  // the robot stands still at scan 8 while the laser sees nothing valid
  blind.time_s += 0.05;
  std::fill(blind.ranges_m.begin(), blind.ranges_m.end(), 0.0f);
  LaserScan all_nan = blind;
  all_nan.time_s += 0.01;
  std::fill(all_nan.ranges_m.begin(), all_nan.ranges_m.end(), kNaNf);
  bad.insert(bad.begin() + 9, {blind, all_nan});
  const Outcome out = feed(bad);
  expectSameMap(out, feed(scansWithOdometry()));
  EXPECT_EQ(out.bad.empty_scans, 2u);
  EXPECT_EQ(out.bad.non_finite_ranges, 1u);
  EXPECT_TRUE(mentions(out.warnings, "has no valid beam, map not updated"));
}

TEST(SlamREstimatorBadInput, TimeJumpBackwardsIsWarnedOnceAndChangesNothing) {
  std::vector<Measurement> bad = scansWithOdometry();
  for (int k = 10; k < kScans; ++k) std::get<LaserScan>(bad[static_cast<std::size_t>(k)]).time_s -= 100.0;
  const Outcome out = feed(bad);
  expectSameMap(out, feed(scansWithOdometry()));
  EXPECT_EQ(out.bad.time_backwards, 1u);
  ASSERT_EQ(out.warnings.size(), 1u);
  EXPECT_TRUE(mentions(out.warnings, "scan time goes back from 0.900 s to -99.000 s")) << out.warnings[0];
}

// The odometry frame jumps 2048 m while the robot stands still at scan 5 (a driver restart, a counter
// glitch) and carries on from there: warned, the pose does not teleport, the grid does not grow, and
// odometry is re-anchored, so the rest of the run is mapped exactly as without the jump.
TEST(SlamREstimatorBadInput, OdometryJumpOfKilometresIsADiscontinuity) {
  std::vector<Measurement> reference = scansWithOdometry(), bad = scansWithOdometry();
  LaserScan still = scanAt(5);
  still.time_s += 0.05;
  reference.insert(reference.begin() + 6, still);
  bad.insert(bad.begin() + 6, still);
  for (std::size_t i = 6; i < bad.size(); ++i) std::get<LaserScan>(bad[i]).odometry_pose.x_m += 2048.0;
  const Outcome out = feed(bad);
  const Outcome ref = feed(reference);
  expectSameMap(out, ref);
  EXPECT_NEAR(out.pose.x_m, truthAt(kScans - 1).x_m, 0.05);
  EXPECT_EQ(out.bad.odometry_jumps, 1u);
  ASSERT_EQ(out.warnings.size(), 1u);
  EXPECT_TRUE(mentions(out.warnings, "odometry jumps 2048.0 m")) << out.warnings[0];
}

}  // namespace
}  // namespace slamr
