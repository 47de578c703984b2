#include "core/io/trajectory_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/io/testing/test_files.h"

namespace slamr {
namespace {

TEST(TrajectoryIo, FormatIsVersionedAndSixDecimals) {
  const std::string text = formatTrajectory({{976052857.3375301, {1.0, -2.5, 0.25}}});
  EXPECT_TRUE(text.starts_with("# slamr trajectory v1\n"));
  EXPECT_NE(text.find("\n976052857.337530 1.000000 -2.500000 0.250000\n"), std::string::npos);
}

TEST(TrajectoryIo, RoundTrip) {
  std::vector<TimedPose> in = {{1.5, {0.1, 0.2, 0.3}}, {2.25, {-4.0, 5.125, -3.0}}, {2.0, {1, 1, 1}}};
  testing::CollectedLog messages;
  TrajectoryReadStats stats;
  auto out = parseTrajectory(formatTrajectory(in), "t.txt", messages.sink(), &stats);
  ASSERT_TRUE(out);
  ASSERT_EQ(out->size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR((*out)[i].time_s, in[i].time_s, 1e-9);
    EXPECT_NEAR((*out)[i].pose.x_m, in[i].pose.x_m, 1e-6);
    EXPECT_NEAR((*out)[i].pose.y_m, in[i].pose.y_m, 1e-6);
    EXPECT_NEAR((*out)[i].pose.heading_rad, in[i].pose.heading_rad, 1e-6);
  }
  EXPECT_EQ(stats.version, 1);
  EXPECT_EQ(stats.malformed, 0u);
  EXPECT_TRUE(messages.all.empty());
}

TEST(TrajectoryIo, NewerVersionIsRefusedWithItsPlace) {
  const std::string text = "# slamr trajectory v2\n# timestamp x y theta\n1.0 0 0 0\n";
  testing::CollectedLog messages;
  auto out = parseTrajectory(text, "future.txt", messages.sink(), nullptr);
  ASSERT_FALSE(out);
  EXPECT_NE(out.error().message.find("future.txt:1: trajectory format v2 is newer than this program reads (v1)"),
            std::string::npos)
      << out.error().message;
  // Our own version and foreign files without the header still read.
  EXPECT_TRUE(parseTrajectory("# slamr trajectory v1\n1.0 0 0 0\n", "now.txt", messages.sink(), nullptr));
  EXPECT_TRUE(parseTrajectory("1.0 0 0 0\n", "foreign.txt", messages.sink(), nullptr));
}

TEST(TrajectoryIo, CommentsToleratedMalformedLinesReported) {
  const std::string text = "# some other header\n\n1.0 0 0 0\n1.5 0 0\n2.0 0 zero 0\n  # indented comment\n3.0 1 2 3\n";
  testing::CollectedLog messages;
  TrajectoryReadStats stats;
  auto out = parseTrajectory(text, "traj.txt", messages.sink(), &stats);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->size(), 2u);
  EXPECT_EQ(stats.malformed, 2u);
  EXPECT_EQ(stats.version, 0);
  ASSERT_EQ(messages.warnings.size(), 2u);
  EXPECT_NE(messages.warnings[0].find("traj.txt:4"), std::string::npos);
  EXPECT_NE(messages.warnings[1].find("traj.txt:5"), std::string::npos);
}

TEST(TrajectoryIo, NothingValidIsAnError) {
  EXPECT_FALSE(parseTrajectory("garbage here\nmore garbage\n", "g", {}));
  auto empty = parseTrajectory("# slamr trajectory v1\n", "e", {});
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->empty());
}

TEST(TrajectoryIo, ExportThroughSinkAndReadFile) {
  testing::TempDir dir;
  const std::vector<TimedPose> in = {{10.0, {1, 2, 0.5}}};
  ASSERT_TRUE(exportTrajectory(in, dir.file("t.txt"), diskSinkFactory()));
  auto out = readTrajectoryFile(dir.file("t.txt"), {});
  ASSERT_TRUE(out);
  ASSERT_EQ(out->size(), 1u);
  EXPECT_DOUBLE_EQ((*out)[0].pose.y_m, 2.0);
  EXPECT_FALSE(readTrajectoryFile(dir.file("missing.txt"), {}));
}

// TUM: "t x y z qx qy qz qw", the heading as a rotation about z, as evo reads it ('#' lines are comments there).
TEST(TrajectoryIo, TumFormatHasTheHeadingAsAQuaternionAboutZ) {
  const std::string text = formatTrajectoryTum({{976052857.3375301, {1.0, -2.5, 0.5}}, {2.0, {0, 0, -3.0}}});
  EXPECT_TRUE(text.starts_with("# slamr tum v1\n# timestamp tx ty tz qx qy qz qw\n")) << text;
  std::istringstream lines(text);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(lines, line)) {
    if (line.starts_with("#")) continue;
    std::istringstream fields(line);
    std::vector<double> row;
    for (double v; fields >> v;) row.push_back(v);
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0].size(), 8u);
  EXPECT_NEAR(rows[0][0], 976052857.337530, 1e-6);
  EXPECT_DOUBLE_EQ(rows[0][1], 1.0);
  EXPECT_DOUBLE_EQ(rows[0][2], -2.5);
  EXPECT_DOUBLE_EQ(rows[0][3], 0.0);
  EXPECT_DOUBLE_EQ(rows[0][4], 0.0);
  EXPECT_DOUBLE_EQ(rows[0][5], 0.0);
  EXPECT_NEAR(rows[0][6], std::sin(0.25), 1e-9);
  EXPECT_NEAR(rows[0][7], std::cos(0.25), 1e-9);
  // The heading comes back from the quaternion: 2·atan2(qz, qw).
  EXPECT_NEAR(2.0 * std::atan2(rows[1][6], rows[1][7]), -3.0, 1e-8);
}

TEST(TrajectoryIo, FormatFollowsTheExtensionThroughTheSink) {
  MemoryFileStore store;
  const std::vector<TimedPose> in = {{10.0, {1, 2, 0.5}}};
  EXPECT_EQ(trajectoryFormatOfPath("out/trajectory.tum"), TrajectoryFormat::Tum);
  EXPECT_EQ(trajectoryFormatOfPath("out/trajectory.txt"), TrajectoryFormat::Slamr);
  ASSERT_TRUE(exportTrajectory(in, "t.tum", memorySinkFactory(store), TrajectoryFormat::Tum));
  ASSERT_TRUE(store.find("t.tum"));
  EXPECT_NE(store.find("t.tum")->find("\n10.000000 1.000000 2.000000 0.000000 0.000000 0.000000 0.247403959 0.968912422\n"),
            std::string::npos)
      << *store.find("t.tum");
}

}  // namespace
}  // namespace slamr
