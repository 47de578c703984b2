#include <gtest/gtest.h>

#include "core/io/session/session_reader.h"
#include "core/io/session/session_schema.h"
#include "core/io/session/testing/session_test_util.h"
#include "core/io/session/session_writer.h"
#include "core/io/testing/test_files.h"

namespace slamr {
namespace {

TEST(SessionRoundTrip, EveryPartComesBack) {
  testing::TempDir dir;
  const std::string path = dir.file("s.slamr");
  const auto stream = testing::sampleStream(50);
  // The first tag's object was carried twice (a moved object's history, format version 2).
  const std::vector<TagRecord> tags{
      {"0415AB66C2", "door, \"east\"", true, 1.5, -2.25, 3, 12.5, {{5.0, 0, 0, 1.2, 0}, {9.5, 1.2, 0, 1.5, -2.25}}},
      {"04FFFFFFFF", "", false, 0.0, 0.0, 0, 0.0, {}}};
  const std::vector<TimedPose> trajectory{{100.0, {0.0, 0.0, 0.0}}, {101.5, {0.25, -0.125, 0.1 / 3.0}}};
  SlamOptions options;
  options.front_end.map.hit_quality = 42;
  options.front_end.map.resolution_m = 0.1 / 3.0;
  const GridSnapshot grid = testing::sampleGrid();
  {
    auto writer = SessionWriter::create(path);
    ASSERT_TRUE(writer) << writer.error().message;
    for (const auto& m : stream) ASSERT_TRUE((*writer)->append(m));
    ASSERT_TRUE((*writer)->setTags(tags));
    ASSERT_TRUE((*writer)->setTrajectory(trajectory));
    ASSERT_TRUE((*writer)->setMap(grid));
    ASSERT_TRUE((*writer)->setOptions(options));
    ASSERT_TRUE((*writer)->setParam("source", "carmen:fr079.log"));
    // Two continued runs (format version 3): a refused first look is not recorded, only decisions that mapped. The
    // first began at row 12 and was localised after a Retry (v4); the second's start is unknown (as a v3 record's).
    ASSERT_TRUE((*writer)->addRelocalisation({20, 7.5, Pose2D{2.9, 1.6, 2.0}, 0.8125, 12}));
    ASSERT_TRUE((*writer)->addRelocalisation({40, 0.1 / 3.0, Pose2D{-1.0, 0.5, -3.0}, 0.5, std::nullopt}));
    auto closed = (*writer)->close();
    ASSERT_TRUE(closed) << closed.error().message;
  }
  testing::CollectedLog log;
  auto data = SessionReader::open(path, log.sink());
  ASSERT_TRUE(data) << data.error().message;
  EXPECT_TRUE(log.warnings.empty());
  EXPECT_EQ(data->format_version, kSessionFormatVersion);
  EXPECT_TRUE(data->clean_shutdown);
  EXPECT_EQ(data->skipped_rows, 0u);
  ASSERT_EQ(data->measurements.size(), stream.size());
  for (std::size_t i = 0; i < stream.size(); ++i) EXPECT_TRUE(testing::sameMeasurement(data->measurements[i], stream[i])) << i;
  EXPECT_EQ(data->tags, tags);
  ASSERT_EQ(data->trajectory.size(), 2u);
  EXPECT_EQ(data->trajectory[1].time_s, 101.5);
  EXPECT_EQ(data->trajectory[1].pose.heading_rad, 0.1 / 3.0);
  ASSERT_TRUE(data->map);
  EXPECT_EQ(data->map->width_cells, grid.width_cells);
  EXPECT_EQ(data->map->height_cells, grid.height_cells);
  EXPECT_EQ(data->map->origin_x_m, grid.origin_x_m);
  EXPECT_EQ(data->map->cells, grid.cells);
  EXPECT_EQ(data->options.front_end.map.hit_quality, 42);
  EXPECT_EQ(data->options.front_end.map.resolution_m, 0.1 / 3.0);
  ASSERT_EQ(data->relocalisations.size(), 2u);
  EXPECT_EQ(data->relocalisations[0].first_measurement, 20u);
  EXPECT_EQ(data->relocalisations[0].start_time_s, 7.5);
  EXPECT_EQ(data->relocalisations[0].start_map.heading_rad, 2.0);
  EXPECT_EQ(data->relocalisations[0].score, 0.8125);
  EXPECT_EQ(data->relocalisations[1].first_measurement, 40u);
  EXPECT_EQ(data->relocalisations[1].start_time_s, 0.1 / 3.0);
  EXPECT_EQ(data->relocalisations[1].start_map.x_m, -1.0);
  EXPECT_EQ(data->relocalisations[0].run_first_measurement, std::optional<std::uint64_t>{12});
  EXPECT_FALSE(data->relocalisations[1].run_first_measurement);
  ASSERT_EQ(data->params.size(), 1u);
  EXPECT_EQ(data->params[0].second, "carmen:fr079.log");
  auto recovery = needsRecovery(path);
  ASSERT_TRUE(recovery);
  EXPECT_FALSE(*recovery);
}

TEST(SessionRoundTrip, ReplacingTablesKeepsOnlyTheLatest) {
  testing::TempDir dir;
  const std::string path = dir.file("s.slamr");
  auto writer = SessionWriter::create(path);
  ASSERT_TRUE(writer);
  ASSERT_TRUE((*writer)->setTrajectory({{1.0, {}}, {2.0, {}}, {3.0, {}}}));
  ASSERT_TRUE((*writer)->setTrajectory({{9.0, {}}}));
  GridSnapshot small = testing::sampleGrid();
  ASSERT_TRUE((*writer)->setMap(small));
  small.width_cells = 1;
  small.height_cells = 2;
  small.cells = {1, 2};
  ASSERT_TRUE((*writer)->setMap(small));
  ASSERT_TRUE((*writer)->close());
  auto data = SessionReader::open(path);
  ASSERT_TRUE(data);
  ASSERT_EQ(data->trajectory.size(), 1u);
  EXPECT_EQ(data->trajectory[0].time_s, 9.0);
  ASSERT_TRUE(data->map);
  EXPECT_EQ(data->map->cells, (std::vector<std::uint16_t>{1, 2}));
}

TEST(SessionRoundTrip, FlushMakesRowsVisibleToAReaderWhileRecording) {
  testing::TempDir dir;
  const std::string path = dir.file("s.slamr");
  auto writer = SessionWriter::create(path, SessionWriterOptions{.commit_interval_s = 3600.0});
  ASSERT_TRUE(writer);
  for (const auto& m : testing::sampleStream(10)) ASSERT_TRUE((*writer)->append(m));
  ASSERT_TRUE((*writer)->flush());
  ASSERT_TRUE((*writer)->append(testing::sampleStream(1)[0]));  // still in an open batch
  auto data = SessionReader::open(path);
  ASSERT_TRUE(data) << data.error().message;
  EXPECT_EQ(data->measurements.size(), 10u);
  EXPECT_FALSE(data->clean_shutdown);
  auto recovery = needsRecovery(path);
  ASSERT_TRUE(recovery);
  EXPECT_TRUE(*recovery);
  ASSERT_TRUE((*writer)->close());
  EXPECT_FALSE((*writer)->append(testing::sampleStream(1)[0]));
  EXPECT_EQ(SessionReader::open(path)->measurements.size(), 11u);
}

TEST(SessionRoundTrip, CreateRefusesAnExistingFile) {
  testing::TempDir dir;
  const std::string path = dir.write("s.slamr", "keep me");
  auto writer = SessionWriter::create(path);
  ASSERT_FALSE(writer);
  EXPECT_NE(writer.error().message.find("already exists"), std::string::npos);
}

TEST(SessionRoundTrip, OpenExistingContinuesAndClosesCleanly) {
  testing::TempDir dir;
  const std::string path = dir.file("s.slamr");
  const auto stream = testing::sampleStream(6);
  {
    auto writer = SessionWriter::create(path);
    ASSERT_TRUE(writer);
    for (int i = 0; i < 3; ++i) ASSERT_TRUE((*writer)->append(stream[static_cast<std::size_t>(i)]));
  }  // destructor closes
  {
    auto writer = SessionWriter::openExisting(path);
    ASSERT_TRUE(writer) << writer.error().message;
    EXPECT_TRUE(*needsRecovery(path));
    for (int i = 3; i < 6; ++i) ASSERT_TRUE((*writer)->append(stream[static_cast<std::size_t>(i)]));
    ASSERT_TRUE((*writer)->close());
  }
  auto data = SessionReader::open(path);
  ASSERT_TRUE(data);
  ASSERT_EQ(data->measurements.size(), 6u);
  EXPECT_TRUE(testing::sameMeasurement(data->measurements[5], stream[5]));
  EXPECT_FALSE(*needsRecovery(path));
}

}  // namespace
}  // namespace slamr
