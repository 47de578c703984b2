// `slamr navigate`: go to a tag, a point, or explore, in the simulator, scored against the true world
// (navigate_job.h).
#include <QCoreApplication>

#include <cstdio>
#include <memory>
#include <optional>

#include "app/slamr/cli_options.h"
#include "app/slamr/commands.h"
#include "app/slamr/navigate_job.h"
#include "app/slamr/slam_option_args.h"

namespace slamr::cli {

namespace {

const char* kNavigateDescription =
    "Drives the simulated robot with the navigator (core/nav) on the map the SLAM-R estimator builds: to a tag of\n"
    "the world (its label or ID; the approach pose on the object's free side, facing it), to a point X,Y (the\n"
    "world's frame, metres), or exploring frontier after frontier and back to the start. Tag and point goals start\n"
    "after a mapping lap (the world's own drive script, as an operator's lap), explore from nothing. Prints and\n"
    "writes DIR/result.txt:\n"
    "  result reached|failed REASON time_s T path_m L min_clearance_m C contacts K [shortest_m S] [coverage V]\n"
    "  [goal_error_m E] [goal_error_deg D]\n"
    "measured by the simulator on the true world: the path driven, the least clearance of the body, contacts, the\n"
    "shortest collision-free path from where the goal started to where the robot stopped, the share of the reachable\n"
    "floor the map knows (explore) and the true error to the navigator's target. Also DIR/trajectory.txt,\n"
    "ground_truth.txt (the true pose at each trajectory pose, map frame), map.pgm/.yaml/.png/.svg and tags.csv.\n"
    "Exit code 0 when the goal was reached, 3 when it failed (the result is written either way), 1 on an error.";

struct NavigateArgs {
  std::optional<std::string> out_dir, world, to, drive, noise;
  NavigateOptions options;  // the seed, speed, timeout and switches as given; the rest once checked
  double timeout_s = 0.0;
  bool timeout_given = false;
  bool quiet = false;
  std::unique_ptr<SlamOptionArgs> slam;
};

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr navigate: %s\n", reason.c_str());
  return 1;
}

Result<NavigateOptions> optionsFrom(const NavigateArgs& args) {
  NavigateOptions options = args.options;
  if (!args.world || !args.to || !args.out_dir) return makeError("needs --world, --to and -o DIR");
  options.world = *args.world;
  options.to = *args.to;
  options.drive = args.drive.value_or("");
  auto slam = args.slam->options();
  if (!slam) return std::unexpected(slam.error());
  options.slam = *slam;
  const std::string noise_name = args.noise.value_or("ideal");
  const auto noise = sim::noiseProfileFromName(noise_name);
  if (!noise) return makeError("--noise must be ideal or realistic, got '" + noise_name + "'");
  options.noise = *noise;
  if (args.timeout_given) options.timeout_s = args.timeout_s;
  return options;
}

Result<NavigateResult> run(const NavigateOptions& options) {
  if (!options.ptys) return runNavigate(options);
  int argc = 1;
  char name[] = "slamr";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);  // the drivers' and the worker's event loops; gone before the pictures
  return runNavigate(options);
}

int runNavigateWith(const NavigateArgs& args) {
  auto options = optionsFrom(args);
  if (!options) return fail(options.error().message);
  auto result = run(*options);
  if (!result) return fail(result.error().message);
  const std::string& out_dir = *args.out_dir;
  if (auto w = writeNavigateOutputs(out_dir, *result, options->world + ": navigate to " + options->to); !w)
    return fail(w.error().message);
  std::printf("%s\n", resultLine(result->measures).c_str());
  if (!args.quiet)
    std::fprintf(stderr, "slamr navigate: lap %s (%.1f s), goal timeout %.0f s, %.1f s wall\n",
                 result->lap ? result->lap->c_str() : "none", result->lap_s, result->timeout_s, result->wall_s);
  if (!args.quiet && result->scan_age_s)
    std::fprintf(stderr, "slamr navigate: the scan's age at a navigator step: mean %.3f s, max %.3f s (sim time)\n",
                 result->scan_age_s->first, result->scan_age_s->second);
  return result->measures.reached ? 0 : 3;
}

}  // namespace

CommandRun addNavigateCommand(CLI::App& slamr) {
  CLI::App* navigate = slamr.add_subcommand(
      "navigate", "the navigator in the simulator, scored on the true world (--world W --to NAME|X,Y|explore -o DIR)");
  navigate->footer(kNavigateDescription);
  auto args = std::make_shared<NavigateArgs>();
  addText(*navigate, "-o", args->out_dir, "DIR", "output folder (created)");
  addText(*navigate, "--world", args->world, "NAME|FILE", "the simulated world");
  addText(*navigate, "--to", args->to, "NAME|X,Y|explore",
          "a tag's label or ID, a point in the world's frame, or explore");
  addSeed(*navigate, "--sim-seed", args->options.sim_seed, "the simulator's noise seed (default 1)");
  addText(*navigate, "--noise", args->noise, "P",
          "the simulator's noise profile: ideal (default) or realistic (docs/simulator.md)");
  addText(*navigate, "--drive", args->drive, "D|none",
          "the mapping lap before the goal (default: the world's own drive; none for explore)");
  addReal(*navigate, "--timeout", args->timeout_s, {1.0, 1e5, "s"},
          "simulated seconds the goal may take (default scaled to the world) before 'failed timeout'")
      ->each([args](const std::string&) { args->timeout_given = true; });
  addSwitch(*navigate, "--ptys", args->options.ptys,
            "through the simulator's pseudo-terminals, the real drivers and the SLAM worker (real time)");
  addReal(*navigate, "--time-scale", args->options.time_scale, {0.01, 100.0},
          "with --ptys: the simulator's speed (default 1)");
  addSwitch(*navigate, "--trace", args->options.trace,
            "in-process: also DIR/trace.txt, a line per navigator step (true and estimated pose, state, command, the "
            "base's real speed, true clearance, the scan's nearest hit ahead)");
  addSwitch(*navigate, "-q", args->quiet, "no summary on stderr");
  args->slam = std::make_unique<SlamOptionArgs>(*navigate);
  return [args] { return runNavigateWith(*args); };
}

}  // namespace slamr::cli
