#include "core/io/session/slam_options_text.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/io/testing/test_files.h"
#include "core/types/slam_option_leaves.h"

namespace slamr {
namespace {

SlamOptions changedOptions() {
  SlamOptions o;
  o.front_end.map.resolution_m = 0.1 / 3.0;  // not representable in a few decimals: needs round-trip formatting
  o.front_end.map.hit_quality = 77;
  o.front_end.matcher.refine_first = true;
  o.tags.use_tags = false;
  o.front_end.matcher.seed = 18446744073709551615ull;
  o.tags.rfid_mount_heading_rad = -1.2345678901234567;
  o.front_end.max_match_distance = 1234.5;  // once missing from the text: a reopened session lost them
  o.back_end.robust_sequential_edges = true;
  return o;
}

void expectSame(const SlamOptions& a, const SlamOptions& b) {
  // Compare through the serialiser's own view of every member plus a few direct checks.
  EXPECT_EQ(slamOptionsToKeyValues(a), slamOptionsToKeyValues(b));
  EXPECT_EQ(a.front_end.map.resolution_m, b.front_end.map.resolution_m);
  EXPECT_EQ(a.front_end.matcher.seed, b.front_end.matcher.seed);
  EXPECT_EQ(a.front_end.matcher.refine_first, b.front_end.matcher.refine_first);
  EXPECT_EQ(a.tags.rfid_mount_heading_rad, b.tags.rfid_mount_heading_rad);
  EXPECT_EQ(a.front_end.max_match_distance, b.front_end.max_match_distance);
  EXPECT_EQ(a.back_end.robust_sequential_edges, b.back_end.robust_sequential_edges);
}

TEST(SlamOptionsText, KeyValueRoundTripIsExact) {
  const SlamOptions in = changedOptions();
  testing::CollectedLog log;
  std::size_t skipped = 99;
  const SlamOptions out = slamOptionsFromKeyValues(slamOptionsToKeyValues(in), "t", log.sink(), &skipped);
  EXPECT_EQ(skipped, 0u);
  expectSame(in, out);
}

TEST(SlamOptionsText, TextRoundTripIsExact) {
  const SlamOptions in = changedOptions();
  const std::string text = formatSlamOptionsText(in);
  EXPECT_NE(text.find("hit_quality=77\n"), std::string::npos);
  EXPECT_NE(text.find("use_tags=false\n"), std::string::npos);
  testing::CollectedLog log;
  expectSame(in, parseSlamOptionsText(text, "opts.txt", log.sink()));
  EXPECT_TRUE(log.warnings.empty());
}

TEST(SlamOptionsText, EveryMemberHasAKey) {
  // Every leaf of the nested options, each under its own key (kFields also asserts the count at compile time).
  const auto pairs = slamOptionsToKeyValues(SlamOptions{});
  EXPECT_EQ(pairs.size(), slamOptionLeafCount());
  std::set<std::string> keys;
  for (const auto& [key, value] : pairs) keys.insert(key);
  EXPECT_EQ(keys.size(), pairs.size());
  EXPECT_TRUE(keys.contains("max_match_distance"));
  EXPECT_TRUE(keys.contains("robust_sequential_edges"));
}

// Text written when SlamOptions was one flat struct (the same "# slamr options v1" keys) fills the nested parts.
TEST(SlamOptionsText, FlatKeysOfVersion1FillTheNestedParts) {
  const std::string flat =
      "# slamr options v1\nresolution_m=0.04\nsearch_max_failures=150\nmin_travel_m=0.3\nkeyframe_travel_m=0.5\n"
      "loop_min_score=0.6\nprune_max_covering=3\nrfid_read_sigma_m=0.05\nseed=7\n";
  testing::CollectedLog log;
  std::size_t skipped = 99;
  const SlamOptions o = parseSlamOptionsText(flat, "old.slamr", log.sink(), &skipped);
  EXPECT_EQ(skipped, 0u);
  EXPECT_EQ(o.front_end.map.resolution_m, 0.04);
  EXPECT_EQ(o.front_end.matcher.search_max_failures, 150);
  EXPECT_EQ(o.front_end.matcher.seed, 7u);
  EXPECT_EQ(o.front_end.min_travel_m, 0.3);
  EXPECT_EQ(o.back_end.keyframe_travel_m, 0.5);
  EXPECT_EQ(o.back_end.loop_search.loop_min_score, 0.6);
  EXPECT_EQ(o.back_end.pruning.prune_max_covering, 3);
  EXPECT_EQ(o.tags.rfid_read_sigma_m, 0.05);
  // And the nested options still write those keys, unprefixed.
  EXPECT_NE(formatSlamOptionsText(o).find("\nloop_min_score=0.6\n"), std::string::npos);
}

TEST(SlamOptionsText, BadLinesAreLoggedCountedAndSkipped) {
  testing::CollectedLog log;
  std::size_t skipped = 0;
  const SlamOptions o = parseSlamOptionsText("# c\nhit_quality = 60\nbogus_key=1\nmin_travel_m=abc\nno equals\nuse_tags=1\n",
                                             "opts.txt", log.sink(), &skipped);
  EXPECT_EQ(o.front_end.map.hit_quality, 60);
  EXPECT_TRUE(o.tags.use_tags);
  EXPECT_EQ(o.front_end.min_travel_m, SlamOptions{}.front_end.min_travel_m);
  EXPECT_EQ(skipped, 3u);
  EXPECT_TRUE(log.anyContains("opts.txt:5"));
  EXPECT_TRUE(log.anyContains("bogus_key"));
  EXPECT_TRUE(log.anyContains("min_travel_m"));
}

// The option table's range holds in a session too: a session edited by hand (or written by a build with wider
// ranges) runs with the default and says so, as the settings and the command line refuse the same value.
TEST(SlamOptionsText, OutOfRangeValuesAreReportedAndKeepTheDefault) {
  testing::CollectedLog log;
  std::size_t skipped = 0;
  const SlamOptions o = parseSlamOptionsText("hit_quality=1000000000\nmax_range_m=0\nloop_min_score=0.75\n", "s.slamr",
                                             log.sink(), &skipped);
  EXPECT_EQ(skipped, 2u);
  EXPECT_EQ(o.front_end.map.hit_quality, SlamOptions{}.front_end.map.hit_quality);
  EXPECT_EQ(o.front_end.map.max_range_m, SlamOptions{}.front_end.map.max_range_m);
  EXPECT_EQ(o.back_end.loop_search.loop_min_score, 0.75);
  EXPECT_TRUE(log.anyContains("option 'hit_quality': must be between 1 and 256, got 1000000000"));
  EXPECT_TRUE(log.anyContains("option 'max_range_m': must be between 0.5 and 200 m, got 0"));
}

TEST(SlamOptionsText, SetRefusesNonFiniteAndTrailingJunk) {
  SlamOptions o;
  EXPECT_FALSE(setSlamOption(o, "resolution_m", "nan"));
  EXPECT_FALSE(setSlamOption(o, "hit_quality", "12x"));
  EXPECT_FALSE(setSlamOption(o, "refine_first", "yes"));
  EXPECT_TRUE(setSlamOption(o, "resolution_m", "0.025"));
  EXPECT_EQ(o.front_end.map.resolution_m, 0.025);
}

}  // namespace
}  // namespace slamr
