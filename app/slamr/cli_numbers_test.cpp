#include "app/slamr/cli_numbers.h"

#include <gtest/gtest.h>

namespace slamr::cli {
namespace {

TEST(CliNumbers, NonNumericValueIsAnError) {
  EXPECT_FALSE(readReal("--resolution", "fine", {0.0, 1.0}));
  EXPECT_FALSE(readReal("--resolution", "", {0.0, 1.0}));
  EXPECT_FALSE(readReal("--resolution", "inf", {0.0, 1e300}));
  EXPECT_DOUBLE_EQ(*readReal("--resolution", "0.03", {0.0, 1.0}), 0.03);
}

TEST(CliNumbers, RangesAreCheckedWithAMessageNamingTheOption) {
  const auto r = readReal("--resolution", "0", {0.005, 1.0, "m"});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "--resolution must be between 0.005 and 1 m, got 0");
  EXPECT_TRUE(readReal("--resolution", "0", {0.0, 1.0}));
  EXPECT_EQ(realRangeText({0.01, 1000.0, "times real time"}), "0.01..1000 times real time");
}

TEST(CliNumbers, IntegersAreReadAsIntegers) {
  for (const std::string bad : {"1.5", "1e3", "12abc", "", "0x10", "+5"}) {
    EXPECT_FALSE(readWhole("--n", bad, 0, 100000)) << bad;
  }
  const auto refused = readWhole("--n", "1000000000", 1, 256);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "--n must be between 1 and 256, got 1000000000");
  EXPECT_EQ(*readWhole("--n", "256", 1, 256), 256);
  EXPECT_EQ(*readWhole("--n", "010", 0, 100), 10);  // decimal, never octal
}

// A seed above 2^53 does not survive a double: 2^64 - 1 must come through exactly.
TEST(CliNumbers, SeedsAreExactUnsigned64BitIntegers) {
  EXPECT_EQ(*readSeed("--seed", "18446744073709551615"), 18446744073709551615ull);
  EXPECT_EQ(*readSeed("--seed", "9007199254740993"), 9007199254740993ull);
  EXPECT_FALSE(readSeed("--seed", "-1"));
  EXPECT_FALSE(readSeed("--seed", "1.5"));
  EXPECT_FALSE(readSeed("--seed", "18446744073709551616"));
  EXPECT_FALSE(readSeed("--seed", "0x10"));
  const auto refused = readSeed("--sim-seed", "x");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "--sim-seed expects a whole number from 0 to 18446744073709551615, got 'x'");
}

}  // namespace
}  // namespace slamr::cli
