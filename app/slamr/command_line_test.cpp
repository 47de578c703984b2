#include "app/slamr/command_line.h"

#include <gtest/gtest.h>

#include "app/slamr/cli_options.h"

namespace slamr::cli {
namespace {

// A command as `slamr` builds one: a positional list, a valued option with a short and a long name, a ranged
// number, an integer, a seed and a switch.
struct Probe {
  CLI::App app{"probe", "probe"};
  std::vector<std::string> positional;
  std::optional<std::string> out;
  double resolution_m = 1.0;
  long long n = 50;
  std::uint64_t seed = 1;
  bool quiet = false;

  explicit Probe(bool takes_positional = true) {
    app.allow_extras();
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    if (takes_positional) app.add_option("LOG", positional);
    addText(app, "-o,--output", out, "DIR", "output");
    addReal(app, "--resolution", resolution_m, {0.005, 1.0, "m"}, "cell size");
    addWhole(app, "--n", n, 1, 256, "a count");
    addSeed(app, "--seed", seed, "a seed");
    addSwitch(app, "-q", quiet, "quiet");
  }
};

TEST(CommandLine, SeparatesPositionalValuesAndFlags) {
  Probe p;
  const auto r = parseWords(p.app, {"log.clf", "-o", "out", "--resolution=0.03", "-q"});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(*r, ParseOutcome::Run);
  EXPECT_EQ(p.positional, std::vector<std::string>{"log.clf"});
  EXPECT_EQ(p.out, "out");
  EXPECT_TRUE(p.quiet);
  EXPECT_DOUBLE_EQ(p.resolution_m, 0.03);
  EXPECT_EQ(p.n, 50);  // absent: the default stands
  Probe long_name;
  ASSERT_TRUE(parseWords(long_name.app, {"--output", "elsewhere"}));
  EXPECT_EQ(long_name.out, "elsewhere");
}

TEST(CommandLine, RejectsUnknownOptionsAndMissingValues) {
  Probe typo;
  const auto r = parseWords(typo.app, {"--resolutoin", "0.1"});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "unknown option --resolutoin");
  Probe missing;
  EXPECT_FALSE(parseWords(missing.app, {"-o"}));
  Probe no_positional(false);
  const auto extra = parseWords(no_positional.app, {"stray"});
  ASSERT_FALSE(extra);
  EXPECT_EQ(extra.error().message, "unexpected argument 'stray'");
}

TEST(CommandLine, NumbersAreReadExactlyAndRangeChecked) {
  Probe fine;
  EXPECT_FALSE(parseWords(fine.app, {"--resolution", "fine"}));
  Probe zero;
  const auto r = parseWords(zero.app, {"--resolution", "0"});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "--resolution must be between 0.005 and 1 m, got 0");
  Probe big;
  const auto refused = parseWords(big.app, {"--n", "1000000000"});
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "--n must be between 1 and 256, got 1000000000");
  for (const std::string bad : {"1.5", "1e3", "0x10"}) {
    Probe p;
    EXPECT_FALSE(parseWords(p.app, {"--n", bad})) << bad;
  }
  // CLI11's own conversion would wrap -1 and clamp 2^64 for an unsigned; ours refuses both.
  for (const std::string bad : {"-1", "18446744073709551616", "1.5"}) {
    Probe p;
    EXPECT_FALSE(parseWords(p.app, {"--seed", bad})) << bad;
  }
  Probe exact;
  ASSERT_TRUE(parseWords(exact.app, {"--seed", "18446744073709551615"}));
  EXPECT_EQ(exact.seed, 18446744073709551615ull);
}

TEST(CommandLine, NegativeNumbersAreValues) {
  Probe p;
  const auto r = parseWords(p.app, {"--resolution", "-3"});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "--resolution must be between 0.005 and 1 m, got -3");
}

TEST(CommandLine, DoubleDashEndsTheOptions) {
  Probe p;
  const auto r = parseWords(p.app, {"-q", "--", "-o", "--weird.clf", "--"});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(p.quiet);
  EXPECT_EQ(p.positional, (std::vector<std::string>{"-o", "--weird.clf", "--"}));
  EXPECT_FALSE(p.out);
}

TEST(CommandLine, TheLastOfARepeatedOptionWins) {
  Probe p;
  ASSERT_TRUE(parseWords(p.app, {"--n", "3", "--n", "4"}));
  EXPECT_EQ(p.n, 4);
}

TEST(CommandLine, HelpIsShownNotRun) {
  Probe p;
  testing::internal::CaptureStdout();
  const auto r = parseWords(p.app, {"--n", "7", "--help"});
  const std::string help = testing::internal::GetCapturedStdout();
  ASSERT_TRUE(r);
  EXPECT_EQ(*r, ParseOutcome::HelpShown);
  EXPECT_NE(help.find("--resolution X"), std::string::npos) << help;
  EXPECT_NE(help.find("cell size [0.005..1 m]"), std::string::npos) << help;
  EXPECT_NE(help.find("a count [1..256]"), std::string::npos) << help;
}

}  // namespace
}  // namespace slamr::cli
