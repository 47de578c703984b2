#include "app/slamr/slam_option_args.h"

#include <gtest/gtest.h>

namespace slamr::cli {
namespace {

Result<SlamOptions> optionsFrom(const std::vector<std::string>& words) {
  ArgSpec spec;
  addSlamOptionArgs(spec);
  auto args = parseArgs(words, spec);
  if (!args) return std::unexpected(args.error());
  return slamOptionsFromArgs(*args);
}

TEST(SlamOptionArgs, PoseGraphWeightsReachTheOptions) {
  const auto o = optionsFrom({"--sequential-sigma-xy", "0.03", "--sequential-sigma-heading", "0.01",
                              "--loop-sigma-xy", "0.1", "--loop-sigma-heading", "0.04", "--robust-kernel-width", "5"});
  ASSERT_TRUE(o);
  EXPECT_DOUBLE_EQ(o->back_end.sequential_sigma_xy_m, 0.03);
  EXPECT_DOUBLE_EQ(o->back_end.sequential_sigma_heading_rad, 0.01);
  EXPECT_DOUBLE_EQ(o->back_end.loop_search.loop_sigma_xy_m, 0.1);
  EXPECT_DOUBLE_EQ(o->back_end.loop_search.loop_sigma_heading_rad, 0.04);
  EXPECT_DOUBLE_EQ(o->back_end.robust_kernel_width, 5.0);
}

TEST(SlamOptionArgs, WithoutFlagsTheDefaultsStand) {
  const auto o = optionsFrom({});
  ASSERT_TRUE(o);
  const SlamOptions defaults;
  EXPECT_EQ(o->back_end.sequential_sigma_xy_m, defaults.back_end.sequential_sigma_xy_m);
  EXPECT_EQ(o->back_end.loop_search.loop_sigma_heading_rad, defaults.back_end.loop_search.loop_sigma_heading_rad);
}

// A "coarse" search map no coarser than the map would only cost time; a tiny one would exhaust memory.
TEST(SlamOptionArgs, CoarseMatchResolutionMustBeOffOrCoarserThanTheMap) {
  const auto on = optionsFrom({"--resolution", "0.03", "--coarse-match-resolution", "0.04"});
  ASSERT_TRUE(on);
  EXPECT_DOUBLE_EQ(on->front_end.map.coarse_match_resolution_m, 0.04);
  EXPECT_TRUE(optionsFrom({"--coarse-match-resolution", "0"}));
  EXPECT_FALSE(optionsFrom({"--coarse-match-resolution", "0.05"}));  // equal to the default 5 cm map
  // Without --coarse-match-resolution its value is not checked (a search map no coarser than the map is off).
  EXPECT_FALSE(optionsFrom({"--resolution", "0.03", "--coarse-match-resolution", "0.03"}));
  EXPECT_FALSE(optionsFrom({"--resolution", "0.03", "--coarse-match-resolution", "0.02"}));
  EXPECT_FALSE(optionsFrom({"--coarse-match-resolution", "-0.1"}));
}

// Information is 1/sigma²: a zero sigma must be refused before it reaches the pose graph as an infinity.
TEST(SlamOptionArgs, ZeroEdgeSigmaIsRefused) {
  EXPECT_FALSE(optionsFrom({"--sequential-sigma-xy", "0"}));
  EXPECT_FALSE(optionsFrom({"--sequential-sigma-heading", "0"}));
  EXPECT_FALSE(optionsFrom({"--loop-sigma-xy", "0"}));
  EXPECT_FALSE(optionsFrom({"--loop-sigma-heading", "0"}));
  EXPECT_FALSE(optionsFrom({"--loop-sigma-xy", "-0.1"}));
}

// --quality 1e9 overflowed an int in the grid blend; --max-range 0 mapped nothing and exited 0.
TEST(SlamOptionArgs, ValuesOutsideTheirRangeAreRefusedWithTheRange) {
  const auto quality = optionsFrom({"--quality", "1000000000"});
  ASSERT_FALSE(quality);
  EXPECT_EQ(quality.error().message, "--quality must be between 1 and 256, got 1000000000");
  const auto range = optionsFrom({"--max-range", "0"});
  ASSERT_FALSE(range);
  EXPECT_EQ(range.error().message, "--max-range must be between 0.5 and 200 m, got 0");
  EXPECT_FALSE(optionsFrom({"--quality", "50.5"}));
  EXPECT_TRUE(optionsFrom({"--quality", "256", "--max-range", "0.5"}));
}

// Every valued option has an upper bound, and the defaults are inside every range.
TEST(SlamOptionArgs, EveryOptionIsRangeChecked) {
  ArgSpec spec;
  addSlamOptionArgs(spec);
  for (const std::string& name : spec.valued) {
    const std::string too_big = name == "--seed" ? "18446744073709551616" : "2000000000";
    const auto o = optionsFrom({name, too_big});
    EXPECT_FALSE(o) << name << " accepted " << too_big;
    if (!o) {
      EXPECT_NE(o.error().message.find(name), std::string::npos) << o.error().message;
    }
    EXPECT_FALSE(optionsFrom({name, "-1"})) << name << " accepted -1";
  }
  EXPECT_TRUE(optionsFrom({}));
}

TEST(SlamOptionArgs, SeedIsReadExactly) {
  const auto o = optionsFrom({"--seed", "9007199254740993"});
  ASSERT_TRUE(o);
  EXPECT_EQ(o->front_end.matcher.seed, 9007199254740993ull);
}

TEST(SlamOptionArgs, HelpShowsTheRanges) {
  const std::string help = slamOptionsHelp();
  EXPECT_NE(help.find("--quality N\tmap blend weight of a hit, out of 256 (1..256, default 50)"), std::string::npos)
      << help;
  EXPECT_NE(help.find("--max-range X\tignore hits beyond, m (0.5..200, default"), std::string::npos) << help;
}

}  // namespace
}  // namespace slamr::cli
