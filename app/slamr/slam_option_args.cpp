#include "app/slamr/slam_option_args.h"

#include <cstdint>
#include <cstdio>
#include <functional>
#include <vector>

namespace slamr::cli {

namespace {

// Each option's valid range (inclusive) is checked where it is read: a value outside it is refused with a message
// naming the option and the range, never clamped or passed on (a --quality of 1e9 overflowed the grid blend).
struct NumericOption {
  const char* name;
  const char* help;
  double min;
  double max;
  const char* unit;
  std::function<double&(SlamOptions&)> field;
};

// Integer fields are read as integers ("1.5" is refused, not rounded).
struct IntOption {
  const char* name;
  const char* help;
  long long min;
  long long max;
  std::function<int&(SlamOptions&)> field;
};

const std::vector<NumericOption>& numericOptions() {
  static const std::vector<NumericOption> options = {
      {"--resolution", "map cell size, m", 0.005, 1.0, "m",
       [](SlamOptions& o) -> double& { return o.front_end.map.resolution_m; }},
      {"--coarse-match-resolution", "cell size of a second map for the pose search (0 = off), m", 0, 1.0, "m",
       [](SlamOptions& o) -> double& { return o.front_end.map.coarse_match_resolution_m; }},
      {"--hole-width", "tinySLAM hole width, m", 0.01, 5, "m",
       [](SlamOptions& o) -> double& { return o.front_end.map.hole_width_m; }},
      {"--short-range-resolution", "cell size for a short-range laser (0 = --resolution), m", 0, 1.0, "m",
       [](SlamOptions& o) -> double& { return o.front_end.map.short_range_resolution_m; }},
      {"--short-range-hole-width", "hole width for a short-range laser (0 = --hole-width), m", 0, 5, "m",
       [](SlamOptions& o) -> double& { return o.front_end.map.short_range_hole_width_m; }},
      {"--rfid-read-sigma", "spread of a tag around the reader at one read, m", 0.0001, 5, "m",
       [](SlamOptions& o) -> double& { return o.tags.rfid_read_sigma_m; }},
      {"--max-range", "ignore hits beyond, m", 0.5, 200, "m",
       [](SlamOptions& o) -> double& { return o.front_end.map.max_range_m; }},
      {"--min-travel", "motion before a scan is integrated, m", 0, 10, "m",
       [](SlamOptions& o) -> double& { return o.front_end.min_travel_m; }},
      {"--min-rotation", "rotation before a scan is integrated, rad", 0, 3.1416, "rad",
       [](SlamOptions& o) -> double& { return o.front_end.min_rotation_rad; }},
      {"--sigma-xy", "first search step, m", 0.001, 2, "m",
       [](SlamOptions& o) -> double& { return o.front_end.matcher.search_sigma_xy_m; }},
      {"--sigma-heading", "first search step, rad", 0.001, 3.1416, "rad",
       [](SlamOptions& o) -> double& { return o.front_end.matcher.search_sigma_heading_rad; }},
      {"--max-match-correction", "a match farther than this from the odometry prediction keeps odometry, m", 0.01, 20,
       "m", [](SlamOptions& o) -> double& { return o.front_end.max_match_correction_m; }},
      {"--match-weak-ratio", "keep odometry along match directions weaker than this fraction of the strongest", 0, 1,
       "", [](SlamOptions& o) -> double& { return o.front_end.match_weak_ratio; }},
      {"--match-weak-max-range", "...for sensors whose maximum range is at most this, m", 0, 200, "m",
       [](SlamOptions& o) -> double& { return o.front_end.match_weak_max_range_m; }},
      {"--long-range-match-weak-ratio", "the same for sensors of longer range (0 = off)", 0, 1, "",
       [](SlamOptions& o) -> double& { return o.front_end.long_range_match_weak_ratio; }},
      // The pose graph's weights (docs/algorithm.md, "Back end"): how a loop closure's correction is shared out.
      {"--sequential-sigma-xy", "assumed std of a front-end edge between keyframes, m", 0.0001, 10, "m",
       [](SlamOptions& o) -> double& { return o.back_end.sequential_sigma_xy_m; }},
      {"--sequential-sigma-heading", "assumed std of a front-end edge between keyframes, rad", 0.0001, 3.1416, "rad",
       [](SlamOptions& o) -> double& { return o.back_end.sequential_sigma_heading_rad; }},
      {"--loop-sigma-xy", "assumed std of a loop-closure edge, m", 0.0001, 10, "m",
       [](SlamOptions& o) -> double& { return o.back_end.loop_search.loop_sigma_xy_m; }},
      {"--loop-sigma-heading", "assumed std of a loop-closure edge, rad", 0.0001, 3.1416, "rad",
       [](SlamOptions& o) -> double& { return o.back_end.loop_search.loop_sigma_heading_rad; }},
      {"--odometry-smoothing", "weight of the odometry between scans in the trajectory's positions (0 = off)", 0, 1000,
       "", [](SlamOptions& o) -> double& { return o.back_end.odometry_smoothing_weight; }},
      {"--odometry-smoothing-width", "Cauchy width on a step's disagreement with odometry, m", 0, 10, "m",
       [](SlamOptions& o) -> double& { return o.back_end.odometry_smoothing_width_m; }},
      {"--robust-kernel-width", "Cauchy kernel width on loop edges, in sigmas", 0.1, 100, "",
       [](SlamOptions& o) -> double& { return o.back_end.robust_kernel_width; }},
      // The loop search (docs/algorithm.md, "Back end"): which closures are found and accepted.
      {"--loop-min-score", "mean likelihood a loop closure needs (0..1)", 0, 1, "",
       [](SlamOptions& o) -> double& { return o.back_end.loop_search.loop_min_score; }},
      {"--loop-rival-ratio", "reject a closure when a different pose scores this fraction of the best", 0, 1, "",
       [](SlamOptions& o) -> double& { return o.back_end.loop_search.loop_rival_ratio; }},
      {"--loop-search-radius", "old keyframes this close to the estimate are loop candidates, m", 0.1, 100, "m",
       [](SlamOptions& o) -> double& { return o.back_end.loop_search.loop_search_radius_m; }},
      {"--loop-min-travel-gap", "...when driven past at least this much path ago, m", 0, 10000, "m",
       [](SlamOptions& o) -> double& { return o.back_end.loop_search.loop_min_travel_gap_m; }},
      {"--rebuild-min-shift", "rebuild the map once a keyframe moved this far since it was drawn, m", 0, 10, "m",
       [](SlamOptions& o) -> double& { return o.back_end.rebuild_min_shift_m; }},
  };
  return options;
}

const std::vector<IntOption>& intOptions() {
  static const std::vector<IntOption> options = {
      {"--quality", "map blend weight of a hit, out of 256", 1, 256,
       [](SlamOptions& o) -> int& { return o.front_end.map.hit_quality; }},
      {"--search-failures", "failed mutations before the search stops", 0, 100000,
       [](SlamOptions& o) -> int& { return o.front_end.matcher.search_max_failures; }},
      {"--loop-every", "search for a loop closure at every n-th keyframe", 1, 1000,
       [](SlamOptions& o) -> int& { return o.back_end.loop_search.loop_search_every; }},
      {"--loop-lag", "apply a loop search this many keyframes later, searching beside the front end; 0 = at once",
       0, 1000, [](SlamOptions& o) -> int& { return o.back_end.loop_search_lag_keyframes; }},
      {"--prune-covering", "keep the scans of this many passes per place and heading; 0 keeps every scan", 0, 1000,
       [](SlamOptions& o) -> int& { return o.back_end.pruning.prune_max_covering; }},
  };
  return options;
}

std::string rangeText(double min, double max) {
  char text[64];
  std::snprintf(text, sizeof text, "%g..%g", min, max);
  return text;
}

}  // namespace

void addSlamOptionArgs(ArgSpec& spec) {
  for (const auto& o : numericOptions()) spec.valued.insert(o.name);
  for (const auto& o : intOptions()) spec.valued.insert(o.name);
  spec.valued.insert("--seed");
  spec.flags.insert("--no-tags");
  spec.flags.insert("--odometry-start-only");
}

Result<SlamOptions> slamOptionsFromArgs(const ArgList& args) {
  SlamOptions options;
  for (const auto& o : numericOptions()) {
    double& field = o.field(options);
    auto v = args.number(o.name, field, o.min, o.max, o.unit);
    if (!v) return std::unexpected(v.error());
    field = *v;
  }
  for (const auto& o : intOptions()) {
    int& field = o.field(options);
    auto v = args.integer(o.name, field, o.min, o.max);
    if (!v) return std::unexpected(v.error());
    field = static_cast<int>(*v);
  }
  auto seed = args.seed("--seed", options.front_end.matcher.seed);
  if (!seed) return std::unexpected(seed.error());
  options.front_end.matcher.seed = *seed;
  if (args.has("--no-tags")) options.tags.use_tags = false;
  if (args.has("--odometry-start-only")) options.front_end.matcher.search_from_last_motion = false;
  if (options.front_end.map.resolution_m < 0.005) return makeError("--resolution must be at least 0.005 m");
  // Asked for explicitly, a search map that is not coarser is a mistake; left at its default it just turns off
  // (slam_options.h) when --resolution alone is made coarse.
  if (args.value("--coarse-match-resolution") && options.front_end.map.coarse_match_resolution_m != 0.0 &&
      !(options.front_end.map.coarse_match_resolution_m > options.front_end.map.resolution_m))
    return makeError("--coarse-match-resolution must be 0 (off) or coarser than --resolution");
  // An edge's information is 1/sigma²: a zero sigma would put an infinity into the pose graph.
  if (!(options.back_end.sequential_sigma_xy_m > 0.0 && options.back_end.sequential_sigma_heading_rad > 0.0 &&
        options.back_end.loop_search.loop_sigma_xy_m > 0.0 &&
        options.back_end.loop_search.loop_sigma_heading_rad > 0.0))
    return makeError("the --sequential-sigma-* and --loop-sigma-* options must be positive");
  return options;
}

std::string slamOptionsHelp() {
  std::string text;
  const SlamOptions defaults;
  SlamOptions copy = defaults;
  for (const auto& o : numericOptions()) {
    text += "  " + std::string(o.name) + " X\t" + o.help + " (" + rangeText(o.min, o.max) + ", default " +
            std::to_string(o.field(copy)) + ")\n";
  }
  for (const auto& o : intOptions()) {
    text += "  " + std::string(o.name) + " N\t" + o.help + " (" + std::to_string(o.min) + ".." + std::to_string(o.max) +
            ", default " + std::to_string(o.field(copy)) + ")\n";
  }
  text +=
      "  --seed N\trandom seed of the pose search (default " + std::to_string(defaults.front_end.matcher.seed) + ")\n";
  text += "  --no-tags\tignore RFID reads\n";
  text += "  --odometry-start-only\tsearch each scan from the odometry prediction only, not also from the last motion\n";
  return text;
}

}  // namespace slamr::cli
