// The map_server YAML reader and writer; the round-trip cases are fuzz findings F6 and F7 (docs/hardening.md).
#include "core/io/map_yaml.h"

#include <gtest/gtest.h>

namespace slamr {
namespace {

MapYaml reloaded(const MapYaml& yaml) {
  const auto again = parseMapYaml(formatMapYaml(yaml), "again.yaml");
  EXPECT_TRUE(again.has_value()) << (again ? "" : again.error().message);
  return again.value_or(MapYaml{});
}

TEST(MapYaml, ReadsTheMapServerKeys) {
  const auto yaml = parseMapYaml("image: map.pgm\nresolution: 0.05\norigin: [-1.5, 2.0, 0.0]\nnegate: 0\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n", "m.yaml");
  ASSERT_TRUE(yaml.has_value()) << yaml.error().message;
  EXPECT_EQ(yaml->image, "map.pgm");
  EXPECT_DOUBLE_EQ(yaml->resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(yaml->origin_x_m, -1.5);
  EXPECT_DOUBLE_EQ(yaml->origin_y_m, 2.0);
}

TEST(MapYaml, ImageNamesThatABareValueWouldLoseSurviveAReload) {
  for (const std::string name : {" map.pgm", "map.pgm ", "\"map.pgm", "'map.pgm", "it's.pgm", "'", "a''b",
                                 "map.pgm\r", "\tmap.pgm"}) {
    MapYaml yaml;
    yaml.image = name;
    EXPECT_EQ(reloaded(yaml).image, name) << "name [" << name << "] as written:\n" << formatMapYaml(yaml);
  }
}

TEST(MapYaml, SingleQuotedNamesUnescapeDoubledQuotes) {
  const auto yaml = parseMapYaml("image: 'it''s.pgm'\nresolution: 0.1\norigin: [0, 0, 0]\n", "m.yaml");
  ASSERT_TRUE(yaml.has_value()) << yaml.error().message;
  EXPECT_EQ(yaml->image, "it's.pgm");
}

TEST(MapYaml, RefusesAResolutionTooSmallToWrite) {
  const auto tiny = parseMapYaml("image: m.pgm\nresolution: 1e-114\norigin: [0, 0, 0]\n", "tiny.yaml");
  ASSERT_FALSE(tiny.has_value());
  EXPECT_NE(tiny.error().message.find("tiny.yaml:2"), std::string::npos) << tiny.error().message;
  EXPECT_TRUE(parseMapYaml("image: m.pgm\nresolution: 0.000001\norigin: [0, 0, 0]\n", "ok.yaml").has_value());
}

TEST(MapYaml, RefusesANewerVersion) {
  const auto newer = parseMapYaml("# slamr map v9 (ROS map_server format)\nimage: m.pgm\nresolution: 0.05\n"
                                  "origin: [0, 0, 0]\n", "new.yaml");
  ASSERT_FALSE(newer.has_value());
  EXPECT_NE(newer.error().message.find("new.yaml:1: map YAML format v9 is newer"), std::string::npos)
      << newer.error().message;
}

}  // namespace
}  // namespace slamr
