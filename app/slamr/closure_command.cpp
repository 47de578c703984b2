#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/slamr/arg_list.h"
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

const char* kClosureUsage =
    "usage: slamr closure LOG -o DIR [options]\n"
    "       slamr closure --world NAME|FILE --drive NAME|FILE -o DIR [options]\n"
    "The paper's cycle-closure test: the readings forward, then reversed, through the same algorithm; prints the\n"
    "distance (mm) between the forward start and the reversed end, and writes DIR/closure.txt, closure.png\n"
    "(forward solid, backward dotted), forward.txt, backward.txt, map.pgm/.yaml, map.png/.svg (labelled) and\n"
    "tags.csv.\n"
    "With --world the run is simulated in-process and scored against ground truth (ATE of the forward and backward\n"
    "runs and of the raw odometry, tag position error).\n"
    "  --sim-seed N\tnoise seed of the simulated run (default 1)\n"
    "  --ground-truth FILE\twith a LOG: the true trajectory on the log's clock (`timestamp x y theta`, as `slamr live`\n"
    "\twrites it): the runs are scored against it as a simulated one is (ATE, heading error, final pose)\n"
    "  --tags FILE\ttag table (CSV: id,name,...) naming the tags in DIR/tags.csv and the map (over a world's names)\n"
    "  --noise P\tthe simulator's noise profile: ideal (default, the simulator as it always was) or realistic\n"
    "\t\t(mixed pixels, dark/shiny dropouts, skid-steer turn slip, missed tag passes; docs/simulator.md)\n";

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

}  // namespace

int runClosureCommand(const Args& words) {
  ArgSpec spec{{"-o", "--world", "--drive", "--sim-seed", "--ground-truth", "--tags", "--noise"}, {"-h", "--help"}};
  addSlamOptionArgs(spec);
  auto args = parseArgs(words, spec);
  if (!args) return fail(args.error().message + " (see slamr closure --help)");
  if (args->has("-h") || args->has("--help")) {
    std::cout << kClosureUsage << slamOptionsHelp();
    return 0;
  }
  const auto out_dir = args->value("-o");
  if (!out_dir) return fail("needs -o DIR");
  auto options = slamOptionsFromArgs(*args);
  if (!options) return fail(options.error().message);
  auto seed = args->seed("--sim-seed", 1);
  if (!seed) return fail(seed.error().message);
  const std::string noise_name = args->value("--noise").value_or("ideal");
  const auto noise = sim::noiseProfileFromName(noise_name);
  if (!noise) return fail("--noise must be ideal or realistic, got '" + noise_name + "'");

  TagNames names;
  const auto world = args->value("--world");
  Result<ClosureInput> input = makeError("expects a LOG, or --world and --drive");
  std::string title;
  if (world) {
    const auto drive = args->value("--drive");
    if (!drive) return fail("--world needs --drive NAME|FILE");
    input = simulatedClosureInput(*world, *drive, static_cast<std::uint64_t>(*seed), &names, *noise);
    title = std::filesystem::path(*world).stem().string();  // a world given as a file: its name, not its folder
  } else if (args->positional.size() == 1) {
    input = loggedClosureInput(args->positional[0], [](LogLevel level, const std::string& m) {
      if (level >= LogLevel::Warning) std::fprintf(stderr, "%s\n", m.c_str());
    });
    title = std::filesystem::path(args->positional[0]).filename().string();
  }
  if (!input) return fail(input.error().message);
  if (const auto truth_path = args->value("--ground-truth")) {
    if (world) return fail("--ground-truth goes with a LOG (a simulated run has its own)");
    auto truth = readTrajectoryFile(*truth_path, {});
    if (!truth) return fail(truth.error().message);
    if (auto attached = attachGroundTruth(*input, *truth, false); !attached) return fail(attached.error().message);
  }
  if (const auto tags_path = args->value("--tags")) {
    auto table = readTagCsvFile(*tags_path, [](LogLevel level, const std::string& m) {
      if (level >= LogLevel::Warning) std::fprintf(stderr, "%s\n", m.c_str());
    });
    if (!table) return fail(table.error().message);
    for (const TagRecord& t : *table) {
      if (!t.name.empty()) names[t.tag_id] = t.name;
    }
  }
  auto result = runClosure(*input, *options);
  if (!result) return fail(result.error().message);
  if (auto w = writeOutputs(*out_dir, *result, *input, names, title); !w) return fail(w.error().message);
  std::cout << describeClosure(*result);
  return 0;
}

}  // namespace slamr::cli
