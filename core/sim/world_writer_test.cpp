#include "core/sim/world_writer.h"

#include <gtest/gtest.h>

#include "core/sim/world_catalog.h"
#include "core/sim/world_parser.h"

namespace slamr::sim {
namespace {

World sampleWorld() {
  World w;
  w.name = "Round \"trip\" room";
  w.description = "with # and \\ in it";
  w.start = {0.1, -2.0 / 3.0, 1.0};
  w.walls = {{{0, 0}, {4.25, 1e-3}}, {{-1, -1}, {1, 1}}};
  WorldObject box{"caja azul", ShapeKind::Box, {1.5, 2.5}, 0.4, 0.3, -0.7, 0.0};
  WorldObject pot{"planta", ShapeKind::Cylinder, {3, 3}, 0.0, 0.0, 0.0, 0.125};
  w.objects = {box, pot};
  w.tags = {{"0C000621A5", "caja azul", "", Vec2{0.2, 0}},
            {"0C000621A6", "planta", "1", std::nullopt},
            {"0C000621A7", "planta", "", std::nullopt},
            {"0C000621A8", "caja azul", "la caja", Vec2{0, -0.15}}};
  return w;
}

TEST(WorldWriter, RoundTripsExactly) {
  const World original = sampleWorld();
  const std::string text = writeWorld(original);
  ParseReport report;
  auto back = parseWorld(text, "roundtrip", &report);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(report.bad_lines, 0) << text;
  EXPECT_EQ(*back, original) << text;
}

TEST(WorldWriter, ShippedWorldsRoundTrip) {
  for (const std::string& name : shippedWorldNames()) {
    auto world = loadWorldByName(name);
    ASSERT_TRUE(world) << name;
    auto back = parseWorld(writeWorld(*world), name);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, *world) << name;
  }
}

TEST(WorldWriter, StartsWithTheVersionLine) { EXPECT_EQ(writeWorld(World{}).rfind("slamr-world 3\n", 0), 0u); }

TEST(WorldWriter, SurfacesRoundTrip) {
  World w;
  w.walls = {{{0, 0}, {1, 0}, Surface::Shiny}, {{1, 0}, {1, 1}}};
  WorldObject box;
  box.name = "b";
  box.centre = {0.5, 0.5};
  box.width_m = box.height_m = 0.3;
  box.surface = Surface::Dark;
  WorldObject pot = box;
  pot.name = "p";
  pot.shape = ShapeKind::Cylinder;
  pot.width_m = pot.height_m = 0.0;
  pot.radius_m = 0.2;
  pot.surface = Surface::Shiny;
  w.objects = {box, pot};
  const std::string text = writeWorld(w);
  EXPECT_NE(text.find(" dark\n"), std::string::npos);
  auto back = parseWorld(text, "w");
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, w);
}

}  // namespace
}  // namespace slamr::sim
