// `slamr navigate`: go to a tag, a point, or explore, in the simulator, scored against the true world
// (navigate_job.h).
#include <QCoreApplication>

#include <cstdio>
#include <iostream>
#include <optional>

#include "app/slamr/arg_list.h"
#include "app/slamr/commands.h"
#include "app/slamr/navigate_job.h"
#include "app/slamr/slam_option_args.h"

namespace slamr::cli {

namespace {

const char* kNavigateUsage =
    "usage: slamr navigate --world NAME|FILE --to NAME|X,Y|explore -o DIR [options]\n"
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
    "Exit code 0 when the goal was reached, 3 when it failed (the result is written either way), 1 on an error.\n"
    "  --sim-seed N\tthe simulator's noise seed (default 1)\n"
    "  --noise P\tthe simulator's noise profile: ideal (default) or realistic (docs/simulator.md)\n"
    "  --drive D|none\tthe mapping lap before the goal (default: the world's own drive; none for explore)\n"
    "  --timeout S\tsimulated seconds the goal may take (default scaled to the world) before 'failed timeout'\n"
    "  --ptys\tthrough the simulator's pseudo-terminals, the real drivers and the SLAM worker (real time)\n"
    "  --time-scale K\twith --ptys: the simulator's speed (default 1)\n"
    "  --trace\tin-process: also DIR/trace.txt, a line per navigator step (true and estimated pose, state,\n"
    "\tcommand, the base's real speed, true clearance, the scan's nearest hit ahead)\n"
    "  -q\tno summary on stderr\n";

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr navigate: %s\n", reason.c_str());
  return 1;
}

Result<NavigateOptions> optionsFrom(const ArgList& args) {
  NavigateOptions options;
  const auto world = args.value("--world");
  const auto to = args.value("--to");
  if (!world || !to || !args.value("-o")) return makeError("needs --world, --to and -o DIR");
  options.world = *world;
  options.to = *to;
  options.drive = args.value("--drive").value_or("");
  auto slam = slamOptionsFromArgs(args);
  if (!slam) return std::unexpected(slam.error());
  options.slam = *slam;
  auto seed = args.seed("--sim-seed", 1);
  if (!seed) return std::unexpected(seed.error());
  options.sim_seed = *seed;
  const std::string noise_name = args.value("--noise").value_or("ideal");
  const auto noise = sim::noiseProfileFromName(noise_name);
  if (!noise) return makeError("--noise must be ideal or realistic, got '" + noise_name + "'");
  options.noise = *noise;
  if (args.value("--timeout")) {
    auto timeout = args.number("--timeout", 0.0, 1.0, 1e5, "s");
    if (!timeout) return std::unexpected(timeout.error());
    options.timeout_s = *timeout;
  }
  options.ptys = args.has("--ptys");
  options.trace = args.has("--trace");
  auto scale = args.number("--time-scale", 1.0, 0.01, 100.0);
  if (!scale) return std::unexpected(scale.error());
  options.time_scale = *scale;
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

}  // namespace

int runNavigateCommand(const Args& words) {
  ArgSpec spec{{"-o", "--world", "--to", "--drive", "--sim-seed", "--noise", "--timeout", "--time-scale"},
               {"-h", "--help", "-q", "--ptys", "--trace"}};
  addSlamOptionArgs(spec);
  auto args = parseArgs(words, spec);
  if (!args) return fail(args.error().message + " (see slamr navigate --help)");
  if (args->has("-h") || args->has("--help")) {
    std::cout << kNavigateUsage << slamOptionsHelp();
    return 0;
  }
  if (!args->positional.empty()) return fail("unexpected argument '" + args->positional.front() + "'");
  auto options = optionsFrom(*args);
  if (!options) return fail(options.error().message);
  auto result = run(*options);
  if (!result) return fail(result.error().message);
  const std::string out_dir = *args->value("-o");
  if (auto w = writeNavigateOutputs(out_dir, *result, options->world + ": navigate to " + options->to); !w)
    return fail(w.error().message);
  std::printf("%s\n", resultLine(result->measures).c_str());
  if (!args->has("-q"))
    std::fprintf(stderr, "slamr navigate: lap %s (%.1f s), goal timeout %.0f s, %.1f s wall\n",
                 result->lap ? result->lap->c_str() : "none", result->lap_s, result->timeout_s, result->wall_s);
  if (!args->has("-q") && result->scan_age_s)
    std::fprintf(stderr, "slamr navigate: the scan's age at a navigator step: mean %.3f s, max %.3f s (sim time)\n",
                 result->scan_age_s->first, result->scan_age_s->second);
  return result->measures.reached ? 0 : 3;
}

}  // namespace slamr::cli
