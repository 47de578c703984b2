// The one description of the SLAM options: every leaf once, under a unique key and flag, with a range that holds
// its default, a unit its key's suffix agrees with, and one reading of text that refuses what is out of range.
#include "core/types/slam_option_table.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace slamr {
namespace {

TEST(SlamOptionTable, KeysAndFlagsAreUnique) {
  std::set<std::string_view> keys;
  std::set<std::string_view> flags;
  for (const SlamOptionRow& row : slamOptionTable()) {
    EXPECT_TRUE(keys.insert(row.key).second) << row.key;
    EXPECT_TRUE(flags.insert(row.cli_flag).second) << row.cli_flag;
    EXPECT_TRUE(row.cli_flag.starts_with("--")) << row.key;
    EXPECT_FALSE(row.label.empty()) << row.key;
    EXPECT_FALSE(row.help.empty()) << row.key;
    EXPECT_EQ(findSlamOption(row.key), &row);
  }
  EXPECT_EQ(findSlamOption("no_such_option"), nullptr);
}

TEST(SlamOptionTable, EveryDefaultLiesInsideItsRange) {
  const SlamOptions defaults;
  for (const SlamOptionRow& row : slamOptionTable()) {
    EXPECT_LE(row.min, row.max) << row.key;
    const double value = slamOptionNumber(defaults, row);
    EXPECT_TRUE(value >= row.min && value <= row.max) << row.key << " = " << value;
    EXPECT_FALSE(slamOptionRangeProblem(defaults, row)) << row.key;
  }
  EXPECT_TRUE(slamOptionConflicts(defaults).empty());
}

TEST(SlamOptionTable, UnitAgreesWithTheKeySuffix) {
  for (const SlamOptionRow& row : slamOptionTable()) {
    const std::string_view expected = row.key.ends_with("_m")     ? "m"
                                      : row.key.ends_with("_rad") ? "rad"
                                                                  : std::string_view{};
    EXPECT_EQ(row.unit, expected) << row.key;
  }
}

TEST(SlamOptionTable, TextRoundTripIsExactForEveryRow) {
  SlamOptions changed;
  for (const SlamOptionRow& row : slamOptionTable()) {
    // Any other valid value: the far end of the range (a bool flipped, the seed to 0).
    const double value = slamOptionNumber(changed, row) == row.min ? row.max : row.min;
    setSlamOptionNumber(changed, row, value);
  }
  SlamOptions back;
  for (const SlamOptionRow& row : slamOptionTable()) {
    ASSERT_TRUE(setSlamOptionText(back, row, slamOptionText(changed, row))) << row.key;
    EXPECT_EQ(slamOptionText(back, row), slamOptionText(changed, row)) << row.key;
    EXPECT_NE(slamOptionText(back, row), slamOptionDefaultText(row)) << row.key;
  }
}

TEST(SlamOptionTable, OutOfRangeTextIsRefusedAndLeavesTheValue) {
  SlamOptions options;
  const SlamOptionRow& quality = *findSlamOption("hit_quality");
  const auto refused = setSlamOptionText(options, quality, "1000000000");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "must be between 1 and 256, got 1000000000");
  EXPECT_EQ(options.front_end.map.hit_quality, SlamOptions{}.front_end.map.hit_quality);
  EXPECT_FALSE(setSlamOptionText(options, quality, "50.5"));  // an integer is never rounded
  const auto range = setSlamOptionText(options, *findSlamOption("max_range_m"), "0");
  ASSERT_FALSE(range);
  EXPECT_EQ(range.error().message, "must be between 0.5 and 200 m, got 0");
  EXPECT_FALSE(setSlamOptionText(options, *findSlamOption("resolution_m"), "nan"));
  EXPECT_FALSE(setSlamOptionText(options, *findSlamOption("use_tags"), "yes"));
  EXPECT_FALSE(setSlamOptionText(options, *findSlamOption("seed"), "-1"));
  EXPECT_TRUE(setSlamOptionText(options, *findSlamOption("seed"), "18446744073709551615"));
  EXPECT_EQ(options.front_end.matcher.seed, 18446744073709551615ull);
}

TEST(SlamOptionTable, ConflictsNameBothOptions) {
  SlamOptions options;
  options.tags.rfid_mean_read_range_m = options.tags.rfid_read_range_m + 0.01;
  const auto conflicts = slamOptionConflicts(options);
  ASSERT_EQ(conflicts.size(), 1u);
  EXPECT_EQ(conflicts[0].larger->key, "rfid_mean_read_range_m");
  EXPECT_EQ(conflicts[0].limit->key, "rfid_read_range_m");
}

}  // namespace
}  // namespace slamr
