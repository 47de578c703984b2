#include "core/io/session/slam_options_text.h"

#include <gtest/gtest.h>

#include "core/io/test_files.h"

namespace slamr {
namespace {

SlamOptions changedOptions() {
  SlamOptions o;
  o.resolution_m = 0.1 / 3.0;  // not representable in a few decimals: needs round-trip formatting
  o.hit_quality = 77;
  o.refine_first = true;
  o.use_tags = false;
  o.seed = 18446744073709551615ull;
  o.rfid_mount_heading_rad = -1.2345678901234567;
  return o;
}

void expectSame(const SlamOptions& a, const SlamOptions& b) {
  // Compare through the serialiser's own view of every member plus a few direct checks.
  EXPECT_EQ(slamOptionsToKeyValues(a), slamOptionsToKeyValues(b));
  EXPECT_EQ(a.resolution_m, b.resolution_m);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.refine_first, b.refine_first);
  EXPECT_EQ(a.rfid_mount_heading_rad, b.rfid_mount_heading_rad);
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
  // 68 members in slam_options.h today: a new member needs its line in kFields (and this count bumped).
  const auto pairs = slamOptionsToKeyValues(SlamOptions{});
  EXPECT_EQ(pairs.size(), 68u);
}

TEST(SlamOptionsText, BadLinesAreLoggedCountedAndSkipped) {
  testing::CollectedLog log;
  std::size_t skipped = 0;
  const SlamOptions o = parseSlamOptionsText("# c\nhit_quality = 60\nbogus_key=1\nmin_travel_m=abc\nno equals\nuse_tags=1\n",
                                             "opts.txt", log.sink(), &skipped);
  EXPECT_EQ(o.hit_quality, 60);
  EXPECT_TRUE(o.use_tags);
  EXPECT_EQ(o.min_travel_m, SlamOptions{}.min_travel_m);
  EXPECT_EQ(skipped, 3u);
  EXPECT_TRUE(log.anyContains("opts.txt:5"));
  EXPECT_TRUE(log.anyContains("bogus_key"));
  EXPECT_TRUE(log.anyContains("min_travel_m"));
}

TEST(SlamOptionsText, SetRefusesNonFiniteAndTrailingJunk) {
  SlamOptions o;
  EXPECT_FALSE(setSlamOption(o, "resolution_m", "nan"));
  EXPECT_FALSE(setSlamOption(o, "hit_quality", "12x"));
  EXPECT_FALSE(setSlamOption(o, "refine_first", "yes"));
  EXPECT_TRUE(setSlamOption(o, "resolution_m", "0.025"));
  EXPECT_EQ(o.resolution_m, 0.025);
}

}  // namespace
}  // namespace slamr
