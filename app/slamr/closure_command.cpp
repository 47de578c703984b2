#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/slamr/arg_list.h"
#include "app/slamr/closure_job.h"
#include "app/slamr/commands.h"
#include "app/slamr/slam_option_args.h"
#include "app/slamr/tag_outputs.h"
#include "core/io/carmen_reader.h"
#include "core/io/carmen_writer.h"
#include "core/io/map_export.h"
#include "core/io/path_plot.h"
#include "core/sim/sim_recording.h"
#include "core/sim/world_catalog.h"
#include "core/sim/world_parser.h"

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
    "  --sim-seed N\tnoise seed of the simulated run (default 1)\n";

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr closure: %s\n", reason.c_str());
  return 1;
}

bool looksLikePath(const std::string& s) { return s.find('/') != std::string::npos || s.find('.') != std::string::npos; }

Result<sim::World> loadWorld(const std::string& name_or_path) {
  if (looksLikePath(name_or_path)) return sim::loadWorldFile(name_or_path, nullptr);
  return sim::loadWorldByName(name_or_path, {}, nullptr);
}

Result<sim::DriveScript> loadDrive(const std::string& name_or_path) {
  if (looksLikePath(name_or_path)) return sim::loadDriveScriptFile(name_or_path, nullptr);
  return sim::loadDriveByName(name_or_path, {}, nullptr);
}

// A simulated run of the world along the script, with its ground truth; names come from the world's tag labels.
Result<ClosureInput> simulatedInput(const std::string& world_arg, const std::string& drive_arg, std::uint64_t seed,
                                    TagNames& names) {
  auto world = loadWorld(world_arg);
  if (!world) return std::unexpected(world.error());
  auto drive = loadDrive(drive_arg);
  if (!drive) return std::unexpected(drive.error());
  sim::SimRunnerOptions options;
  options.seed = seed;
  const sim::SimRecording rec = sim::recordDrive(*world, *drive, options);
  if (!rec.finished) return makeError("the drive script did not finish within the time limit");
  ClosureInput input;
  input.measurements = rec.measurements;
  for (const auto& p : rec.true_path) input.true_path.push_back(p.pose);
  for (const sim::WorldTag& tag : world->tags) {
    const sim::WorldObject* object = sim::findObject(*world, tag.object);
    if (!object) continue;
    input.true_tags.push_back({tag.id, tag.label, object->centre.x_m, object->centre.y_m});
    if (!tag.label.empty()) names[tag.id] = tag.label;
  }
  return input;
}

Result<ClosureInput> loggedInput(const std::string& path) {
  auto log = readCarmenLog(path, CarmenReadOptions{}, [](LogLevel level, const std::string& m) {
    if (level >= LogLevel::Warning) std::fprintf(stderr, "%s\n", m.c_str());
  });
  if (!log) return std::unexpected(log.error());
  return ClosureInput{std::move(log->measurements), {}, {}};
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
  std::vector<Pose2D> fwd, bwd;
  for (const auto& p : r.forward) fwd.push_back(p.pose);
  for (const auto& p : r.backward) bwd.push_back(p.pose);
  char heading[160];
  std::snprintf(heading, sizeof heading, "%s: cycle closure %.2f mm over %zu readings", title.c_str(),
                1000.0 * r.closure_error_m, r.readings);
  if (auto w = exportPathPlot(fwd, bwd, PathPlotOptions{800, 50, heading, "forward", "backward (reversed replay)"},
                              (base / "closure.png").string(), sinks);
      !w) {
    return w;
  }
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
  ArgSpec spec{{"-o", "--world", "--drive", "--sim-seed"}, {"-h", "--help"}};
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

  TagNames names;
  const auto world = args->value("--world");
  Result<ClosureInput> input = makeError("expects a LOG, or --world and --drive");
  std::string title;
  if (world) {
    const auto drive = args->value("--drive");
    if (!drive) return fail("--world needs --drive NAME|FILE");
    input = simulatedInput(*world, *drive, static_cast<std::uint64_t>(*seed), names);
    title = *world;
  } else if (args->positional.size() == 1) {
    input = loggedInput(args->positional[0]);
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
