// Semi-dynamic objects: the world format's move lines and the runner carrying objects (and their tags) at sim time.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/sim_world_runner.h"
#include "core/sim/world_parser.h"
#include "core/sim/world_writer.h"

namespace slamr::sim {
namespace {

constexpr const char* kMoving = R"(slamr-world 3
wall 0 0 4 0
box caja 2 1 0.5 0.4
cylinder planta 3 3 0.2
tag 0C000621A5 caja "caja"
move caja 1 3 0.5 at 12.5
move planta 3.5 1 at 20
)";

TEST(ObjectMove, ReadsMoveLinesWithAndWithoutAngle) {
  ParseReport report;
  auto world = parseWorld(kMoving, "m.world", &report);
  ASSERT_TRUE(world) << world.error().message;
  EXPECT_EQ(report.bad_lines, 0);
  ASSERT_EQ(world->moves.size(), 2u);
  EXPECT_EQ(world->moves[0].object, "caja");
  EXPECT_EQ(world->moves[0].centre, (Vec2{1, 3}));
  ASSERT_TRUE(world->moves[0].angle_rad);
  EXPECT_DOUBLE_EQ(*world->moves[0].angle_rad, 0.5);
  EXPECT_DOUBLE_EQ(world->moves[0].at_s, 12.5);
  EXPECT_FALSE(world->moves[1].angle_rad);
}

TEST(ObjectMove, WriterRoundTripsMoves) {
  auto world = parseWorld(kMoving, "m.world");
  ASSERT_TRUE(world);
  auto again = parseWorld(writeWorld(*world), "again");
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(*again, *world);
}

TEST(ObjectMove, OlderVersionsStillReadButRefuseMoveLines) {
  ParseReport report;
  auto world = parseWorld("slamr-world 2\nbox b 0 0 1 1 dark\nmove b 2 2 at 1\n", "old", &report);
  ASSERT_TRUE(world);
  EXPECT_EQ(world->objects.size(), 1u);
  EXPECT_TRUE(world->moves.empty());
  ASSERT_EQ(report.bad_lines, 1);
  EXPECT_NE(report.messages.at(0).find("old:3: the move line needs 'slamr-world 3'"), std::string::npos);
}

TEST(ObjectMove, BadMoveLinesAreReportedWithTheirPlace) {
  ParseReport report;
  auto world =
      parseWorld("slamr-world 3\nbox b 0 0 1 1\nmove ghost 1 1 at 2\nmove b 1 1 2\nmove b 1 1 at -3\n", "bad", &report);
  ASSERT_TRUE(world);
  EXPECT_TRUE(world->moves.empty());
  ASSERT_EQ(report.bad_lines, 3);
  EXPECT_NE(report.messages.at(0).find("bad:4:"), std::string::npos);
  EXPECT_NE(report.messages.at(1).find("bad:5:"), std::string::npos);
  EXPECT_NE(report.messages.at(2).find("bad:3: move of unknown object 'ghost'"), std::string::npos);
}

World roomWithPot(double move_at_s) {
  World w;
  w.walls = {{{0, 0}, {6, 0}}, {{6, 0}, {6, 4}}, {{6, 4}, {0, 4}}, {{0, 4}, {0, 0}}};
  w.start = {1, 2, 0};
  w.objects.push_back({"pot", ShapeKind::Cylinder, {3.0, 2.0}, 0, 0, 0, 0.2});
  w.tags.push_back({"0C000621A5", "pot", "planta", std::nullopt});
  w.moves.push_back({"pot", {3.0, 3.2}, std::nullopt, move_at_s});
  return w;
}

TEST(ObjectMove, RunnerCarriesTheObjectAndItsTagAtTheMoveTime) {
  SimWorldRunner runner(roomWithPot(1.0), SimRunnerOptions{});
  // Straight ahead (+x) from (1, 2) the beam meets the pot's near side at x = 2.8 before the move.
  EXPECT_NEAR(runner.geometry().castRay({1, 2}, 0.0, 10.0).range_m, 1.8, 1e-9);
  runner.advance(0.99);
  EXPECT_EQ(runner.world().objects[0].centre, (Vec2{3.0, 2.0}));
  runner.advance(0.02);
  EXPECT_EQ(runner.world().objects[0].centre, (Vec2{3.0, 3.2}));
  EXPECT_NEAR(runner.geometry().castRay({1, 2}, 0.0, 10.0).range_m, 5.0, 1e-9);  // now the far wall
  const auto tag = tagPosition(runner.world(), runner.world().tags[0]);
  ASSERT_TRUE(tag);
  EXPECT_NEAR(tag->y_m, 3.2, 1e-12);
  EXPECT_EQ(runner.geometry().tags().at(0).position, *tag);
}

TEST(ObjectMove, MoveAtTimeZeroIsTheFirstState) {
  SimWorldRunner runner(roomWithPot(0.0), SimRunnerOptions{});
  EXPECT_EQ(runner.world().objects[0].centre, (Vec2{3.0, 3.2}));
}

}  // namespace
}  // namespace slamr::sim
