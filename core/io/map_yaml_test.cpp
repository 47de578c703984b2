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
                                 "map.pgm\r", "\tmap.pgm", "map #2.pgm", "a: b.pgm", "two\nlines.pgm", "null", "~",
                                 "-m.pgm", "[m].pgm", "back\\slash.pgm", "caf\xC3\xA9\xC2\x85.pgm", "{[[[[[[[[[[.pgm"}) {
    MapYaml yaml;
    yaml.image = name;
    EXPECT_EQ(reloaded(yaml).image, name) << "name [" << name << "] as written:\n" << formatMapYaml(yaml);
  }
}

// As map_saver and other tools write them: comments after values, origin as a block list, CRLF.
TEST(MapYaml, ReadsAMapServerFileWithCommentsAndABlockListOrigin) {
  const auto yaml = parseMapYaml("# saved by another tool\r\n"
                                 "image: office.pgm   # the occupancy image\r\n"
                                 "resolution: 0.050000 # metres per pixel\r\n"
                                 "origin:\r\n  - -12.5\r\n  - -7.25\r\n  - 0.0\r\n"
                                 "negate: 1\r\noccupied_thresh: 0.65 # p(occupied)\r\nfree_thresh: 0.196\r\n"
                                 "mode: trinary\r\n",
                                 "office.yaml");
  ASSERT_TRUE(yaml.has_value()) << yaml.error().message;
  EXPECT_EQ(yaml->image, "office.pgm");
  EXPECT_DOUBLE_EQ(yaml->resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(yaml->origin_x_m, -12.5);
  EXPECT_DOUBLE_EQ(yaml->origin_y_m, -7.25);
  EXPECT_EQ(yaml->negate, 1);
  EXPECT_DOUBLE_EQ(yaml->occupied_thresh, 0.65);
  EXPECT_EQ(yaml->slamr_version, 0);  // not ours
}

TEST(MapYaml, ReadsAFlowMapping) {
  const auto yaml = parseMapYaml("{image: \"office map.png\", resolution: 0.1, origin: [1, 2.5, 0], negate: 0}\n",
                                 "flow.yaml");
  ASSERT_TRUE(yaml.has_value()) << yaml.error().message;
  EXPECT_EQ(yaml->image, "office map.png");
  EXPECT_DOUBLE_EQ(yaml->resolution_m, 0.1);
  EXPECT_DOUBLE_EQ(yaml->origin_y_m, 2.5);
}

TEST(MapYaml, WritingKeepsOurVersionLine) {
  MapYaml yaml;
  yaml.image = "m.pgm";
  const std::string text = formatMapYaml(yaml);
  EXPECT_TRUE(text.starts_with("# slamr map v1 (ROS map_server format)\n")) << text;
  EXPECT_NE(text.find("\nimage: m.pgm\n"), std::string::npos) << text;
  EXPECT_EQ(reloaded(yaml).slamr_version, kMapYamlVersion);
}

TEST(MapYaml, BrokenYamlAndWrongShapesAreErrorsWithTheirLine) {
  const auto unclosed = parseMapYaml("image: m.pgm\nresolution: 0.1\norigin: [0, 0\n", "open.yaml");
  ASSERT_FALSE(unclosed.has_value());
  EXPECT_NE(unclosed.error().message.find("open.yaml:"), std::string::npos) << unclosed.error().message;
  const auto two = parseMapYaml("image: m.pgm\nresolution: 0.1\norigin:\n  - 0\n  - 0\n", "two.yaml");
  ASSERT_FALSE(two.has_value());
  EXPECT_NE(two.error().message.find("two.yaml:4: bad value for origin"), std::string::npos) << two.error().message;
  EXPECT_FALSE(parseMapYaml("- image\n- m.pgm\n", "list.yaml").has_value());
  EXPECT_FALSE(parseMapYaml("image: [m.pgm]\nresolution: 0.1\norigin: [0, 0, 0]\n", "seq.yaml").has_value());
}

// yaml-cpp recurses without a limit: deep nesting is refused before it reaches it, not a stack overflow.
TEST(MapYaml, DeepNestingIsRefusedNotACrash) {
  for (const std::string opener : {"[", "{a: ", "- ", "? "}) {
    std::string text = "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
    if (opener[0] == '[' || opener[0] == '{') text += "extra: ";
    for (int i = 0; i < 100000; ++i) text += opener;
    const auto deep = parseMapYaml(text, "deep.yaml");
    ASSERT_FALSE(deep.has_value()) << opener;
    EXPECT_NE(deep.error().message.find("deep.yaml:4: nested deeper"), std::string::npos)
        << opener << ": " << deep.error().message;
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
