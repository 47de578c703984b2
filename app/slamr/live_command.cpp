// `slamr live`: the workstation's live path headless (live_job.h), for tests and benchmarks.
#include <QCoreApplication>

#include <cstdio>
#include <memory>
#include <optional>

#include "app/slamr/cli_options.h"
#include "app/slamr/commands.h"
#include "app/slamr/live_job.h"
#include "app/slamr/slam_option_args.h"

namespace slamr::cli {

namespace {

const char* kLiveDescription =
    "Runs the simulator on pseudo-terminals, the real device drivers and the workstation's SLAM worker, in real time\n"
    "(or --time-scale K faster), until the drive ends. Writes what the workstation would show and store:\n"
    "DIR/trajectory.txt (the optimised trajectory), DIR/ground_truth.txt (the true pose at each trajectory pose, same\n"
    "clock, same frame as its first pose), DIR/recording.clf (the measurements as the estimator took them, for\n"
    "`slamr map`), DIR/session.slamr (as the workstation records it), map.pgm/.yaml/.png and tags.csv.";

struct LiveArgs {
  std::optional<std::string> out_dir, world, drive;
  LiveOptions options;  // the simulator's seed, speed and time limit; world, drive and SLAM options once checked
  bool quiet = false;
  std::unique_ptr<SlamOptionArgs> slam;
};

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr live: %s\n", reason.c_str());
  return 1;
}

int runLiveWith(const LiveArgs& args) {
  if (!args.out_dir || !args.world || !args.drive) return fail("needs --world, --drive and -o DIR");
  auto slam = args.slam->options();
  if (!slam) return fail(slam.error().message);
  LiveOptions options = args.options;
  options.world = *args.world;
  options.drive = *args.drive;
  options.slam = *slam;
  const std::string& out_dir = *args.out_dir;

  const bool quiet = args.quiet;
  Result<LiveResult> result = makeError("not run");
  {
    int argc = 1;
    char name[] = "slamr";
    char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);  // the drivers' and the worker's event loops; gone before the pictures
    result = runLive(options, [quiet](double sim_s, const WorkerStats& stats) {
      if (quiet) return;
      std::fprintf(stderr, "\rslamr live: %.1f s simulated, %llu scans, queue %zu, dropped %llu   ", sim_s,
                   static_cast<unsigned long long>(stats.scans), stats.queued,
                   static_cast<unsigned long long>(stats.dropped));
    });
  }
  if (!quiet) std::fprintf(stderr, "\n");
  if (!result) return fail(result.error().message);
  if (auto w = writeLiveOutputs(out_dir, *result, options.slam); !w) return fail(w.error().message);
  if (auto w = writeLivePictures(out_dir, *result, options.world + ": live map"); !w) return fail(w.error().message);
  std::printf("live run: %zu poses over %.1f s simulated in %.1f s wall; %llu measurements, %llu dropped by the "
              "worker's queue\n",
              result->trajectory.size(), result->sim_s, result->wall_s,
              static_cast<unsigned long long>(result->recorded.size()),
              static_cast<unsigned long long>(result->worker.dropped));
  return 0;
}

}  // namespace

CommandRun addLiveCommand(CLI::App& slamr) {
  CLI::App* live = slamr.add_subcommand(
      "live", "the workstation's live path headless: simulator, drivers, worker (--world W --drive D -o DIR)");
  live->footer(kLiveDescription);
  auto args = std::make_shared<LiveArgs>();
  addText(*live, "-o", args->out_dir, "DIR", "output folder (created)");
  addText(*live, "--world", args->world, "NAME|FILE", "the simulated world");
  addText(*live, "--drive", args->drive, "NAME|FILE", "the drive script; the run ends with it");
  addSeed(*live, "--sim-seed", args->options.sim_seed, "the simulator's noise seed (default 1)");
  addReal(*live, "--time-scale", args->options.time_scale, {0.01, 100.0},
          "the simulator's speed (default 1: real time)");
  addReal(*live, "--max-time", args->options.max_sim_s, {1.0, 1e6, "s"},
          "give up when the drive has not ended after S simulated seconds (default 1200)");
  addSwitch(*live, "-q", args->quiet, "no progress line");
  args->slam = std::make_unique<SlamOptionArgs>(*live);
  return [args] { return runLiveWith(*args); };
}

}  // namespace slamr::cli
