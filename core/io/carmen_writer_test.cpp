#include "core/io/carmen_writer.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/io/carmen_lines.h"
#include "core/io/carmen_reader.h"
#include "core/io/testing/test_files.h"
#include "core/io/text_parse.h"

namespace slamr {
namespace {

using testing::TempDir;

LaserScan flaserScan(double t, const Pose2D& odom, std::size_t n = 180) {
  LaserScan scan;
  scan.time_s = t;
  scan.angle_min_rad = -std::numbers::pi / 2;
  scan.angle_increment_rad = std::numbers::pi / 180;
  scan.range_max_m = 80.0f;
  for (std::size_t i = 0; i < n; ++i) scan.ranges_m.push_back(0.5f + 0.01f * static_cast<float>(i));
  scan.has_odometry = true;
  scan.odometry_pose = odom;
  scan.laser_offset = {-0.04, 0.0, 0.0};
  return scan;
}

LaserScan hokuyoScan(double t, const Pose2D& odom) {
  LaserScan scan;
  scan.time_s = t;
  scan.angle_min_rad = -2.0862;
  scan.angle_increment_rad = 0.006136;
  scan.range_max_m = 5.6f;
  scan.ranges_m = {0.25f, 5.6f, std::numeric_limits<float>::quiet_NaN(), 3.125f};
  scan.has_odometry = true;
  scan.odometry_pose = odom;
  scan.laser_offset = {0.1, 0.05, 0.02};
  return scan;
}

TEST(CarmenWriter, LineFormats) {
  TagRead read{12.5, "0415D7C3A1", true};
  EXPECT_EQ(formatRfidLine(read, "robot", 2.5), "RFID 0415D7C3A1 1 12.500000 robot 2.500000\n");
  OdometryReading odom{3.0, {1.0, -2.0, 0.5}, 0.25, -0.1};
  EXPECT_EQ(formatOdomLine(odom, "h", 0.0), "ODOM 1.000000 -2.000000 0.500000 0.250000 -0.100000 0.000000 3.000000 h 0.000000\n");
  const std::string flaser = formatFlaserLine(flaserScan(1.0, {}), "h", 0.0);
  EXPECT_EQ(splitFields(flaser).size(), 191u);
  EXPECT_TRUE(flaser.starts_with("FLASER 180 0.500 0.510 "));
  EXPECT_EQ(splitFields(formatRobotLaserLine(hokuyoScan(1.0, {}), "h", 0.0)).size(), 4u + 24u);
}

// A NaN range is a bad value: written as an invalid reading (0), not as range_max, which a reader would take
// for an echo-free beam that clears free space.
TEST(CarmenWriter, NonFiniteRangesAreWrittenAsInvalidReadings) {
  LaserScan scan = hokuyoScan(1.0, {});
  scan.ranges_m[1] = std::numeric_limits<float>::infinity();
  std::string line = formatRobotLaserLine(scan, "h", 0.0);
  line.pop_back();
  const auto parsed = parseRobotLaserFields(splitFields(line), 20000);
  ASSERT_TRUE(parsed) << parsed.error().message;
  ASSERT_EQ(parsed->ranges_m.size(), 4u);
  EXPECT_FLOAT_EQ(parsed->ranges_m[0], 0.25f);
  EXPECT_EQ(parsed->ranges_m[1], 0.0f);
  EXPECT_EQ(parsed->ranges_m[2], 0.0f);
  EXPECT_FLOAT_EQ(parsed->ranges_m[3], 3.125f);
}

// Fuzz finding F3 (docs/hardening.md): a one-beam scan was written with fov 0, which no reader accepts.
TEST(CarmenWriter, OneBeamScanReadsBack) {
  LaserScan scan = hokuyoScan(1.0, {});
  scan.ranges_m = {2.5f};
  std::string line = formatRobotLaserLine(scan, "h", 0.0);
  line.pop_back();  // the newline
  const auto parsed = parseRobotLaserFields(splitFields(line), 20000);
  ASSERT_TRUE(parsed) << parsed.error().message;
  ASSERT_EQ(parsed->ranges_m.size(), 1u);
  EXPECT_FLOAT_EQ(parsed->ranges_m[0], 2.5f);
}

TEST(CarmenWriter, AutoPicksFlaserOnlyWhenAnglesSurvive) {
  EXPECT_TRUE(flaserKeepsAngles(flaserScan(0, {})));
  EXPECT_TRUE(flaserKeepsAngles(flaserScan(0, {}, 181)));
  EXPECT_FALSE(flaserKeepsAngles(hokuyoScan(0, {})));
}

TEST(CarmenWriter, HeaderHasVersionAndParams) {
  MemoryFileStore store;
  MemoryFileSink sink(store, "mem.clf");
  CarmenWriter writer(sink);
  ASSERT_TRUE(writer.writeHeader({{"robot_frontlaser_offset", "-0.04"}}));
  EXPECT_TRUE(sink.buffer().starts_with("# SLAMR-CARMEN 1\n"));
  EXPECT_NE(sink.buffer().find("\nPARAM robot_frontlaser_offset -0.04 "), std::string::npos);
  EXPECT_FALSE(writer.writeHeader({{"bad name", "x"}}));
}

TEST(CarmenWriter, RejectsWhatCannotBeWritten) {
  MemoryFileStore store;
  MemoryFileSink sink(store, "mem.clf");
  CarmenWriter writer(sink);
  EXPECT_FALSE(writer.write(TagRead{1.0, "two words", false}));
  EXPECT_FALSE(writer.write(TagRead{1.0, "", false}));
  EXPECT_FALSE(writer.write(LaserScan{}));
  EXPECT_EQ(writer.messagesWritten(), 0u);
}

TEST(CarmenWriter, RoundTripThroughTheReader) {
  std::vector<Measurement> written = {
      OdometryReading{100.0, {0.0, 0.0, 0.1}, 0.2, 0.0},
      flaserScan(100.05, {0.01, 0.0, 0.1}),
      TagRead{100.07, "0415D7C3A1", false},
      hokuyoScan(100.1, {0.02, 0.001, 0.12}),
      TagRead{100.2, "0415D7C3A1", true},
      OdometryReading{100.3, {0.05, 0.002, -3.1}, 0.2, -0.05},
      flaserScan(100.35, {0.06, 0.003, -3.1}),
  };
  MemoryFileStore store;
  MemoryFileSink sink(store, "log.clf");
  ASSERT_TRUE(writeCarmenLog(sink, written, {{"robot_frontlaser_offset", "-0.04"}}));
  const std::string* text = store.find("log.clf");
  ASSERT_NE(text, nullptr);

  TempDir dir;
  testing::CollectedLog messages;
  auto log = readCarmenLog(dir.write("log.clf", *text), {}, messages.sink());
  ASSERT_TRUE(log) << log.error().message;
  EXPECT_EQ(log->stats.slamr_format_version, 1);
  EXPECT_EQ(log->stats.malformed, 0u);
  EXPECT_EQ(log->stats.skipped_unknown, 0u);
  EXPECT_EQ(log->stats.flaser, 2u);
  EXPECT_EQ(log->stats.robotlaser, 1u);
  ASSERT_EQ(log->measurements.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    ASSERT_EQ(log->measurements[i].index(), written[i].index()) << i;
    EXPECT_NEAR(measurementTime_s(log->measurements[i]), measurementTime_s(written[i]), 1e-6);
  }
  const auto near_pose = [](const Pose2D& a, const Pose2D& b) {
    EXPECT_NEAR(a.x_m, b.x_m, 1e-5);
    EXPECT_NEAR(a.y_m, b.y_m, 1e-5);
    EXPECT_NEAR(normalizeAngle(a.heading_rad - b.heading_rad), 0.0, 1e-5);
  };
  for (std::size_t i : {1u, 3u, 6u}) {
    const auto& in = std::get<LaserScan>(written[i]);
    const auto& out = std::get<LaserScan>(log->measurements[i]);
    EXPECT_NEAR(out.angle_min_rad, in.angle_min_rad, 1e-6);
    EXPECT_NEAR(out.angle_increment_rad, in.angle_increment_rad, 1e-6);
    near_pose(out.odometry_pose, in.odometry_pose);
    near_pose(out.laser_offset, in.laser_offset);
    ASSERT_EQ(out.ranges_m.size(), in.ranges_m.size());
    for (std::size_t k = 0; k < in.ranges_m.size(); ++k) {
      EXPECT_EQ(out.isHit(k), in.isHit(k)) << i << ":" << k;
      if (in.isHit(k)) {
        EXPECT_NEAR(out.ranges_m[k], in.ranges_m[k], 1e-3);
      }
    }
  }
  EXPECT_FLOAT_EQ(std::get<LaserScan>(log->measurements[3]).range_max_m, 5.6f);
  EXPECT_TRUE(std::get<TagRead>(log->measurements[4]).reread);
  EXPECT_EQ(std::get<TagRead>(log->measurements[4]).tag_id, "0415D7C3A1");
  near_pose(std::get<OdometryReading>(log->measurements[5]).pose, std::get<OdometryReading>(written[5]).pose);
  EXPECT_NEAR(std::get<OdometryReading>(log->measurements[5]).angular_velocity_radps, -0.05, 1e-9);
}

}  // namespace
}  // namespace slamr
