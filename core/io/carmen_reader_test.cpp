#include "core/io/carmen_reader.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/io/testing/test_files.h"
#include "core/io/text_parse.h"

namespace slamr {
namespace {

using testing::CollectedLog;
using testing::TempDir;

std::string flaserLine(int n, double t, const Pose2D& laser, const Pose2D& odom, const std::string& range = "2.00") {
  std::string line = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) line += " " + range;
  for (const Pose2D& p : {laser, odom})
    for (const double v : {p.x_m, p.y_m, p.heading_rad}) line.append(" ").append(formatFixed(v, 6));
  line.append(" ").append(formatFixed(t, 6)).append(" host ").append(formatFixed(t - 100.0, 6)).append("\n");
  return line;
}

std::string odomLine(double t, const Pose2D& p) {
  return "ODOM " + formatFixed(p.x_m, 6) + " " + formatFixed(p.y_m, 6) + " " + formatFixed(p.heading_rad, 6) +
         " 0.1 0.0 0.0 " + formatFixed(t, 6) + " host 0.0\n";
}

std::vector<Measurement> readAll(CarmenReader& reader) {
  std::vector<Measurement> out;
  while (auto m = reader.next()) out.push_back(std::move(*m));
  return out;
}

TEST(CarmenReader, ReadsEveryLineTypeInFileOrder) {
  TempDir dir;
  const std::string log = "# CARMEN Logfile\n"
                          "PARAM robot_frontlaser_offset 0.0 nohost 0\n"
                          "ODOM 0.0 0.0 0.0 0.0 0.0 0.0 100.000000 host 0.0\n" +
                          flaserLine(181, 100.5, {1, 2, 0.3}, {1, 2, 0.3}, "81.83") +
                          "RLASER 1 2.0 0 0 0 0 0 0 100.6 host 0.6\n"
                          "TRUEPOS 0 0 0 0 0 0 100.6 host 0.6\n"
                          "MYSTERY 1 2 3\n"
                          "\n"
                          "RFID 0415D7C3A1 0 100.700000 host 0.7\n" +
                          odomLine(101.0, {0.5, 0.0, 0.0});
  const std::string path = dir.write("basic.clf", log);
  CollectedLog messages;
  auto reader = CarmenReader::open(path, {}, messages.sink());
  ASSERT_TRUE(reader) << reader.error().message;
  const auto all = readAll(*reader);
  ASSERT_EQ(all.size(), 4u);
  ASSERT_TRUE(std::holds_alternative<OdometryReading>(all[0]));
  ASSERT_TRUE(std::holds_alternative<LaserScan>(all[1]));
  ASSERT_TRUE(std::holds_alternative<TagRead>(all[2]));
  ASSERT_TRUE(std::holds_alternative<OdometryReading>(all[3]));

  const auto& scan = std::get<LaserScan>(all[1]);
  EXPECT_DOUBLE_EQ(scan.time_s, 100.5);
  EXPECT_EQ(scan.ranges_m.size(), 181u);
  EXPECT_DOUBLE_EQ(scan.angle_min_rad, -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(scan.angle_increment_rad, std::numbers::pi / 180);
  EXPECT_FLOAT_EQ(scan.range_max_m, 80.0f);
  EXPECT_FALSE(scan.isHit(0));  // 81.83 is the log's no-return value
  EXPECT_TRUE(scan.has_odometry);
  EXPECT_EQ(scan.odometry_pose, (Pose2D{1, 2, 0.3}));
  EXPECT_EQ(scan.laser_offset, Pose2D{});
  EXPECT_EQ(std::get<TagRead>(all[2]).tag_id, "0415D7C3A1");
  EXPECT_FALSE(std::get<TagRead>(all[2]).reread);

  const auto& s = reader->stats();
  EXPECT_EQ(s.flaser, 1u);
  EXPECT_EQ(s.odometry, 2u);
  EXPECT_EQ(s.tag_reads, 1u);
  EXPECT_EQ(s.params, 1u);
  EXPECT_EQ(s.comments, 1u);
  EXPECT_EQ(s.blank, 1u);
  EXPECT_EQ(s.skipped_known, 2u);
  EXPECT_EQ(s.skipped_unknown, 1u);
  EXPECT_EQ(s.malformed, 0u);
  EXPECT_EQ(s.no_return_readings, 181u);
  EXPECT_EQ(reader->params().at("robot_frontlaser_offset"), "0.0");
  EXPECT_DOUBLE_EQ(reader->progressFraction(), 1.0);
  EXPECT_TRUE(messages.anyContains("MYSTERY"));
}

TEST(CarmenReader, OffsetFromParamAgreesWithPoses) {
  TempDir dir;
  std::string log = "PARAM robot_frontlaser_offset -0.04 nohost 0\n";
  for (int i = 0; i < 5; ++i) {
    const Pose2D odom{0.3 * i, 0.1 * i, 0.4 * i};
    log += flaserLine(360, 10.0 + i, odom * Pose2D{-0.04, 0, 0}, odom);
  }
  CollectedLog messages;
  auto result = readCarmenLog(dir.write("fr079like.clf", log), {}, messages.sink());
  ASSERT_TRUE(result) << result.error().message;
  ASSERT_EQ(result->measurements.size(), 5u);
  for (const auto& m : result->measurements) EXPECT_EQ(std::get<LaserScan>(m).laser_offset, (Pose2D{-0.04, 0, 0}));
  EXPECT_EQ(result->stats.laser_offset_mismatches, 0u);
  EXPECT_TRUE(messages.warnings.empty());
}

TEST(CarmenReader, OffsetDerivedFromPosesWhenParamMissingOrWrong) {
  TempDir dir;
  std::string body;
  for (int i = 0; i < 4; ++i) {
    const Pose2D odom{1.0 * i, -0.5 * i, -0.7 * i};
    body += flaserLine(180, 10.0 + i, odom * Pose2D{0.12, 0.03, 0.0}, odom);
  }
  {
    auto result = readCarmenLog(dir.write("noparam.clf", body), {}, {});
    ASSERT_TRUE(result);
    const Pose2D offset = std::get<LaserScan>(result->measurements.back()).laser_offset;
    EXPECT_NEAR(offset.x_m, 0.12, 1e-5);
    EXPECT_NEAR(offset.y_m, 0.03, 1e-5);
    EXPECT_NEAR(offset.heading_rad, 0.0, 1e-5);
  }
  {
    CollectedLog messages;
    auto result = readCarmenLog(dir.write("wrongparam.clf", "PARAM robot_frontlaser_offset 0.0 nohost 0\n" + body), {},
                                messages.sink());
    ASSERT_TRUE(result);
    EXPECT_NEAR(std::get<LaserScan>(result->measurements.back()).laser_offset.x_m, 0.12, 1e-5);
    EXPECT_EQ(result->stats.laser_offset_mismatches, 4u);
    ASSERT_EQ(messages.warnings.size(), 1u);  // said once, not per line
    EXPECT_NE(messages.warnings[0].find("wrongparam.clf:2"), std::string::npos) << messages.warnings[0];
  }
}

TEST(CarmenReader, DriftingLaserPoseIsNotTakenAsAnOffset) {
  TempDir dir;
  std::string log = "PARAM robot_frontlaser_offset 0.05 nohost 0\n";
  for (int i = 0; i < 6; ++i) {
    const Pose2D odom{0.5 * i, 0, 0};
    const Pose2D corrected{0.5 * i + 0.02 * i, 0.01 * i, 0.005 * i};  // a SLAM-corrected pose drifting away
    log += flaserLine(180, 10.0 + i, corrected, odom);
  }
  CollectedLog messages;
  auto result = readCarmenLog(dir.write("corrected.clf", log), {}, messages.sink());
  ASSERT_TRUE(result);
  EXPECT_EQ(std::get<LaserScan>(result->measurements.back()).laser_offset, (Pose2D{0.05, 0, 0}));
  EXPECT_TRUE(messages.anyContains("changes"));
}

TEST(CarmenReader, BackwardsTimestampsKeptCountedAndReportedOnce) {
  TempDir dir;
  std::string log;
  const double times[] = {10.0, 10.2, 10.1, 10.3, 9.5, 10.4};
  for (double t : times) log += flaserLine(180, t, {}, {});
  CollectedLog messages;
  auto result = readCarmenLog(dir.write("order.clf", log), {}, messages.sink());
  ASSERT_TRUE(result);
  ASSERT_EQ(result->measurements.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(measurementTime_s(result->measurements[i]), times[i]);
  EXPECT_EQ(result->stats.backwards_timestamps, 2u);
  EXPECT_NEAR(result->stats.max_backwards_s, 0.8, 1e-9);
  EXPECT_EQ(result->stats.first_backwards_line, 3u);
  ASSERT_EQ(messages.warnings.size(), 1u);
  EXPECT_NE(messages.warnings[0].find("2 timestamps go backwards"), std::string::npos) << messages.warnings[0];
}

TEST(CarmenReader, MalformedLinesAreNamedCountedAndSkipped) {
  TempDir dir;
  std::string good = flaserLine(180, 10.0, {}, {});
  std::string short_line = good.substr(0, good.size() / 2) + "\n";
  std::string nan_line = flaserLine(180, 11.0, {}, {}, "nan");
  std::string log = good + short_line + "ODOM 1 2 x 0 0 0 1 host 1\n" + nan_line + "1.0 2.0 3.0\n" + flaserLine(180, 12.0, {}, {});
  CollectedLog messages;
  auto result = readCarmenLog(dir.write("bad.clf", log), {}, messages.sink());
  ASSERT_TRUE(result);
  EXPECT_EQ(result->stats.flaser, 2u);
  EXPECT_EQ(result->stats.malformed, 4u);
  EXPECT_EQ(result->stats.first_malformed_line, 2u);
  for (const char* place : {"bad.clf:2:", "bad.clf:3:", "bad.clf:4:", "bad.clf:5:"})
    EXPECT_TRUE(messages.anyContains(place)) << place;
}

TEST(CarmenReader, RangeMaxOverrideAndCap) {
  TempDir dir;
  const std::string path = dir.write("r.clf", flaserLine(180, 1.0, {}, {}, "30.00"));
  CarmenReadOptions options;
  options.range_max_override_m = 25.0;
  auto result = readCarmenLog(path, options, {});
  ASSERT_TRUE(result);
  const auto& scan = std::get<LaserScan>(result->measurements[0]);
  EXPECT_FLOAT_EQ(scan.range_max_m, 25.0f);
  EXPECT_FALSE(scan.isHit(0));
  EXPECT_EQ(result->stats.no_return_readings, 180u);
}

TEST(CarmenReader, RobotLaserKeepsItsAnglesAndOffset) {
  TempDir dir;
  const std::string line = "ROBOTLASER1 0 -1.566433 3.141593 0.017453 81.900000 0.010000 0 3 1.0 2.0 81.91 0 "
                           "10.22 5.0 0.0 10.0 5.0 0.0 0 0 0 0 0 500.25 zoidberg2 1.0\n";
  CollectedLog messages;
  auto result = readCarmenLog(dir.write("rl.clf", line), {}, messages.sink());
  ASSERT_TRUE(result) << result.error().message;
  const auto& scan = std::get<LaserScan>(result->measurements[0]);
  EXPECT_DOUBLE_EQ(scan.angle_min_rad, -1.566433);
  EXPECT_DOUBLE_EQ(scan.angle_increment_rad, 0.017453);
  EXPECT_FLOAT_EQ(scan.range_max_m, 80.0f);  // stated 81.9 is capped so 81.83 codes are no-hits too
  EXPECT_TRUE(scan.isHit(1));
  EXPECT_FALSE(scan.isHit(2));
  EXPECT_NEAR(scan.laser_offset.x_m, 0.22, 1e-9);
  EXPECT_EQ(scan.odometry_pose, (Pose2D{10.0, 5.0, 0.0}));
  EXPECT_DOUBLE_EQ(scan.time_s, 500.25);
  EXPECT_EQ(result->stats.robotlaser, 1u);
}

TEST(CarmenReader, OptionsCanDropOdometryAndTags) {
  TempDir dir;
  const std::string path = dir.write("o.clf", odomLine(1.0, {}) + flaserLine(180, 1.1, {}, {}) + "RFID AB 0 1.2 h 0\n");
  CarmenReadOptions options;
  options.include_odometry = false;
  options.include_tag_reads = false;
  auto result = readCarmenLog(path, options, {});
  ASSERT_TRUE(result);
  EXPECT_EQ(result->measurements.size(), 1u);
  EXPECT_EQ(result->stats.odometry, 1u);
  EXPECT_EQ(result->stats.tag_reads, 1u);
}

TEST(CarmenReader, ReadsOurVersionLine) {
  TempDir dir;
  auto result = readCarmenLog(dir.write("v.clf", "# SLAMR-CARMEN 1\n" + flaserLine(180, 1.0, {}, {})), {}, {});
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(result->stats.slamr_format_version, 1);
}

// A newer format may hold lines this reader would misread: refused, not guessed at (issue 7).
TEST(CarmenReader, RefusesALogFromANewerVersion) {
  TempDir dir;
  auto result = readCarmenLog(dir.write("v.clf", "# SLAMR-CARMEN 7\n" + flaserLine(180, 1.0, {}, {})), {}, {});
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("v.clf:1: written by a newer SLAM-R (log format version 7"), std::string::npos)
      << result.error().message;
}

}  // namespace
}  // namespace slamr
