#include "core/sim/world_parser.h"

#include <gtest/gtest.h>

#include <random>

namespace slamr::sim {
namespace {

constexpr const char* kGood = R"(slamr-world 1
# a comment
name "Test room"
description "two objects"
start 1 2 0.5
wall 0 0 4 0
box caja 2 1 0.5 0.4 0.1
cylinder planta 3 3 0.2
tag 0c000621a5 caja "caja" 0 0.2
tag 0C000621A6 planta
)";

TEST(WorldParser, ReadsEveryLineKind) {
  ParseReport report;
  auto world = parseWorld(kGood, "test.world", &report);
  ASSERT_TRUE(world) << world.error().message;
  EXPECT_EQ(report.bad_lines, 0);
  EXPECT_EQ(world->name, "Test room");
  EXPECT_EQ(world->start, (Pose2D{1, 2, 0.5}));
  ASSERT_EQ(world->walls.size(), 1u);
  EXPECT_EQ(world->walls[0].b, (Vec2{4, 0}));
  ASSERT_EQ(world->objects.size(), 2u);
  EXPECT_EQ(world->objects[0].shape, ShapeKind::Box);
  EXPECT_DOUBLE_EQ(world->objects[0].angle_rad, 0.1);
  EXPECT_EQ(world->objects[1].shape, ShapeKind::Cylinder);
  EXPECT_DOUBLE_EQ(world->objects[1].radius_m, 0.2);
  ASSERT_EQ(world->tags.size(), 2u);
  EXPECT_EQ(world->tags[0].id, "0C000621A5");  // normalised to upper case, as the ID-12 sends it
  EXPECT_EQ(world->tags[0].label, "caja");
  ASSERT_TRUE(world->tags[0].offset);
  EXPECT_DOUBLE_EQ(world->tags[0].offset->y_m, 0.2);
  EXPECT_FALSE(world->tags[1].offset);
}

TEST(WorldParser, TagDefaultsToTheObjectsPlusXFace) {
  auto world = parseWorld(kGood, "test.world");
  ASSERT_TRUE(world);
  const auto pot = tagPosition(*world, world->tags[1]);
  ASSERT_TRUE(pot);
  EXPECT_DOUBLE_EQ(pot->x_m, 3.2);
  EXPECT_DOUBLE_EQ(pot->y_m, 3.0);
  // The box is turned by 0.1 rad: its offset (0, 0.2) turns with it.
  const auto box = tagPosition(*world, world->tags[0]);
  EXPECT_NEAR(box->x_m, 2.0 - 0.2 * std::sin(0.1), 1e-12);
  EXPECT_NEAR(box->y_m, 1.0 + 0.2 * std::cos(0.1), 1e-12);
}

TEST(WorldParser, FiveTokenTagIsAnOffsetNotALabel) {
  auto world = parseWorld("slamr-world 1\nbox b 0 0 1 1\ntag 0102030405 b 0.1 0.2\n", "t");
  ASSERT_TRUE(world);
  ASSERT_EQ(world->tags.size(), 1u);
  EXPECT_TRUE(world->tags[0].label.empty());
  EXPECT_EQ(world->tags[0].offset, (Vec2{0.1, 0.2}));
}

TEST(WorldParser, BadLinesAreCountedWithTheirPlaceAndSkipped) {
  const char* text = "slamr-world 1\n"
                     "wall 0 0 1\n"             // 2: too few numbers
                     "wall 0 0 1 nan\n"         // 3: not finite
                     "box a 0 0 -1 1\n"         // 4: negative size
                     "frobnicate 1 2\n"         // 5: unknown keyword
                     "box a 0 0 1 1\n"          // 6: fine
                     "cylinder a 1 1 0.2\n"     // 7: duplicate name
                     "tag XYZ a\n"              // 8: bad id
                     "tag 0102030405 ghost\n"   // 9: unknown object
                     "wall 1 1 1 1\n"           // 10: zero length
                     "start 0 0\nstart 1 1\n"   // 12: start twice
                     "wall 0 0 1e9 0\n";        // 13: absurd coordinate
  ParseReport report;
  auto world = parseWorld(text, "bad.world", &report);
  ASSERT_TRUE(world);
  EXPECT_EQ(report.bad_lines, 10);
  EXPECT_EQ(world->objects.size(), 1u);
  EXPECT_TRUE(world->tags.empty());
  EXPECT_TRUE(world->walls.empty());
  ASSERT_FALSE(report.messages.empty());
  EXPECT_EQ(report.messages[0].rfind("bad.world:2: ", 0), 0u) << report.messages[0];
  bool ghost_named = false;
  for (const auto& m : report.messages) ghost_named |= m.find("bad.world:9:") == 0 && m.find("ghost") != std::string::npos;
  EXPECT_TRUE(ghost_named);
}

TEST(WorldParser, UnknownVersionIsARefusal) {
  auto world = parseWorld("# header first\nslamr-world 4\nwall 0 0 1 1\n", "future.world");
  ASSERT_FALSE(world);
  EXPECT_NE(world.error().message.find("future.world:2:"), std::string::npos);
  EXPECT_NE(world.error().message.find("version"), std::string::npos);
}

TEST(WorldParser, Version2ReadsSurfaceWords) {
  ParseReport report;
  auto world = parseWorld("slamr-world 2\nwall 0 0 1 0 shiny\nwall 1 0 1 1\nbox b 0 0 1 1 0.5 dark\n"
                          "box c 2 2 1 1 dark\ncylinder p 3 3 0.2 shiny\ncylinder q 4 4 0.2 matte\n",
                          "s.world", &report);
  ASSERT_TRUE(world) << world.error().message;
  EXPECT_EQ(report.bad_lines, 0) << (report.messages.empty() ? "" : report.messages[0]);
  ASSERT_EQ(world->walls.size(), 2u);
  EXPECT_EQ(world->walls[0].surface, Surface::Shiny);
  EXPECT_EQ(world->walls[1].surface, Surface::Matte);
  ASSERT_EQ(world->objects.size(), 4u);
  EXPECT_EQ(world->objects[0].surface, Surface::Dark);
  EXPECT_DOUBLE_EQ(world->objects[0].angle_rad, 0.5);
  EXPECT_EQ(world->objects[1].surface, Surface::Dark);
  EXPECT_DOUBLE_EQ(world->objects[1].angle_rad, 0.0);
  EXPECT_EQ(world->objects[2].surface, Surface::Shiny);
  EXPECT_EQ(world->objects[3].surface, Surface::Matte);
}

// Migration: a version 1 file reads as before; a surface word in it is a bad line (version 1 never had one).
TEST(WorldParser, Version1StillReadsButRefusesSurfaceWords) {
  ParseReport report;
  auto world = parseWorld("slamr-world 1\nwall 0 0 1 0\nwall 0 0 0 1 dark\n", "old.world", &report);
  ASSERT_TRUE(world);
  EXPECT_EQ(world->walls.size(), 1u);
  EXPECT_EQ(report.bad_lines, 1);
  ASSERT_FALSE(report.messages.empty());
  EXPECT_NE(report.messages[0].find("old.world:3:"), std::string::npos);
}

TEST(WorldParser, MissingHeaderIsARefusal) {
  EXPECT_FALSE(parseWorld("wall 0 0 1 1\n", "x"));
  EXPECT_FALSE(parseWorld("", "x"));
  EXPECT_FALSE(parseWorld("slamr-world\n", "x"));
}

TEST(WorldParser, AcceptsCrlfAndTabs) {
  auto world = parseWorld("slamr-world 1\r\nwall\t0 0 1 1\r\n", "x");
  ASSERT_TRUE(world);
  EXPECT_EQ(world->walls.size(), 1u);
}

TEST(WorldParser, HostileBytesNeverCrash) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int round = 0; round < 200; ++round) {
    std::string text = "slamr-world 1\n";
    const int n = 1 + round * 10;
    for (int i = 0; i < n; ++i) text.push_back(static_cast<char>(byte(rng)));
    ParseReport report;
    auto world = parseWorld(text, "fuzz", &report);
    ASSERT_TRUE(world);  // the header is fine: garbage below is only bad lines
    EXPECT_LE(report.messages.size(), ParseReport::kMaxMessages);
  }
  const std::string long_line = "slamr-world 1\nwall " + std::string(100000, '1') + "\n";
  ParseReport report;
  ASSERT_TRUE(parseWorld(long_line, "long", &report));
  EXPECT_EQ(report.bad_lines, 1);
}

TEST(WorldParser, MissingFileIsAnError) {
  auto world = loadWorldFile("/nonexistent/dir/none.world");
  ASSERT_FALSE(world);
  EXPECT_NE(world.error().message.find("none.world"), std::string::npos);
}

}  // namespace
}  // namespace slamr::sim
