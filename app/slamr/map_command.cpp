#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/slamr/commands.h"
#include "app/slamr/continue_command.h"
#include "app/slamr/map_job.h"
#include "app/slamr/progress_line.h"
#include "app/slamr/slam_option_args.h"

namespace slamr::cli {

namespace {

const char* kMapUsage =
    "usage: slamr map LOG -o DIR [options]\n"
    "       slamr map --continue SESSION LOG -o DIR [options]\n"
    "Maps a CARMEN log; writes DIR/map.pgm, DIR/map.yaml, DIR/map.png, DIR/map.svg, DIR/trajectory.txt and\n"
    "DIR/trajectory.tum (the same poses as t x y z qx qy qz qw, for evo and other TUM-format tools).\n"
    "  -o DIR\toutput folder (created)\n"
    "  -q\tno progress on stderr\n"
    "  --range-max X\ttreat readings at or above X m as no-return (default: from the log, at most 80)\n"
    "  --odometry-only\twrite the raw odometry as the trajectory (the accuracy floor)\n"
    "  --tags FILE\ttag table (CSV: id,name,...) naming the tags in DIR/tags.csv and map.png\n"
    "  --continue SESSION\tcontinue a saved session's map: relocalise the log's first seconds in it (the\n"
    "\tsession's own SLAM options), then map the log into it; exits 2 without writing if not localised\n";

// "intel.clf: SLAM-R map" for the pictures' title band.
std::string mapTitle(const std::string& log_path) {
  return std::filesystem::path(log_path).filename().string() + ": SLAM-R map";
}

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr map: %s\n", reason.c_str());
  return 1;
}

}  // namespace

int runMapCommand(const Args& words) {
  ArgSpec spec{{"-o", "--output", "--range-max", "--tags", "--continue"},
               {"-q", "--quiet", "-h", "--help", "--odometry-only"}};
  addSlamOptionArgs(spec);
  auto args = parseArgs(words, spec);
  if (!args) return fail(args.error().message + " (see slamr map --help)");
  if (args->has("-h") || args->has("--help")) {
    std::cout << kMapUsage << slamOptionsHelp();
    return 0;
  }
  if (args->positional.size() != 1) return fail("expects exactly one LOG file (see slamr map --help)");
  const auto out_dir = args->value("-o") ? args->value("-o") : args->value("--output");
  if (!out_dir) return fail("needs -o DIR");
  auto slam_options = slamOptionsFromArgs(*args);
  if (!slam_options) return fail(slam_options.error().message);
  MapJobOptions options{*slam_options, {}, args->has("--odometry-only")};
  auto range_max = args->number("--range-max", 0.0, 0.0, 200.0, "m (0 = from the log)");
  if (!range_max) return fail(range_max.error().message);
  options.read.range_max_override_m = *range_max;

  const bool quiet = args->has("-q") || args->has("--quiet");
  const LogSink log = [quiet](LogLevel level, const std::string& message) {
    if (!quiet || level >= LogLevel::Warning) std::fprintf(stderr, "%s\n", message.c_str());
  };
  // A bad name table fails before the long job, not after it.
  TagNames names;
  if (const auto tags_path = args->value("--tags")) {
    auto table = readTagCsvFile(*tags_path, log);
    if (!table) return fail(table.error().message);
    for (const TagRecord& t : *table) names[t.tag_id] = t.name;
  }
  if (const auto session = args->value("--continue"))
    return runMapContinue(*session, args->positional[0], *out_dir, options.read, names, log);
  ProgressLine progress("scans", quiet);
  auto result = runMapJob(args->positional[0], options, log,
                          [&progress](double fraction, std::size_t scans) {
                            progress.update(fraction, scans);
                            return true;
                          });
  progress.finish();
  if (!result) return fail(result.error().message);
  if (auto written = writeMapOutputs(*out_dir, *result, names, mapTitle(args->positional[0])); !written)
    return fail(written.error().message);
  if (!quiet) {
    const double rtf = result->wall_s > 0.0 ? result->data_duration_s / result->wall_s : 0.0;
    std::fprintf(stderr, "%zu scans, %.1f s of data in %.2f s (%.0fx real time); map %dx%d cells; %s\n",
                 result->trajectory.size(), result->data_duration_s, result->wall_s, rtf, result->map.width_cells,
                 result->map.height_cells, describeCarmenStats(result->read_stats).c_str());
    if (result->closures) {
      std::fprintf(stderr, "loop closures: %d accepted, %d consistent with the optimised graph (within 0.10 m, 2 deg)\n",
                   result->closures->accepted, result->closures->consistent);
      std::fprintf(stderr, "history pruning: %d of %d keyframes and %d integrated scans dropped as redundant\n",
                   result->keyframes_pruned, result->keyframes, result->scans_pruned);
    }
  }
  return 0;
}

}  // namespace slamr::cli
