#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/slamr/cli_options.h"
#include "app/slamr/commands.h"
#include "app/slamr/continue_command.h"
#include "app/slamr/map_job.h"
#include "app/slamr/progress_line.h"
#include "app/slamr/slam_option_args.h"

namespace slamr::cli {

namespace {

const char* kMapDescription =
    "Maps a CARMEN log; writes DIR/map.pgm, DIR/map.yaml, DIR/map.png, DIR/map.svg, DIR/trajectory.txt and\n"
    "DIR/trajectory.tum (the same poses as t x y z qx qy qz qw, for evo and other TUM-format tools).\n"
    "slamr map --continue SESSION LOG -o DIR relocalises the log's first seconds in a saved session's map (with the\n"
    "session's own SLAM options), then maps the log into it; it exits 2 without writing if not localised.";

struct MapArgs {
  std::vector<std::string> logs;
  std::optional<std::string> out_dir, tags, continue_session;
  double range_max_m = 0.0;
  bool quiet = false;
  bool odometry_only = false;
  std::unique_ptr<SlamOptionArgs> slam;
};

// "intel.clf: SLAM-R map" for the pictures' title band.
std::string mapTitle(const std::string& log_path) {
  return std::filesystem::path(log_path).filename().string() + ": SLAM-R map";
}

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr map: %s\n", reason.c_str());
  return 1;
}

int runMap(const MapArgs& args) {
  if (args.logs.size() != 1) return fail("expects exactly one LOG file (see slamr map --help)");
  if (!args.out_dir) return fail("needs -o DIR");
  auto slam_options = args.slam->options();
  if (!slam_options) return fail(slam_options.error().message);
  MapJobOptions options{*slam_options, {}, args.odometry_only};
  options.read.range_max_override_m = args.range_max_m;
  const std::string& log_path = args.logs.front();
  const std::string& out_dir = *args.out_dir;

  const bool quiet = args.quiet;
  const LogSink log = [quiet](LogLevel level, const std::string& message) {
    if (!quiet || level >= LogLevel::Warning) std::fprintf(stderr, "%s\n", message.c_str());
  };
  // A bad name table fails before the long job, not after it.
  TagNames names;
  if (args.tags) {
    auto table = readTagCsvFile(*args.tags, log);
    if (!table) return fail(table.error().message);
    for (const TagRecord& t : *table) names[t.tag_id] = t.name;
  }
  if (args.continue_session) return runMapContinue(*args.continue_session, log_path, out_dir, options.read, names, log);
  ProgressLine progress("scans", quiet);
  auto result = runMapJob(log_path, options, log, [&progress](double fraction, std::size_t scans) {
    progress.update(fraction, scans);
    return true;
  });
  progress.finish();
  if (!result) return fail(result.error().message);
  if (auto written = writeMapOutputs(out_dir, *result, names, mapTitle(log_path)); !written)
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

}  // namespace

CommandRun addMapCommand(CLI::App& slamr) {
  CLI::App* map =
      slamr.add_subcommand("map", "map a CARMEN log (LOG -o DIR): map.pgm/.yaml/.png/.svg, trajectory.txt/.tum");
  map->footer(kMapDescription);
  auto args = std::make_shared<MapArgs>();
  map->add_option("LOG", args->logs, "the CARMEN log to map");
  addText(*map, "-o,--output", args->out_dir, "DIR", "output folder (created)");
  addSwitch(*map, "-q,--quiet", args->quiet, "no progress on stderr");
  addReal(*map, "--range-max", args->range_max_m, {0.0, 200.0, "m (0 = from the log)"},
          "treat readings at or above X m as no-return (default: from the log, at most 80)");
  addSwitch(*map, "--odometry-only", args->odometry_only,
            "write the raw odometry as the trajectory (the accuracy floor)");
  addText(*map, "--tags", args->tags, "FILE",
          "tag table (CSV: id,name,...) naming the tags in DIR/tags.csv and map.png");
  addText(*map, "--continue", args->continue_session, "SESSION",
          "continue a saved session's map: relocalise the log's first seconds in it, then map the log into it");
  args->slam = std::make_unique<SlamOptionArgs>(*map);
  return [args] { return runMap(*args); };
}

}  // namespace slamr::cli
