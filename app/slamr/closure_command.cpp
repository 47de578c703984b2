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

namespace slamr::cli {

namespace {

const char* kClosureUsage =
    "usage: slamr closure LOG -o DIR [options]\n"
    "       slamr closure --world NAME|FILE --drive NAME|FILE -o DIR [options]\n"
    "The paper's cycle-closure test: the readings forward, then reversed, through the same algorithm; prints the\n"
    "distance (mm) between the forward start and the reversed end, and writes DIR/closure.txt, closure.png\n"
    "(forward solid, backward dotted), forward.txt, backward.txt, map.pgm/.yaml/.png and tags.csv.\n"
    "With --world the run is simulated in-process and scored against ground truth (ATE of the forward and backward\n"
    "runs and of the raw odometry, tag position error).\n"
    "  --sim-seed N\tnoise seed of the simulated run (default 1)\n"
    "  --noise P\tthe simulator's noise profile: ideal (default, the simulator as it always was) or realistic\n"
    "\t\t(mixed pixels, dark/shiny dropouts, skid-steer turn slip, missed tag passes; docs/simulator.md)\n";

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
  auto plot = plotClosurePng(r, title);
  if (!plot) return std::unexpected(plot.error());
  if (auto w = writeWholeFile(sinks, (base / "closure.png").string(), *plot); !w) return w;
  if (auto w = exportMapPgmYaml(r.map, (base / "map.pgm").string(), sinks); !w) return w;
  if (!input.measurements.empty()) {
    CarmenWriteOptions carmen;
    if (auto sink = sinks((base / "recording.clf").string()); sink) {
      if (auto w = writeCarmenLog(**sink, input.measurements, {}, carmen); !w) return w;
    }
  }
  return writeTagOutputs(dir, r.map, r.forward, tagTable(r.landmarks, names));
}

}  // namespace

int runClosureCommand(const Args& words) {
  ArgSpec spec{{"-o", "--world", "--drive", "--sim-seed", "--noise"}, {"-h", "--help"}};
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
  auto seed = args->number("--sim-seed", 1.0);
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
    title = *world;
  } else if (args->positional.size() == 1) {
    input = loggedClosureInput(args->positional[0], [](LogLevel level, const std::string& m) {
      if (level >= LogLevel::Warning) std::fprintf(stderr, "%s\n", m.c_str());
    });
    title = std::filesystem::path(args->positional[0]).filename().string();
  }
  if (!input) return fail(input.error().message);
  auto result = runClosure(*input, *options);
  if (!result) return fail(result.error().message);
  if (auto w = writeOutputs(*out_dir, *result, *input, names, title); !w) return fail(w.error().message);
  std::cout << describeClosure(*result);
  return 0;
}

}  // namespace slamr::cli
