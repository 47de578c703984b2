// `slamr live`: the workstation's live path headless (live_job.h), for tests and benchmarks.
#include <QCoreApplication>

#include <cstdio>
#include <iostream>

#include "app/slamr/arg_list.h"
#include "app/slamr/commands.h"
#include "app/slamr/live_job.h"
#include "app/slamr/slam_option_args.h"

namespace slamr::cli {

namespace {

const char* kLiveUsage =
    "usage: slamr live --world NAME|FILE --drive NAME|FILE -o DIR [options]\n"
    "Runs the simulator on pseudo-terminals, the real device drivers and the workstation's SLAM worker, in real time\n"
    "(or --time-scale K faster), until the drive ends. Writes what the workstation would show and store:\n"
    "DIR/trajectory.txt (the optimised trajectory), DIR/ground_truth.txt (the true pose at each trajectory pose, same\n"
    "clock, same frame as its first pose), DIR/recording.clf (the measurements as the estimator took them, for\n"
    "`slamr map`), DIR/session.slamr (as the workstation records it), map.pgm/.yaml/.png and tags.csv.\n"
    "  --sim-seed N\tthe simulator's noise seed (default 1)\n"
    "  --time-scale K\tthe simulator's speed (default 1: real time)\n"
    "  --max-time S\tgive up when the drive has not ended after S simulated seconds (default 1200)\n"
    "  -q\tno progress line\n";

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr live: %s\n", reason.c_str());
  return 1;
}

}  // namespace

int runLiveCommand(const Args& words) {
  ArgSpec spec{{"-o", "--world", "--drive", "--sim-seed", "--time-scale", "--max-time"}, {"-h", "--help", "-q"}};
  addSlamOptionArgs(spec);
  auto args = parseArgs(words, spec);
  if (!args) return fail(args.error().message + " (see slamr live --help)");
  if (args->has("-h") || args->has("--help")) {
    std::cout << kLiveUsage << slamOptionsHelp();
    return 0;
  }
  const auto out_dir = args->value("-o");
  const auto world = args->value("--world");
  const auto drive = args->value("--drive");
  if (!out_dir || !world || !drive) return fail("needs --world, --drive and -o DIR");
  auto slam = slamOptionsFromArgs(*args);
  if (!slam) return fail(slam.error().message);
  LiveOptions options;
  options.world = *world;
  options.drive = *drive;
  options.slam = *slam;
  auto seed = args->seed("--sim-seed", 1);
  if (!seed) return fail(seed.error().message);
  options.sim_seed = *seed;
  auto scale = args->number("--time-scale", 1.0, 0.01, 100.0);
  if (!scale) return fail(scale.error().message);
  options.time_scale = *scale;
  auto max_time = args->number("--max-time", options.max_sim_s, 1.0, 1e6, "s");
  if (!max_time) return fail(max_time.error().message);
  options.max_sim_s = *max_time;

  const bool quiet = args->has("-q");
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
  if (auto w = writeLiveOutputs(*out_dir, *result, options.slam); !w) return fail(w.error().message);
  if (auto w = writeLivePictures(*out_dir, *result, options.world + ": live map"); !w) return fail(w.error().message);
  std::printf("live run: %zu poses over %.1f s simulated in %.1f s wall; %llu measurements, %llu dropped by the "
              "worker's queue\n",
              result->trajectory.size(), result->sim_s, result->wall_s,
              static_cast<unsigned long long>(result->recorded.size()),
              static_cast<unsigned long long>(result->worker.dropped));
  return 0;
}

}  // namespace slamr::cli
