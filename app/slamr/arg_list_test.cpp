#include "app/slamr/arg_list.h"

#include <gtest/gtest.h>

namespace slamr::cli {
namespace {

const ArgSpec kSpec{{"-o", "--resolution"}, {"-q"}};

TEST(ArgList, SeparatesPositionalValuesAndFlags) {
  auto a = parseArgs({"log.clf", "-o", "out", "--resolution=0.03", "-q"}, kSpec);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->positional, std::vector<std::string>{"log.clf"});
  EXPECT_EQ(a->value("-o"), "out");
  EXPECT_TRUE(a->has("-q"));
  EXPECT_DOUBLE_EQ(*a->number("--resolution", 1.0), 0.03);
  EXPECT_DOUBLE_EQ(*a->number("--missing", 7.0), 7.0);
}

TEST(ArgList, RejectsUnknownOptionsAndMissingValues) {
  EXPECT_FALSE(parseArgs({"--resolutoin", "0.1"}, kSpec));
  EXPECT_FALSE(parseArgs({"-o"}, kSpec));
}

TEST(ArgList, NonNumericValueIsAnError) {
  auto a = parseArgs({"--resolution", "fine"}, kSpec);
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->number("--resolution", 0.05));
}

TEST(ArgList, DoubleDashEndsTheOptions) {
  auto a = parseArgs({"-q", "--", "-o", "--weird.clf", "--"}, kSpec);
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_TRUE(a->has("-q"));
  EXPECT_EQ(a->positional, (std::vector<std::string>{"-o", "--weird.clf", "--"}));
  EXPECT_FALSE(a->value("-o"));
}

TEST(ArgList, RangesAreCheckedWithAMessageNamingTheOption) {
  auto a = parseArgs({"--resolution", "0"}, kSpec);
  ASSERT_TRUE(a);
  const auto r = a->number("--resolution", 0.05, 0.005, 1.0, "m");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "--resolution must be between 0.005 and 1 m, got 0");
  EXPECT_TRUE(a->number("--resolution", 0.05, 0.0, 1.0));
}

TEST(ArgList, IntegersAreReadAsIntegers) {
  const ArgSpec spec{{"--n", "--seed"}, {}};
  for (const std::string bad : {"1.5", "1e3", "12abc", "", "0x10"}) {
    auto a = parseArgs({"--n", bad}, spec);
    ASSERT_TRUE(a);
    EXPECT_FALSE(a->integer("--n", 1, 0, 100000)) << bad;
  }
  auto big = parseArgs({"--n", "1000000000"}, spec);
  ASSERT_TRUE(big);
  const auto refused = big->integer("--n", 50, 1, 256);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "--n must be between 1 and 256, got 1000000000");
  EXPECT_EQ(*parseArgs({"--n", "256"}, spec)->integer("--n", 50, 1, 256), 256);
}

// A seed above 2^53 does not survive a double: 2^64 - 1 must come through exactly.
TEST(ArgList, SeedsAreExactUnsigned64BitIntegers) {
  const ArgSpec spec{{"--seed"}, {}};
  EXPECT_EQ(*parseArgs({"--seed", "18446744073709551615"}, spec)->seed("--seed", 1), 18446744073709551615ull);
  EXPECT_EQ(*parseArgs({"--seed", "9007199254740993"}, spec)->seed("--seed", 1), 9007199254740993ull);
  EXPECT_FALSE(parseArgs({"--seed", "-1"}, spec)->seed("--seed", 1));
  EXPECT_FALSE(parseArgs({"--seed", "1.5"}, spec)->seed("--seed", 1));
  EXPECT_FALSE(parseArgs({"--seed", "18446744073709551616"}, spec)->seed("--seed", 1));
}

}  // namespace
}  // namespace slamr::cli
