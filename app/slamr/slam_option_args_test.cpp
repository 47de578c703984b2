#include "app/slamr/slam_option_args.h"

#include <gtest/gtest.h>

#include "app/slamr/command_line.h"
#include "core/types/slam_option_table.h"

namespace slamr::cli {
namespace {

// A command with the SLAM options and a positional list, as `slamr map` has.
struct Command {
  CLI::App app{"command", "command"};
  std::vector<std::string> positional;
  SlamOptionArgs slam{app};

  Command() {
    useSlamrHelpFormat(app);  // as `slamr` shows its commands' help
    app.allow_extras();
    app.add_option("LOG", positional);
  }
  Result<SlamOptions> parse(const std::vector<std::string>& words) {
    if (auto parsed = parseWords(app, words); !parsed) return std::unexpected(parsed.error());
    return slam.options();
  }
};

Result<SlamOptions> optionsFrom(const std::vector<std::string>& words) { return Command().parse(words); }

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

// Every valued option has an upper bound and a lower one, and the defaults are inside every range.
TEST(SlamOptionArgs, EveryOptionIsRangeChecked) {
  for (const SlamOptionRow& row : slamOptionTable()) {
    if (slamOptionKind(row) == SlamOptionKind::Bool) continue;
    const std::string name(row.cli_flag);
    const std::string too_big = name == "--seed" ? "18446744073709551616" : "2000000000";
    const auto o = optionsFrom({name, too_big});
    EXPECT_FALSE(o) << name << " accepted " << too_big;
    if (!o) {
      EXPECT_NE(o.error().message.find(name), std::string::npos) << o.error().message;
    }
  }
  // Below the range: -1, or for the few options that may be negative (the antenna's mount) -1000.
  for (const SlamOptionRow& row : slamOptionTable()) {
    if (slamOptionKind(row) == SlamOptionKind::Bool) continue;
    const std::string below = row.min > -1 ? "-1" : "-1000";
    EXPECT_FALSE(optionsFrom({std::string(row.cli_flag), below})) << row.cli_flag << " accepted " << below;
  }
  EXPECT_TRUE(optionsFrom({}));
}

// Every row of the option table is on the command line: a value, or for a bool a flag that flips its default;
// --help lists each with its help text.
TEST(SlamOptionArgs, EveryOptionHasItsFlag) {
  Command command;
  const std::string help = command.app.help();
  for (const SlamOptionRow& row : slamOptionTable()) {
    const std::string flag(row.cli_flag);
    const bool is_flag = slamOptionKind(row) == SlamOptionKind::Bool;
    const CLI::Option* option = command.app.get_option_no_throw(flag);
    ASSERT_NE(option, nullptr) << flag;
    EXPECT_EQ(option->get_expected_min(), is_flag ? 0 : 1) << flag;
    const std::size_t at =
        help.find("  " + flag + (is_flag ? " " : (slamOptionKind(row) == SlamOptionKind::Double ? " X " : " N ")));
    EXPECT_NE(at, std::string::npos) << flag;
    EXPECT_NE(help.find(slamOptionHelp(row), at), std::string::npos) << flag;
  }
  const auto o = optionsFrom({"--no-tags", "--refine-first", "--odometry-start-only"});
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->tags.use_tags);
  EXPECT_TRUE(o->front_end.matcher.refine_first);
  EXPECT_FALSE(o->front_end.matcher.search_from_last_motion);
}

// Pairs that only make sense one way round are refused on the command line as in the preferences.
TEST(SlamOptionArgs, InconsistentPairsAreRefused) {
  const auto o = optionsFrom({"--rfid-mean-read-range", "0.5"});
  ASSERT_FALSE(o);
  EXPECT_EQ(o.error().message, "--rfid-mean-read-range must not be larger than --rfid-read-range");
  EXPECT_TRUE(optionsFrom({"--rfid-mean-read-range", "0.5", "--rfid-read-range", "0.5"}));
}

// `--` ends the options: a log whose name starts with '-' is positional, not an unknown option.
TEST(SlamOptionArgs, DoubleDashEndsTheOptions) {
  Command command;
  const auto o = command.parse({"--quality", "60", "--", "--hole-width", "-x.clf"});
  ASSERT_TRUE(o) << o.error().message;
  EXPECT_EQ(command.positional, (std::vector<std::string>{"--hole-width", "-x.clf"}));
  EXPECT_EQ(o->front_end.map.hit_quality, 60);
  EXPECT_EQ(o->front_end.map.hole_width_m, SlamOptions{}.front_end.map.hole_width_m);
}

TEST(SlamOptionArgs, SeedIsReadExactly) {
  const auto o = optionsFrom({"--seed", "9007199254740993"});
  ASSERT_TRUE(o);
  EXPECT_EQ(o->front_end.matcher.seed, 9007199254740993ull);
}

TEST(SlamOptionArgs, HelpShowsTheRanges) {
  const std::string help = Command().app.help();
  const auto line = [&help](const std::string& start) {
    const std::size_t at = help.find(start);
    return at == std::string::npos ? std::string() : help.substr(at, help.find('\n', at) - at);
  };
  EXPECT_NE(line("  --quality N ").find("map blend weight of a hit, out of 256 (1..256, default 50)"),
            std::string::npos)
      << help;
  EXPECT_NE(line("  --max-range X ").find("ignore hits beyond, m (0.5..200, default"), std::string::npos) << help;
}

}  // namespace
}  // namespace slamr::cli
