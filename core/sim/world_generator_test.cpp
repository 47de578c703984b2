// The world generator: a seed gives one world (the same bytes every time), every kind generates worlds that
// pass the validator for seeds 1-20, and the files read back as written.
#include "core/sim/world_generator.h"

#include <gtest/gtest.h>

#include "core/sim/drive_script.h"
#include "core/sim/world_parser.h"
#include "core/sim/world_writer.h"

namespace slamr::sim {
namespace {

constexpr WorldKind kKinds[] = {WorldKind::Room, WorldKind::LShape, WorldKind::UShape,
                                WorldKind::Corridor, WorldKind::Office, WorldKind::Mixed};

TEST(WorldGenerator, KindNamesReadBack) {
  for (WorldKind k : kKinds) EXPECT_EQ(worldKindFromName(worldKindName(k)), k);
  EXPECT_FALSE(worldKindFromName("castle"));
}

TEST(WorldGenerator, ASeedGivesTheSameFilesEveryTime) {
  for (WorldKind k : kKinds) {
    const WorldCandidate a = generateCandidate(7, k), b = generateCandidate(7, k);
    EXPECT_EQ(writeWorld(a.world), writeWorld(b.world)) << worldKindName(k);
    EXPECT_EQ(writeDriveScript(a.drive), writeDriveScript(b.drive));
    EXPECT_NE(writeWorld(a.world), writeWorld(generateCandidate(8, k).world)) << worldKindName(k);
  }
}

TEST(WorldGenerator, FilesReadBackAsWrittenWithAccentedLabels) {
  bool accented = false;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const WorldCandidate c = generateCandidate(seed, WorldKind::Room);
    ParseReport report;
    auto world = parseWorld(writeWorld(c.world), "gen", &report);
    ASSERT_TRUE(world) << world.error().message;
    EXPECT_EQ(report.bad_lines, 0) << (report.messages.empty() ? "" : report.messages[0]);
    EXPECT_EQ(*world, c.world);
    auto drive = parseDriveScript(writeDriveScript(c.drive), "gen");
    ASSERT_TRUE(drive);
    EXPECT_EQ(*drive, c.drive);
    for (const WorldTag& t : c.world.tags) accented |= t.label.find("\xC3") != std::string::npos;  // á é í ó ...
  }
  EXPECT_TRUE(accented);
}

TEST(WorldGenerator, AFailedSeedIsRegeneratedFromDerivedSeeds) {
  // A check that refuses the first two candidates (named after the seed they came from).
  const WorldCheck refuse_two = [](const World& w, const DriveScript& d) {
    ValidationReport r = validateWorld(w, d);
    if (w.name == "gen_room_5" || w.name == "gen_room_" + std::to_string(attemptSeed(5, 1))) r.stalled = true;
    return r;
  };
  auto a = generateWorld(5, WorldKind::Room, 12, refuse_two), b = generateWorld(5, WorldKind::Room, 12, refuse_two);
  ASSERT_TRUE(a && b) << (a ? "" : a.error().message);
  EXPECT_EQ(a->attempts, 3);
  EXPECT_EQ(a->used_seed, attemptSeed(5, 2));
  EXPECT_NE(a->used_seed, attemptSeed(5, 1));
  EXPECT_EQ(a->name, "gen_room_5");  // files keep the asked seed's name
  EXPECT_EQ(writeWorld(a->world), writeWorld(b->world));
  EXPECT_EQ(a->world.name, "gen_room_5");
  EXPECT_EQ(a->drive.world, "gen_room_5");
  // Giving up is an error naming the seed and the last failure.
  auto none = generateWorld(5, WorldKind::Room, 2, refuse_two);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("seed 5"), std::string::npos);
  EXPECT_NE(none.error().message.find("collision-free: NO"), std::string::npos);
}

class EveryKind : public ::testing::TestWithParam<WorldKind> {};

TEST_P(EveryKind, SeedsOneToTwentyGenerateAndValidate) {
  int tags = 0, regenerated = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto g = generateWorld(seed, GetParam());
    ASSERT_TRUE(g) << g.error().message;
    EXPECT_TRUE(g->validation.ok()) << g->validation.summary();
    EXPECT_EQ(g->seed, seed);
    EXPECT_EQ(g->used_seed, attemptSeed(seed, g->attempts - 1));
    EXPECT_LE(g->world.tags.size(), 12u);
    tags += static_cast<int>(g->world.tags.size());
    regenerated += g->attempts > 1;
  }
  EXPECT_GT(tags, 20) << "the kind should carry tags on most seeds";
  EXPECT_LT(regenerated, 10) << "most seeds should pass at the first attempt";
}

INSTANTIATE_TEST_SUITE_P(Kinds, EveryKind, ::testing::ValuesIn(kKinds),
                         [](const auto& p) { return std::string(worldKindName(p.param)); });

TEST(WorldGenerator, KindsCoverTheirSizes) {
  double longest_corridor = 0.0, largest_room = 0.0, smallest_room = 1e9;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto extent = [](const World& w) {
      double x = 0.0, y = 0.0;
      for (const Wall& wall : w.walls) x = std::max({x, wall.a.x_m, wall.b.x_m}), y = std::max({y, wall.a.y_m, wall.b.y_m});
      return std::pair{x, y};
    };
    const auto [cx, cy] = extent(generateCandidate(seed, WorldKind::Corridor).world);
    longest_corridor = std::max(longest_corridor, cx);
    const auto [rx, ry] = extent(generateCandidate(seed, WorldKind::Room).world);
    largest_room = std::max(largest_room, std::max(rx, ry));
    smallest_room = std::min(smallest_room, std::min(rx, ry));
  }
  EXPECT_GT(longest_corridor, 20.0);  // far end walls beyond the URG's 5.6 m
  EXPECT_GT(largest_room, 11.0);
  EXPECT_LT(smallest_room, 6.0);
}

}  // namespace
}  // namespace slamr::sim
