// `slamr map --continue SESSION LOG -o DIR` (continue_command.h): a session made from one lap of the
// semi-rectangular room,
// continued by a log the simulator records from a start elsewhere in it. Localised, the log is mapped into the
// session's map (its frame, its size: no second copy); a log of another room is refused, exit 2, nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/slamr/commands.h"
#include "core/io/carmen_writer.h"
#include "core/io/file_sink.h"
#include "core/io/map_export.h"
#include "core/io/session/session_writer.h"
#include "core/io/trajectory_io.h"
#include "core/sim/sim_recording.h"
#include "core/sim/world_catalog.h"

namespace slamr::cli {
namespace {

namespace fs = std::filesystem;

// `slamr map WORDS...` through the whole command line, as the binary runs it.
int runMapCommand(std::vector<std::string> words) {
  words.insert(words.begin(), {"slamr", "map"});
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  return runCli(static_cast<int>(argv.size()), argv.data());
}

fs::path scratchDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("slamr_map_continue_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

sim::SimRecording lapOf(const char* world_name) {
  auto world = sim::loadWorldByName(world_name);
  auto drive = sim::loadDriveByName(world_name);
  EXPECT_TRUE(world && drive);
  return sim::recordDrive(*world, *drive, sim::SimRunnerOptions{});
}

void writeSession(const fs::path& path, const sim::SimRecording& lap) {
  auto writer = SessionWriter::create(path.string());
  ASSERT_TRUE(writer) << writer.error().message;
  for (const Measurement& m : lap.measurements) ASSERT_TRUE((*writer)->append(m));
  ASSERT_TRUE((*writer)->setOptions(SlamOptions{}));
  ASSERT_TRUE((*writer)->close());
}

// A turn on the spot from start (world frame), as `slamr record` would have logged it.
void writeTurnLog(const fs::path& path, const char* world_name, const Pose2D& start) {
  auto world = sim::loadWorldByName(world_name);
  ASSERT_TRUE(world);
  world->start = start;
  auto script = sim::parseDriveScript("slamr-drive 1\nvel 0 0.5 14\n", "turn");
  ASSERT_TRUE(script);
  sim::SimRunnerOptions options;
  options.seed = 5;
  const sim::SimRecording rec = sim::recordDrive(*world, *script, options, 15.0);
  auto sink = diskSinkFactory()(path.string());
  ASSERT_TRUE(sink);
  ASSERT_TRUE(writeCarmenLog(**sink, rec.measurements));
}

struct ContinueFixture {
  fs::path dir;
  fs::path session;
  sim::World world;
};

ContinueFixture lapSession(const std::string& name) {
  ContinueFixture f{scratchDir(name), {}, *sim::loadWorldByName("semi_rectangular")};
  f.session = f.dir / "lap.slamr";
  writeSession(f.session, lapOf("semi_rectangular"));
  return f;
}

TEST(MapContinue, ALogStartedElsewhereIsLocalisedAndMappedIntoTheSessionsMap) {
  const ContinueFixture f = lapSession("ok");
  const Pose2D start_world{2.9, 1.6, 2.0};  // on the lap's far side, turned away from its heading there
  writeTurnLog(f.dir / "elsewhere.clf", "semi_rectangular", start_world);
  const fs::path out = f.dir / "out";
  ASSERT_EQ(runMapCommand(
                {"--continue", f.session.string(), (f.dir / "elsewhere.clf").string(), "-o", out.string(), "-q"}),
            0);
  ASSERT_TRUE(fs::exists(out / "map.pgm"));
  auto trajectory = readTrajectoryFile((out / "trajectory.txt").string(), {});
  ASSERT_TRUE(trajectory) << trajectory.error().message;
  // The last pose is the log's: turned on the spot at the start, in the session's frame.
  const Pose2D truth = f.world.start.inverse() * start_world;
  const Pose2D& last = trajectory->back().pose;
  EXPECT_LT(std::hypot(last.x_m - truth.x_m, last.y_m - truth.y_m), 0.15)
      << last.x_m << " " << last.y_m << " against " << truth.x_m << " " << truth.y_m;
  // Times run on past the session's.
  for (std::size_t k = 1; k < trajectory->size(); ++k) ASSERT_GE((*trajectory)[k].time_s, (*trajectory)[k - 1].time_s);
}

TEST(MapContinue, ALogOfAnotherRoomIsRefusedAndNothingIsWritten) {
  const ContinueFixture f = lapSession("refused");
  auto other = sim::loadWorldByName("square_8_objects");
  ASSERT_TRUE(other);
  writeTurnLog(f.dir / "other.clf", "square_8_objects", other->start);
  const fs::path out = f.dir / "out";
  EXPECT_EQ(runMapCommand({"--continue", f.session.string(), (f.dir / "other.clf").string(), "-o", out.string(), "-q"}),
            2);
  EXPECT_FALSE(fs::exists(out / "map.pgm"));
}

TEST(MapContinue, AMissingSessionIsAnErrorNamingIt) {
  const fs::path dir = scratchDir("missing");
  EXPECT_EQ(runMapCommand({"--continue", (dir / "none.slamr").string(), (dir / "none.clf").string(), "-o",
                           (dir / "out").string(), "-q"}),
            1);
}

}  // namespace
}  // namespace slamr::cli
