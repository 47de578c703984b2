#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/slamr/cli_options.h"
#include "app/slamr/closure_input.h"
#include "app/slamr/closure_job.h"
#include "app/slamr/commands.h"
#include "app/slamr/slam_option_args.h"
#include "app/slamr/tag_outputs.h"
#include "core/io/carmen_writer.h"
#include "core/io/map_export.h"
#include "core/io/tag_csv.h"

namespace slamr::cli {

namespace {

const char* kClosureDescription =
    "usage: slamr closure LOG -o DIR [options]\n"
    "       slamr closure --world NAME|FILE --drive NAME|FILE -o DIR [options]\n"
    "The paper's cycle-closure test: the readings forward, then reversed, through the same algorithm; prints the\n"
    "distance (mm) between the forward start and the reversed end, and writes DIR/closure.txt, closure.png\n"
    "(forward solid, backward dotted), forward.txt, backward.txt, truth.txt (a simulated run's true pose per scan),\n"
    "map.pgm/.yaml, map.png/.svg (labelled) and tags.csv.\n"
    "With --world the run is simulated in-process and scored against ground truth (ATE of the forward and backward\n"
    "runs and of the raw odometry, tag position error).";

struct ClosureArgs {
  std::vector<std::string> logs;
  std::optional<std::string> out_dir, world, drive, ground_truth, tags, noise;
  std::uint64_t sim_seed = 1;
  std::unique_ptr<SlamOptionArgs> slam;
};

// closure.png is for printing: larger than the workstation's on-screen plot.
constexpr int kPrintedPlotPx = 1400;


int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr closure: %s\n", reason.c_str());
  return 1;
}

Result<void> writeOutputs(const std::string& dir, const ClosureResult& r, const ClosureInput& input,
                          const TagNames& names, const std::string& title) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeError("cannot create " + dir + ": " + ec.message());
  const std::filesystem::path base(dir);
  const FileSinkFactory sinks = diskSinkFactory();
  if (auto w = writeWholeFile(sinks, (base / "closure.txt").string(), describeClosure(r)); !w) return w;
  if (auto w = exportTrajectory(r.forward, (base / "forward.txt").string(), sinks); !w) return w;
  if (auto w = exportTrajectory(r.backward, (base / "backward.txt").string(), sinks); !w) return w;
  // The true pose of every scan on the forward run's clock, so that a run can be compared scan by scan.
  if (input.true_path.size() == r.forward.size()) {
    std::vector<TimedPose> truth;
    truth.reserve(r.forward.size());
    for (std::size_t i = 0; i < r.forward.size(); ++i) truth.push_back({r.forward[i].time_s, input.true_path[i]});
    if (auto w = exportTrajectory(truth, (base / "truth.txt").string(), sinks); !w) return w;
  }
  auto plot = plotClosurePng(r, title, kPrintedPlotPx);
  if (!plot) return std::unexpected(plot.error());
  if (auto w = writeWholeFile(sinks, (base / "closure.png").string(), *plot); !w) return w;
  if (auto w = exportMapPgmYaml(r.map, (base / "map.pgm").string(), sinks); !w) return w;
  if (!input.measurements.empty()) {
    CarmenWriteOptions carmen;
    if (auto sink = sinks((base / "recording.clf").string()); sink) {
      if (auto w = writeCarmenLog(**sink, input.measurements, {}, carmen); !w) return w;
    }
  }
  return writeTagOutputs(dir, r.map, r.forward, tagTable(r.landmarks, names), title + ": map of the forward run");
}

int runClosureWith(const ClosureArgs& args) {
  if (!args.out_dir) return fail("needs -o DIR");
  auto options = args.slam->options();
  if (!options) return fail(options.error().message);
  const std::string noise_name = args.noise.value_or("ideal");
  const auto noise = sim::noiseProfileFromName(noise_name);
  if (!noise) return fail("--noise must be ideal or realistic, got '" + noise_name + "'");

  TagNames names;
  const auto& world = args.world;
  Result<ClosureInput> input = makeError("expects a LOG, or --world and --drive");
  std::string title;
  if (world) {
    if (!args.drive) return fail("--world needs --drive NAME|FILE");
    input = simulatedClosureInput(*world, *args.drive, args.sim_seed, &names, *noise);
    title = std::filesystem::path(*world).stem().string();  // a world given as a file: its name, not its folder
  } else if (args.logs.size() == 1) {
    input = loggedClosureInput(args.logs.front(), [](LogLevel level, const std::string& m) {
      if (level >= LogLevel::Warning) std::fprintf(stderr, "%s\n", m.c_str());
    });
    title = std::filesystem::path(args.logs.front()).filename().string();
  }
  if (!input) return fail(input.error().message);
  if (args.ground_truth) {
    if (world) return fail("--ground-truth goes with a LOG (a simulated run has its own)");
    auto truth = readTrajectoryFile(*args.ground_truth, {});
    if (!truth) return fail(truth.error().message);
    if (auto attached = attachGroundTruth(*input, *truth, false); !attached) return fail(attached.error().message);
  }
  if (args.tags) {
    auto table = readTagCsvFile(*args.tags, [](LogLevel level, const std::string& m) {
      if (level >= LogLevel::Warning) std::fprintf(stderr, "%s\n", m.c_str());
    });
    if (!table) return fail(table.error().message);
    for (const TagRecord& t : *table) {
      if (!t.name.empty()) names[t.tag_id] = t.name;
    }
  }
  auto result = runClosure(*input, *options);
  if (!result) return fail(result.error().message);
  if (auto w = writeOutputs(*args.out_dir, *result, *input, names, title); !w) return fail(w.error().message);
  std::cout << describeClosure(*result);
  return 0;
}

}  // namespace

CommandRun addClosureCommand(CLI::App& slamr) {
  CLI::App* closure = slamr.add_subcommand(
      "closure", "cycle-closure test: forward and reversed replay (LOG -o DIR, or --world W --drive D -o DIR)");
  closure->footer(kClosureDescription);
  auto args = std::make_shared<ClosureArgs>();
  closure->add_option("LOG", args->logs, "the CARMEN log to replay forward and reversed");
  addText(*closure, "-o", args->out_dir, "DIR", "output folder (created)");
  addText(*closure, "--world", args->world, "NAME|FILE", "simulate the run in this world, scored against ground truth");
  addText(*closure, "--drive", args->drive, "NAME|FILE", "with --world: the drive script of the simulated run");
  addSeed(*closure, "--sim-seed", args->sim_seed, "noise seed of the simulated run (default 1)");
  addText(*closure, "--ground-truth", args->ground_truth, "FILE",
          "with a LOG: the true trajectory on the log's clock (`timestamp x y theta`, as `slamr live` writes it): "
          "the runs are scored against it as a simulated one is (ATE, heading error, final pose)");
  addText(*closure, "--tags", args->tags, "FILE",
          "tag table (CSV: id,name,...) naming the tags in DIR/tags.csv and the map (over a world's names)");
  addText(*closure, "--noise", args->noise, "P",
          "the simulator's noise profile: ideal (default, the simulator as it always was) or realistic (mixed "
          "pixels, dark/shiny dropouts, skid-steer turn slip, missed tag passes; docs/simulator.md)");
  args->slam = std::make_unique<SlamOptionArgs>(*closure);
  return [args] { return runClosureWith(*args); };
}

}  // namespace slamr::cli
