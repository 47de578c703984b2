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
  EXPECT_DOUBLE_EQ(o->sequential_sigma_xy_m, 0.03);
  EXPECT_DOUBLE_EQ(o->sequential_sigma_heading_rad, 0.01);
  EXPECT_DOUBLE_EQ(o->loop_sigma_xy_m, 0.1);
  EXPECT_DOUBLE_EQ(o->loop_sigma_heading_rad, 0.04);
  EXPECT_DOUBLE_EQ(o->robust_kernel_width, 5.0);
}

TEST(SlamOptionArgs, WithoutFlagsTheDefaultsStand) {
  const auto o = optionsFrom({});
  ASSERT_TRUE(o);
  const SlamOptions defaults;
  EXPECT_EQ(o->sequential_sigma_xy_m, defaults.sequential_sigma_xy_m);
  EXPECT_EQ(o->loop_sigma_heading_rad, defaults.loop_sigma_heading_rad);
}

// A "coarse" search map no coarser than the map would only cost time; a tiny one would exhaust memory.
TEST(SlamOptionArgs, CoarseMatchResolutionMustBeOffOrCoarserThanTheMap) {
  const auto on = optionsFrom({"--resolution", "0.03", "--coarse-match-resolution", "0.04"});
  ASSERT_TRUE(on);
  EXPECT_DOUBLE_EQ(on->coarse_match_resolution_m, 0.04);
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

}  // namespace
}  // namespace slamr::cli
