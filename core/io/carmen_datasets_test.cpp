// The reader against the real benchmark logs (read in place; skipped when the data is absent).
#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "core/io/carmen_reader.h"
#include "core/io/testing/test_files.h"

namespace slamr {
namespace {

using testing::CollectedLog;
using testing::datasetPath;

#define REQUIRE_DATASET(var, name)                                          \
  const std::string var = datasetPath(name);                                \
  if (var.empty()) GTEST_SKIP() << name << " not found in " SLAMR_DATASETS_DIR

const LaserScan& firstScan(const CarmenLog& log) {
  for (const auto& m : log.measurements)
    if (const auto* scan = std::get_if<LaserScan>(&m)) return *scan;
  throw std::logic_error("no scan");
}

TEST(CarmenDatasets, Intel) {
  REQUIRE_DATASET(path, "intel.clf");
  CollectedLog messages;
  auto log = readCarmenLog(path, {}, messages.sink());
  ASSERT_TRUE(log) << log.error().message;
  const auto& s = log->stats;
  EXPECT_EQ(s.lines, 40557u);
  EXPECT_EQ(s.flaser, 13631u);
  EXPECT_EQ(s.odometry, 26915u);
  EXPECT_EQ(s.params, 2u);
  EXPECT_EQ(s.comments, 9u);
  EXPECT_EQ(s.malformed, 0u);
  EXPECT_EQ(s.laser_offset_mismatches, 0u);
  // 631 FLASER lines are out of order; ODOM lines may add their own.
  EXPECT_GE(s.backwards_timestamps, 631u);
  EXPECT_EQ(log->measurements.size(), 13631u + 26915u);
  const LaserScan& scan = firstScan(*log);
  EXPECT_EQ(scan.ranges_m.size(), 180u);
  EXPECT_DOUBLE_EQ(scan.time_s, 976052857.337530);
  EXPECT_DOUBLE_EQ(scan.angle_increment_rad, std::numbers::pi / 180);
  EXPECT_EQ(scan.laser_offset, Pose2D{});
  EXPECT_GT(s.no_return_readings, 60000u);  // 68313 readings at 81.83
  EXPECT_TRUE(messages.anyContains("go backwards"));
}

TEST(CarmenDatasets, Fr079OffsetFromParamAndPoses) {
  REQUIRE_DATASET(path, "fr079.clf");
  CollectedLog messages;
  auto log = readCarmenLog(path, {}, messages.sink());
  ASSERT_TRUE(log) << log.error().message;
  EXPECT_EQ(log->stats.flaser, 4934u);
  EXPECT_EQ(log->stats.odometry, 8951u);
  EXPECT_EQ(log->stats.params, 187u);
  EXPECT_EQ(log->stats.malformed, 0u);
  EXPECT_EQ(log->stats.laser_offset_mismatches, 0u);
  const LaserScan& scan = firstScan(*log);
  EXPECT_EQ(scan.ranges_m.size(), 360u);
  EXPECT_EQ(scan.laser_offset, (Pose2D{-0.04, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(scan.angle_increment_rad, std::numbers::pi / 360);
  EXPECT_EQ(log->params.at("robot_frontlaser_offset"), "-0.04");
  EXPECT_TRUE(messages.warnings.empty()) << messages.warnings.front();
}

TEST(CarmenDatasets, MitCsailHasNoOdomLines) {
  REQUIRE_DATASET(path, "mit-csail.clf");
  auto log = readCarmenLog(path, {}, {});
  ASSERT_TRUE(log) << log.error().message;
  EXPECT_EQ(log->stats.flaser, 1988u);
  EXPECT_EQ(log->stats.odometry, 0u);
  EXPECT_EQ(log->stats.malformed, 0u);
  const LaserScan& scan = firstScan(*log);
  EXPECT_EQ(scan.ranges_m.size(), 361u);
  EXPECT_TRUE(scan.has_odometry);
}

TEST(CarmenDatasets, FrClinicRobotLaser) {
  REQUIRE_DATASET(path, "fr-clinic_robotlaser.clf");
  auto log = readCarmenLog(path, {}, {});
  ASSERT_TRUE(log) << log.error().message;
  EXPECT_EQ(log->stats.robotlaser, 6917u);
  EXPECT_EQ(log->stats.malformed, 0u);
  EXPECT_EQ(log->stats.laser_offset_mismatches, 0u);
  const LaserScan& scan = firstScan(*log);
  EXPECT_EQ(scan.ranges_m.size(), 181u);
  EXPECT_DOUBLE_EQ(scan.angle_min_rad, -1.570796);
  EXPECT_NEAR(scan.laser_offset.x_m, 0.22, 1e-5);
  EXPECT_FLOAT_EQ(scan.range_max_m, 80.0f);
}

TEST(CarmenDatasets, StreamingProgressIsMonotonic) {
  REQUIRE_DATASET(path, "mit-csail.clf");
  auto reader = CarmenReader::open(path, {}, {});
  ASSERT_TRUE(reader);
  double last = reader->progressFraction();
  EXPECT_EQ(last, 0.0);
  while (reader->next()) {
    EXPECT_GE(reader->progressFraction(), last);
    last = reader->progressFraction();
  }
  EXPECT_DOUBLE_EQ(last, 1.0);
}

}  // namespace
}  // namespace slamr
