#include "core/io/carmen_lines.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/io/text_parse.h"

namespace slamr {
namespace {

constexpr double kPi = std::numbers::pi;

std::string flaser(int n, const std::string& range = "1.5") {
  std::string line = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) line += " " + range;
  return line + " 1.0 2.0 0.5 1.1 2.1 0.6 976052857.337530 nohost 0.000246";
}

TEST(CarmenLines, FlaserFieldsAndGuessedAngles) {
  const std::string line = flaser(180);
  const auto fields = splitFields(line);
  ASSERT_EQ(fields.size(), 191u);
  auto parsed = parseFlaserFields(fields, 20000);
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(parsed->ranges_m.size(), 180u);
  EXPECT_FLOAT_EQ(parsed->ranges_m[0], 1.5f);
  EXPECT_DOUBLE_EQ(parsed->start_angle_rad, -kPi / 2);
  EXPECT_DOUBLE_EQ(parsed->angle_increment_rad, kPi / 180);
  EXPECT_DOUBLE_EQ(parsed->max_range_m, 80.0);
  EXPECT_EQ(parsed->laser_pose, (Pose2D{1.0, 2.0, 0.5}));
  EXPECT_EQ(parsed->robot_pose, (Pose2D{1.1, 2.1, 0.6}));
  EXPECT_DOUBLE_EQ(parsed->ipc_time_s, 976052857.337530);
  EXPECT_DOUBLE_EQ(parsed->logger_time_s, 0.000246);
}

TEST(CarmenLines, GuessesMatchReadlog) {
  EXPECT_DOUBLE_EQ(carmenGuessAngleIncrement_rad(181), kPi / 180);
  EXPECT_DOUBLE_EQ(carmenGuessAngleIncrement_rad(361), kPi / 360);
  EXPECT_DOUBLE_EQ(carmenGuessAngleIncrement_rad(360), kPi / 360);
  EXPECT_DOUBLE_EQ(carmenGuessAngleIncrement_rad(401), kPi / 720);
  EXPECT_DOUBLE_EQ(carmenGuessFov_rad(180), kPi * 179 / 180);
  EXPECT_DOUBLE_EQ(carmenGuessFov_rad(360), kPi * 179.5 / 180);
  // Unusual counts spread 180 degrees over n-1 steps.
  EXPECT_DOUBLE_EQ(carmenGuessAngleIncrement_rad(91), kPi / 90);
}

TEST(CarmenLines, FlaserRejectsInconsistentCountsAndBadNumbers) {
  auto parse = [](const std::string& line) { return parseFlaserFields(splitFields(line), 20000); };
  EXPECT_FALSE(parse(flaser(180) + " extra"));
  std::string missing = flaser(180);
  missing.erase(missing.rfind(' '));
  EXPECT_FALSE(parse(missing));
  EXPECT_FALSE(parse(flaser(5, "nan")));
  EXPECT_FALSE(parse(flaser(5, "inf")));
  EXPECT_FALSE(parse(flaser(5, "1.5x")));
  EXPECT_FALSE(parse(flaser(5, "1e39")));  // finite as a double, infinite as the float we store
  EXPECT_FALSE(parse("FLASER -3 1 2 3"));
  EXPECT_FALSE(parse("FLASER 0 1 2 3 4 5 6 7 host 9"));
  const auto huge = parse("FLASER 999999999999 1 2 3");
  ASSERT_FALSE(huge);
  EXPECT_NE(huge.error().message.find("limit"), std::string::npos);
  // Under the limit, but the line is far too short: refused before anything is allocated for n.
  EXPECT_FALSE(parseFlaserFields(splitFields("FLASER 4000000 1 2 3"), 5000000));
}

TEST(CarmenLines, RobotLaserWithRemissions) {
  std::string line = "ROBOTLASER1 0 -1.566433 3.141593 0.017453 81.900000 0.010000 0 3 1.0 2.0 81.91 2 0.5 0.6 "
                     "158.534463 22.290457 -0.038853 158.314629 22.299002 -0.038853 0.1 0.2 0 0 0 "
                     "1232660662.934033 zoidberg2 2184.717540";
  auto parsed = parseRobotLaserFields(splitFields(line), 20000);
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(parsed->ranges_m.size(), 3u);
  EXPECT_DOUBLE_EQ(parsed->start_angle_rad, -1.566433);
  EXPECT_DOUBLE_EQ(parsed->angle_increment_rad, 0.017453);
  EXPECT_DOUBLE_EQ(parsed->max_range_m, 81.9);
  EXPECT_DOUBLE_EQ(parsed->laser_pose.x_m, 158.534463);
  EXPECT_DOUBLE_EQ(parsed->robot_pose.x_m, 158.314629);
  EXPECT_DOUBLE_EQ(parsed->ipc_time_s, 1232660662.934033);
  // A remission count that does not fit the line is corruption.
  std::string bad = line;
  bad.replace(bad.find(" 2 0.5"), 6, " 7 0.5");
  EXPECT_FALSE(parseRobotLaserFields(splitFields(bad), 20000));
  std::string zero_res = line;
  zero_res.replace(zero_res.find("0.017453"), 8, "0.000000");
  EXPECT_FALSE(parseRobotLaserFields(splitFields(zero_res), 20000));
}

// Fuzz finding F2 (docs/hardening.md): the bearings come from the resolution, so a fov that looks fine
// does not make 4 beams 2.5 rad apart (7.5 rad in all) plausible.
TEST(CarmenLines, RobotLaserRefusesBeamsSpanningMoreThanATurn) {
  const std::string line = "ROBOTLASER1 0 -1.5 3.14 2.500 81.9 0.01 0 4 1 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 "
                           "12.5 host 12.6";
  const auto parsed = parseRobotLaserFields(splitFields(line), 20000);
  ASSERT_FALSE(parsed);
  EXPECT_NE(parsed.error().message.find("full turn"), std::string::npos) << parsed.error().message;
  std::string fine = line;
  fine.replace(fine.find("2.500"), 5, "1.0");
  EXPECT_TRUE(parseRobotLaserFields(splitFields(fine), 20000)) << "3 rad of beams is a real scanner";
}

// Fuzz finding F11: one beam spans nothing, so the full-turn check passed a 15 rad resolution; the writer gives a
// one-beam scan its resolution as fov, which the reader then refused. A resolution over a turn is refused now.
TEST(CarmenLines, RobotLaserRefusesAResolutionOverATurnEvenForOneBeam) {
  const std::string line = "ROBOTLASER1 0 -1.5 3.14 15.05 50 0.01 0 1 1 0 0 0 0 0 0 0 0 0 0 0 0 12.5 host 12.6";
  const auto parsed = parseRobotLaserFields(splitFields(line), 20000);
  ASSERT_FALSE(parsed);
  EXPECT_NE(parsed.error().message.find("implausible"), std::string::npos) << parsed.error().message;
  std::string fine = line;
  fine.replace(fine.find("15.05"), 5, "0.0175");
  EXPECT_TRUE(parseRobotLaserFields(splitFields(fine), 20000)) << parseRobotLaserFields(splitFields(fine), 20000)
                                                                      .error().message;
}

TEST(CarmenLines, OdomRfidParam) {
  auto odom = parseOdomFields(splitFields("ODOM 1.0 2.0 -0.5 0.3 0.1 0.0 12.5 host 0.5"));
  ASSERT_TRUE(odom);
  EXPECT_EQ(odom->pose, (Pose2D{1.0, 2.0, -0.5}));
  EXPECT_DOUBLE_EQ(odom->linear_velocity_mps, 0.3);
  EXPECT_DOUBLE_EQ(odom->angular_velocity_radps, 0.1);
  EXPECT_DOUBLE_EQ(odom->time_s, 12.5);
  EXPECT_FALSE(parseOdomFields(splitFields("ODOM 1.0 2.0 -0.5 0.3 0.1 0.0 12.5 host")));

  auto rfid = parseRfidFields(splitFields("RFID 0415D7C3A1 1 12.5 host 0.5"));
  ASSERT_TRUE(rfid);
  EXPECT_EQ(rfid->tag_id, "0415D7C3A1");
  EXPECT_TRUE(rfid->reread);
  EXPECT_DOUBLE_EQ(rfid->time_s, 12.5);
  EXPECT_FALSE(parseRfidFields(splitFields("RFID 0415D7C3A1 2 12.5 host 0.5")));

  auto param = parseParamFields(splitFields("PARAM robot_frontlaser_offset 0.0 nohost 0"));
  ASSERT_TRUE(param);
  EXPECT_EQ(param->first, "robot_frontlaser_offset");
  EXPECT_EQ(param->second, "0.0");
}

TEST(TextParse, StrictNumbers) {
  EXPECT_EQ(parseFiniteDouble("1.25"), 1.25);
  EXPECT_EQ(parseFiniteDouble("+2"), 2.0);
  EXPECT_EQ(parseFiniteDouble("-1e-3"), -1e-3);
  EXPECT_FALSE(parseFiniteDouble(""));
  EXPECT_FALSE(parseFiniteDouble("1.2.3"));
  EXPECT_FALSE(parseFiniteDouble("NaN"));
  EXPECT_FALSE(parseFiniteDouble("1e999"));
  EXPECT_EQ(parseInteger("180"), 180);
  EXPECT_FALSE(parseInteger("18.0"));
  EXPECT_EQ(splitFields(" a\tb  c\r").size(), 3u);
}

}  // namespace
}  // namespace slamr
