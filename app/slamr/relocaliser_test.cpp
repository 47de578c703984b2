// The localisation phase that drives (core/slam/relocaliser.h), end to end in the simulator: a room mapped once,
// the robot put at random starts of its mapped free area and driven from there (relocalisation_drive.h); every
// accepted localisation is checked against the truth (wrong beyond 0.3 m or 10 degrees). In the square room,
// symmetric under quarter turns but for its objects, the drive's submap still fits a rotated pose almost as well:
// those are refused, never guessed.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "app/slamr/relocalisation_drive.h"
#include "app/slamr/relocalisation_trial.h"
#include "core/sim/world_catalog.h"
#include "core/slam/estimator_factory.h"

namespace slamr::cli {
namespace {

SavedRoom savedRoom(const char* world_name) {
  auto world = sim::loadWorldByName(world_name);
  auto drive = sim::loadDriveByName(world_name);
  EXPECT_TRUE(world && drive);
  auto room = mapRoomOnce(*world, *drive, SlamOptions{});
  EXPECT_TRUE(room) << (room ? "" : room.error().message);
  return *room;
}

struct DriveTally {
  int accepted = 0;
  int wrong = 0;
  int tried = 0;
};

DriveTally driveFromRandomStarts(const SavedRoom& room, int count, std::uint64_t seed) {
  DriveTally t;
  const std::vector<Pose2D> starts = randomMappedStarts(room, count, seed);
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const TrialOutcome out = relocaliseFrom(room, starts[k], 200 + k);
    ++t.tried;
    if (std::getenv("SLAMR_RELOC_DEBUG"))
      std::printf("%zu: %s err %.3f m %.3f rad\n", k, out.result.describe().c_str(), out.error_m, out.error_rad);
    if (!out.accepted()) continue;
    ++t.accepted;
    if (out.wrong()) {
      ++t.wrong;
      ADD_FAILURE() << "wrong localisation at start " << k << ": " << out.result.describe() << ", off by "
                    << out.error_m << " m, " << out.error_rad << " rad";
    }
  }
  std::printf("relocaliser: %d of %d localised within 10 s, %d wrong\n", t.accepted, t.tried, t.wrong);
  return t;
}

TEST(Relocaliser, DrivingLocalisesStartsOfTheAsymmetricRoom) {
  const DriveTally t = driveFromRandomStarts(savedRoom("semi_rectangular"), 4, 11);
  EXPECT_EQ(t.tried, 4);
  EXPECT_EQ(t.wrong, 0);
  EXPECT_GE(t.accepted, 3);
}

// Measured: 0 of 6 accepted turning on the spot, 0 of 5 driving; every one refused as ambiguous (rival within 3 %).
TEST(Relocaliser, InTheSymmetricSquareRoomADriveIsRefusedRatherThanGuessed) {
  const DriveTally t = driveFromRandomStarts(savedRoom("square_8_objects"), 2, 11);
  EXPECT_EQ(t.tried, 2);
  EXPECT_EQ(t.wrong, 0);
}

// What breaks the square room's symmetry is a tag read: driving past a tagged object (its reader reaches 0.12 m)
// makes the next search a tag-prior one, around where the saved session keeps that tag.
TEST(Relocaliser, InTheSymmetricSquareRoomADrivePastATagLocalises) {
  const SavedRoom room = savedRoom("square_8_objects");
  int accepted = 0, tried = 0;
  for (const char* label : {"1", "3", "5"}) {
    const sim::WorldTag* tag = nullptr;
    for (const sim::WorldTag& t : room.world.tags)
      if (t.label == label) tag = &t;
    ASSERT_NE(tag, nullptr) << label;
    const auto pass = tagPassDrive(room.world, *tag);
    ASSERT_TRUE(pass) << label;
    const TrialOutcome out = relocaliseAlong(room, pass->start_world, pass->drive, 13.0, 300 + tried);
    ++tried;
    EXPECT_FALSE(out.wrong()) << "tag " << label << ": " << out.result.describe() << ", off by " << out.error_m;
    accepted += out.accepted() ? 1 : 0;
    if (std::getenv("SLAMR_RELOC_DEBUG")) std::printf("tag %s: %s\n", label, out.result.describe().c_str());
  }
  EXPECT_EQ(accepted, tried);
}

TEST(Relocaliser, InAnotherRoomItGivesUpWithAReasonRatherThanGuess) {
  const SavedRoom square = savedRoom("square_8_objects");
  SavedRoom elsewhere = savedRoom("semi_rectangular");
  const std::vector<Pose2D> starts = randomMappedStarts(elsewhere, 2, 5);
  elsewhere.map = square.map;  // the saved map is not of the room the robot is in
  elsewhere.tags.clear();
  for (const Pose2D& start : starts) {
    const TrialOutcome out = relocaliseFrom(elsewhere, start, 9);
    EXPECT_EQ(out.result.state, RelocaliserState::kFailed) << out.result.describe();
    EXPECT_NE(out.result.describe().find("not localised"), std::string::npos) << out.result.describe();
    EXPECT_LE(out.result.elapsed_s, 10.2);
  }
}

TEST(Relocaliser, DataWithoutScansFailsSayingSo) {
  Relocaliser relocaliser(GridSnapshot{}, {}, SlamOptions{});
  relocaliser.push(OdometryReading{0.1, {}, 0.0, 0.0});
  relocaliser.finish();
  EXPECT_EQ(relocaliser.result().state, RelocaliserState::kFailed);
  EXPECT_NE(relocaliser.result().describe().find("no laser scans"), std::string::npos);
}

}  // namespace
}  // namespace slamr::cli
