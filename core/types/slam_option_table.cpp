#include "core/types/slam_option_table.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/types/slam_option_leaves.h"

namespace slamr {
namespace {

// Marks the English texts the preferences page translates: lupdate reads this file and takes the marker for
// QT_TRANSLATE_NOOP (app/workstation/CMakeLists.txt); here it is only the text, and nothing of Qt is used.
#define SLAMR_TRANSLATE_NOOP(context, text) text

// One row per leaf. The key is the member's own name, so it cannot drift from the leaf it names; it is not the
// nesting path (front_end.map...), as it was when SlamOptions was one flat struct: old sessions and settings read.
// Ranges are what the estimator can run with, wide enough for any robot we know; 3.1416 rad is π.
#define SLAMR_ROW(group, name, flag, label, help, module, min, max, unit) \
  SlamOptionRow { #name, flag, label, help, SlamOptionModule::module, min, max, unit, SLAMR_SLAM_OPTION(group.name) }
constexpr double kPi = 3.1416;
constexpr double kSeedMax = 18446744073709551615.0;

constexpr auto kRows = std::to_array<SlamOptionRow>({
    // The front end's map (core/types/map_options.h).
    SLAMR_ROW(front_end.map, resolution_m, "--resolution", SLAMR_TRANSLATE_NOOP("SlamOption", "Map resolution"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "map cell size"), FrontEnd, 0.005, 1.0, "m"),
    SLAMR_ROW(front_end.map, initial_size_m, "--initial-size", SLAMR_TRANSLATE_NOOP("SlamOption", "Initial map size"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "side of the square map at start; it grows as the robot leaves it"),
              FrontEnd, 1, 2000, "m"),
    SLAMR_ROW(front_end.map, hole_width_m, "--hole-width", SLAMR_TRANSLATE_NOOP("SlamOption", "Hole width"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "tinySLAM hole width"), FrontEnd, 0.01, 5, "m"),
    SLAMR_ROW(front_end.map, hit_quality, "--quality", SLAMR_TRANSLATE_NOOP("SlamOption", "Hit quality"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "map blend weight of a hit, out of 256"), FrontEnd, 1, 256, ""),
    SLAMR_ROW(front_end.map, no_return_quality, "--no-return-quality",
              SLAMR_TRANSLATE_NOOP("SlamOption", "No-return quality"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "map blend weight of a ray without a hit, out of 256"), FrontEnd, 0,
              256, ""),
    SLAMR_ROW(front_end.map, no_return_clip_m, "--no-return-clip",
              SLAMR_TRANSLATE_NOOP("SlamOption", "No-return clearing"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "how far a ray without a hit clears space"), FrontEnd, 0, 100, "m"),
    SLAMR_ROW(front_end.map, max_range_m, "--max-range", SLAMR_TRANSLATE_NOOP("SlamOption", "Maximum range"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "ignore hits beyond"), FrontEnd, 0.5, 200, "m"),
    SLAMR_ROW(front_end.map, short_range_resolution_m, "--short-range-resolution",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Short-range resolution"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "cell size for a short-range laser (0 = the map resolution)"),
              FrontEnd, 0, 1.0, "m"),
    SLAMR_ROW(front_end.map, short_range_hole_width_m, "--short-range-hole-width",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Short-range hole width"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "hole width for a short-range laser (0 = the hole width)"), FrontEnd,
              0, 5, "m"),
    SLAMR_ROW(front_end.map, coarse_match_resolution_m, "--coarse-match-resolution",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Coarse search resolution"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "cell size of a second map for the pose search (0 = off)"), FrontEnd,
              0, 1.0, "m"),
    // The front end: when a scan is written into the map.
    SLAMR_ROW(front_end, min_travel_m, "--min-travel", SLAMR_TRANSLATE_NOOP("SlamOption", "Minimum travel"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "motion before a scan is integrated"), FrontEnd, 0, 10, "m"),
    SLAMR_ROW(front_end, min_rotation_rad, "--min-rotation", SLAMR_TRANSLATE_NOOP("SlamOption", "Minimum rotation"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "rotation before a scan is integrated"), FrontEnd, 0, kPi, "rad"),
    // The pose search (core/types/matcher_options.h).
    SLAMR_ROW(front_end.matcher, search_sigma_xy_m, "--sigma-xy", SLAMR_TRANSLATE_NOOP("SlamOption", "Search step xy"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "first search step"), Matcher, 0.001, 2, "m"),
    SLAMR_ROW(front_end.matcher, search_sigma_heading_rad, "--sigma-heading",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Search step heading"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "first search step"), Matcher, 0.001, kPi, "rad"),
    SLAMR_ROW(front_end.matcher, search_max_failures, "--search-failures",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Search failures"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "failed mutations before the search stops"), Matcher, 0, 100000, ""),
    SLAMR_ROW(front_end.matcher, search_halve_after, "--search-halve-after",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Halve steps after"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "failed mutations before the search steps are halved"), Matcher, 1,
              10000, ""),
    SLAMR_ROW(front_end.matcher, search_max_halvings, "--search-max-halvings",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Maximum halvings"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "halvings before the random search stops and Gauss-Newton takes over"),
              Matcher, 0, 30, ""),
    SLAMR_ROW(front_end.matcher, refine_iterations, "--refine-iterations",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Refinement iterations"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "Gauss-Newton steps on the interpolated map after the random search"),
              Matcher, 0, 100, ""),
    SLAMR_ROW(front_end.matcher, refine_first, "--refine-first", SLAMR_TRANSLATE_NOOP("SlamOption", "Refine first"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "Gauss-Newton from the prediction before the random search too"),
              Matcher, 0, 1, ""),
    SLAMR_ROW(front_end.matcher, match_point_spacing_m, "--match-point-spacing",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Match point spacing"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "thin hits closer than this before matching (0 = use every hit)"),
              Matcher, 0, 1, "m"),
    SLAMR_ROW(front_end.matcher, search_from_last_motion, "--odometry-start-only",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Search from last motion"),
              SLAMR_TRANSLATE_NOOP(
                  "SlamOption",
                  "a second search from the last scan's motion repeated, the better fit wins (long-range lasers)"),
              Matcher, 0, 1, ""),
    // The front end: which matches it trusts.
    SLAMR_ROW(front_end, max_match_correction_m, "--max-match-correction",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Maximum match correction"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "a match farther than this from the odometry prediction keeps odometry"),
              FrontEnd, 0.01, 20, "m"),
    SLAMR_ROW(front_end, max_match_correction_rad, "--max-match-turn",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Maximum match turn"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "a match turned more than this from the odometry prediction keeps odometry"),
              FrontEnd, 0.01, kPi, "rad"),
    SLAMR_ROW(front_end, max_match_distance, "--max-match-distance",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Maximum match distance"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "a match whose mean map value is worse than this keeps odometry (unknown = 32768)"),
              FrontEnd, 0, 65535, ""),
    SLAMR_ROW(front_end, match_weak_ratio, "--match-weak-ratio", SLAMR_TRANSLATE_NOOP("SlamOption", "Weak match ratio"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "keep odometry along match directions weaker than this fraction of the strongest"),
              FrontEnd, 0, 1, ""),
    SLAMR_ROW(front_end, match_weak_max_range_m, "--match-weak-max-range",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Weak match maximum range"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "the weak match ratio holds for sensors whose maximum range is at most this"),
              FrontEnd, 0, 200, "m"),
    SLAMR_ROW(front_end, long_range_match_weak_ratio, "--long-range-match-weak-ratio",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Long-range weak match ratio"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "the same for sensors of longer range (0 = off)"), FrontEnd, 0, 1, ""),
    SLAMR_ROW(front_end, min_match_points, "--min-match-points",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Minimum match points"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "a scan with fewer hits than this keeps odometry"), FrontEnd, 0,
              100000, ""),
    SLAMR_ROW(front_end, max_odometry_jump_m, "--max-odometry-jump",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Maximum odometry jump"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "an odometry step longer than this between scans is ignored as broken"),
              FrontEnd, 0.1, 1000, "m"),
    SLAMR_ROW(front_end.matcher, seed, "--seed", SLAMR_TRANSLATE_NOOP("SlamOption", "Seed"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "random seed of the pose search (a fixed seed repeats a run)"),
              Matcher, 0, kSeedMax, ""),
    // The back end (core/types/back_end_options.h), its loop search and pruning.
    SLAMR_ROW(back_end, use_loop_closure, "--no-loop-closure", SLAMR_TRANSLATE_NOOP("SlamOption", "Loop closure"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "a pose graph closes loops behind the front end (off = the plain tinySLAM filter)"),
              BackEnd, 0, 1, ""),
    SLAMR_ROW(back_end, keyframe_travel_m, "--keyframe-travel", SLAMR_TRANSLATE_NOOP("SlamOption", "Keyframe travel"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "a new keyframe after this much motion"), BackEnd, 0.01, 20, "m"),
    SLAMR_ROW(back_end, keyframe_rotation_rad, "--keyframe-rotation",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Keyframe rotation"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "a new keyframe after this much turning"), BackEnd, 0.01, kPi, "rad"),
    SLAMR_ROW(back_end, sequential_sigma_xy_m, "--sequential-sigma-xy",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Sequential edge sigma xy"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "assumed std of a front-end edge between keyframes"), BackEnd, 0.0001,
              10, "m"),
    SLAMR_ROW(back_end, sequential_sigma_heading_rad, "--sequential-sigma-heading",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Sequential edge sigma heading"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "assumed std of a front-end edge between keyframes"), BackEnd, 0.0001,
              kPi, "rad"),
    SLAMR_ROW(back_end.loop_search, loop_search_every, "--loop-every",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Loop search every"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "search for a loop closure at every n-th keyframe"), BackEnd, 1, 1000,
              ""),
    SLAMR_ROW(back_end.loop_search, loop_search_radius_m, "--loop-search-radius",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Loop search radius"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "old keyframes this close to the estimate are loop candidates"),
              BackEnd, 0.1, 100, "m"),
    SLAMR_ROW(back_end.loop_search, loop_min_travel_gap_m, "--loop-min-travel-gap",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Loop travel gap"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "a loop candidate was driven past at least this much path ago"),
              BackEnd, 0, 10000, "m"),
    SLAMR_ROW(back_end.loop_search, loop_window_xy_m, "--loop-window-xy",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Loop window xy"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "branch-and-bound window around the estimate, plus or minus in x and y"),
              BackEnd, 0.01, 20, "m"),
    SLAMR_ROW(back_end.loop_search, loop_window_heading_rad, "--loop-window-heading",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Loop window heading"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "branch-and-bound window around the estimate, plus or minus in heading"),
              BackEnd, 0.01, kPi, "rad"),
    SLAMR_ROW(back_end.loop_search, loop_recent_window_xy_m, "--loop-recent-window-xy",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Recent loop window xy"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "the narrower window while closures keep coming, in x and y"), BackEnd,
              0.01, 20, "m"),
    SLAMR_ROW(back_end.loop_search, loop_recent_window_heading_rad, "--loop-recent-window-heading",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Recent loop window heading"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "the narrower window while closures keep coming, in heading"), BackEnd,
              0.01, kPi, "rad"),
    SLAMR_ROW(back_end.loop_search, loop_recent_keyframes, "--loop-recent-keyframes",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Recent closure keyframes"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "closures keep coming while one was accepted within this many keyframes"),
              BackEnd, 0, 100000, ""),
    SLAMR_ROW(back_end.loop_search, loop_max_range_m, "--loop-max-range",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Loop search range"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "hits used by the loop search"), BackEnd, 0.5, 200, "m"),
    SLAMR_ROW(back_end.loop_search, loop_min_score, "--loop-min-score",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Loop minimum score"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "mean likelihood a loop closure needs"), BackEnd, 0, 1, ""),
    SLAMR_ROW(back_end.loop_search, loop_rival_ratio, "--loop-rival-ratio",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Loop rival ratio"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "reject a closure when a different pose scores this fraction of the best"),
              BackEnd, 0, 1, ""),
    SLAMR_ROW(back_end.loop_search, loop_sigma_xy_m, "--loop-sigma-xy",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Loop edge sigma xy"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "assumed std of a loop-closure edge"), BackEnd, 0.0001, 10, "m"),
    SLAMR_ROW(back_end.loop_search, loop_sigma_heading_rad, "--loop-sigma-heading",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Loop edge sigma heading"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "assumed std of a loop-closure edge"), BackEnd, 0.0001, kPi, "rad"),
    SLAMR_ROW(back_end, robust_kernel_width, "--robust-kernel-width",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Robust kernel width"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "Cauchy kernel width on loop edges, in sigmas"), BackEnd, 0.1, 100,
              ""),
    SLAMR_ROW(back_end, robust_sequential_edges, "--robust-sequential-edges",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Robust sequential edges"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "the robust kernel on front-end edges too (lets closures overrule a bad match)"),
              BackEnd, 0, 1, ""),
    SLAMR_ROW(back_end, optimize_iterations, "--optimize-iterations",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Optimisation iterations"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "Levenberg-Marquardt iterations per optimisation"), BackEnd, 0, 1000,
              ""),
    SLAMR_ROW(back_end, optimize_min_correction_m, "--optimize-min-correction",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Optimise at correction"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "optimise at once when a closure disagrees with the estimate by this"),
              BackEnd, 0, 10, "m"),
    SLAMR_ROW(back_end, optimize_min_correction_rad, "--optimize-min-turn",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Optimise at turn"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "optimise at once when a closure disagrees with the estimate by this"),
              BackEnd, 0, kPi, "rad"),
    SLAMR_ROW(back_end, optimize_max_pending, "--optimize-max-pending",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Pending closures"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "otherwise optimise once this many agreeing closures have piled up"),
              BackEnd, 1, 10000, ""),
    SLAMR_ROW(back_end, rebuild_min_shift_m, "--rebuild-min-shift", SLAMR_TRANSLATE_NOOP("SlamOption", "Rebuild shift"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "rebuild the map once a keyframe moved this far since it was drawn"),
              BackEnd, 0, 10, "m"),
    SLAMR_ROW(back_end, loop_search_lag_keyframes, "--loop-lag", SLAMR_TRANSLATE_NOOP("SlamOption", "Loop search lag"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "apply a loop search this many keyframes later, searching beside the front end; 0 = at once"),
              BackEnd, 0, 1000, ""),
    SLAMR_ROW(back_end, odometry_smoothing_weight, "--odometry-smoothing",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Odometry smoothing"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "weight of the odometry between scans in the trajectory's positions (0 = off)"),
              BackEnd, 0, 1000, ""),
    SLAMR_ROW(back_end, odometry_smoothing_width_m, "--odometry-smoothing-width",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Odometry smoothing width"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "Cauchy width on a step's disagreement with odometry"), BackEnd, 0, 10,
              "m"),
    SLAMR_ROW(back_end.pruning, prune_history, "--no-pruning", SLAMR_TRANSLATE_NOOP("SlamOption", "Prune history"),
              SLAMR_TRANSLATE_NOOP(
                  "SlamOption", "drop the scans of keyframes whose place earlier passes already hold (bounded memory)"),
              BackEnd, 0, 1, ""),
    SLAMR_ROW(back_end.pruning, prune_radius_m, "--prune-radius", SLAMR_TRANSLATE_NOOP("SlamOption", "Prune radius"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "keyframes this close hold the same place"), BackEnd, 0.01, 10, "m"),
    SLAMR_ROW(back_end.pruning, prune_heading_rad, "--prune-heading",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Prune heading"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "...when they face within this angle"), BackEnd, 0.01, kPi, "rad"),
    SLAMR_ROW(back_end.pruning, prune_max_covering, "--prune-covering",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Passes kept"),
              SLAMR_TRANSLATE_NOOP("SlamOption",
                                   "keep the scans of this many passes per place and heading; 0 keeps every scan"),
              BackEnd, 0, 1000, ""),
    SLAMR_ROW(back_end.pruning, prune_min_travel_gap_m, "--prune-min-travel-gap",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Pass travel gap"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "passes are told apart by at least this much path"), BackEnd, 0, 10000,
              "m"),
    // RFID landmarks (core/types/tag_options.h).
    SLAMR_ROW(tags, use_tags, "--no-tags", SLAMR_TRANSLATE_NOOP("SlamOption", "Use tags"),
              SLAMR_TRANSLATE_NOOP(
                  "SlamOption",
                  "RFID tags correct the robot's pose as landmarks (off: they are only placed and named)"),
              Tags, 0, 1, ""),
    SLAMR_ROW(tags, rfid_read_range_m, "--rfid-read-range", SLAMR_TRANSLATE_NOOP("SlamOption", "Read range"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "the reader's maximum read range"), Tags, 0.01, 10, "m"),
    SLAMR_ROW(tags, rfid_mean_read_range_m, "--rfid-mean-read-range",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Typical read distance"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "where a tag typically is when first read (within the read range)"),
              Tags, 0, 10, "m"),
    SLAMR_ROW(tags, rfid_mount_x_m, "--rfid-mount-x", SLAMR_TRANSLATE_NOOP("SlamOption", "Antenna x"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "the reader antenna in the robot frame, forward"), Tags, -5, 5, "m"),
    SLAMR_ROW(tags, rfid_mount_y_m, "--rfid-mount-y", SLAMR_TRANSLATE_NOOP("SlamOption", "Antenna y"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "the reader antenna in the robot frame, to the left"), Tags, -5, 5,
              "m"),
    SLAMR_ROW(tags, rfid_mount_heading_rad, "--rfid-mount-heading",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Antenna heading"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "where the reader antenna faces in the robot frame"), Tags, -kPi, kPi,
              "rad"),
    SLAMR_ROW(tags, rfid_read_sigma_m, "--rfid-read-sigma", SLAMR_TRANSLATE_NOOP("SlamOption", "Read spread"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "spread of a tag around the reader at one read"), Tags, 0.0001, 5,
              "m"),
    SLAMR_ROW(tags, rfid_max_object_radius_m, "--rfid-max-object-radius",
              SLAMR_TRANSLATE_NOOP("SlamOption", "Largest object radius"),
              SLAMR_TRANSLATE_NOOP("SlamOption", "larger blobs around a tag are walls, not tagged objects"), Tags, 0.01,
              10, "m"),
});
#undef SLAMR_ROW
// Every leaf has its row: a new option stops the build here until it is described.
static_assert(kRows.size() == slamOptionLeafCount(), "SlamOptions changed: describe the new option in kRows");

constexpr std::array kModuleTitles{SLAMR_TRANSLATE_NOOP("SlamOption", "Front end"),
                                   SLAMR_TRANSLATE_NOOP("SlamOption", "Matcher"),
                                   SLAMR_TRANSLATE_NOOP("SlamOption", "Back end"),
                                   SLAMR_TRANSLATE_NOOP("SlamOption", "Tags")};
#undef SLAMR_TRANSLATE_NOOP

std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

template <typename T>
std::string toText(T value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string toText(bool value) { return value ? "true" : "false"; }

template <typename T>
bool readWhole(std::string_view text, T& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

std::string outOfRange(const SlamOptionRow& row, std::string_view got) {
  const std::string unit = row.unit.empty() ? "" : " " + std::string(row.unit);
  return "must be between " + shortNumber(row.min) + " and " + shortNumber(row.max) + unit + ", got " +
         std::string(got);
}

bool inRange(const SlamOptionRow& row, double value) { return value >= row.min && value <= row.max; }

// Each kind's reading: the parsed value, or what is wrong with the text.
Result<double> readDouble(const SlamOptionRow& row, std::string_view text) {
  double value = 0.0;
  if (!readWhole(text, value) || !std::isfinite(value))
    return makeError("expects a number, got '" + std::string(text) + "'");
  if (!inRange(row, value)) return makeError(outOfRange(row, text));
  return value;
}

Result<int> readInt(const SlamOptionRow& row, std::string_view text) {
  long long value = 0;
  if (!readWhole(text, value)) return makeError("expects a whole number, got '" + std::string(text) + "'");
  if (!inRange(row, static_cast<double>(value))) return makeError(outOfRange(row, text));
  return static_cast<int>(value);
}

Result<bool> readBool(std::string_view text) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  return makeError("expects true or false, got '" + std::string(text) + "'");
}

Result<std::uint64_t> readSeed(std::string_view text) {
  std::uint64_t value = 0;
  if (!readWhole(text, value))  // from_chars takes no sign for an unsigned type: "-1" is refused, not wrapped
    return makeError("expects a whole number from 0 to 18446744073709551615, got '" + std::string(text) + "'");
  return value;
}

template <typename T>
Result<T> readAs(const SlamOptionRow& row, std::string_view text) {
  if constexpr (std::is_same_v<T, double>) return readDouble(row, text);
  else if constexpr (std::is_same_v<T, int>) return readInt(row, text);
  else if constexpr (std::is_same_v<T, bool>) return readBool(text);
  else return readSeed(text);
}

}  // namespace

std::span<const SlamOptionRow> slamOptionTable() { return kRows; }

const SlamOptionRow* findSlamOption(std::string_view key) {
  for (const SlamOptionRow& row : kRows) {
    if (row.key == key) return &row;
  }
  return nullptr;
}

// SlamOptionKind lists the kinds in SlamOptionLeaf's order.
SlamOptionKind slamOptionKind(const SlamOptionRow& row) { return static_cast<SlamOptionKind>(row.leaf.index()); }

std::string_view slamOptionModuleTitle(SlamOptionModule module) {
  return kModuleTitles[static_cast<std::size_t>(module)];
}

std::string slamOptionText(const SlamOptions& options, const SlamOptionRow& row) {
  return std::visit([&](auto leaf) { return toText(leaf(options)); }, row.leaf);
}

std::string slamOptionDefaultText(const SlamOptionRow& row) { return slamOptionText(SlamOptions{}, row); }

Result<void> setSlamOptionText(SlamOptions& options, const SlamOptionRow& row, std::string_view text) {
  return std::visit(
      [&](auto leaf) -> Result<void> {
        auto value = readAs<typename decltype(leaf)::Value>(row, text);
        if (!value) return std::unexpected(value.error());
        leaf(options) = *value;
        return {};
      },
      row.leaf);
}

double slamOptionNumber(const SlamOptions& options, const SlamOptionRow& row) {
  return std::visit([&](auto leaf) { return static_cast<double>(leaf(options)); }, row.leaf);
}

void setSlamOptionNumber(SlamOptions& options, const SlamOptionRow& row, double value) {
  std::visit(
      [&](auto leaf) {
        using T = typename decltype(leaf)::Value;
        if constexpr (std::is_same_v<T, bool>) leaf(options) = value != 0.0;
        else if constexpr (std::is_same_v<T, double>) leaf(options) = value;
        else if constexpr (std::is_same_v<T, int>) leaf(options) = static_cast<int>(std::lround(value));
        else leaf(options) = value <= 0.0 ? 0 : value >= kSeedMax ? UINT64_MAX : static_cast<T>(value);
      },
      row.leaf);
}

std::optional<std::string> slamOptionRangeProblem(const SlamOptions& options, const SlamOptionRow& row) {
  const SlamOptionKind kind = slamOptionKind(row);
  if (kind == SlamOptionKind::Bool || kind == SlamOptionKind::Seed) return std::nullopt;  // every value is valid
  if (inRange(row, slamOptionNumber(options, row))) return std::nullopt;
  return outOfRange(row, slamOptionText(options, row));
}

std::string slamOptionRangeText(const SlamOptionRow& row) { return shortNumber(row.min) + ".." + shortNumber(row.max); }

std::vector<SlamOptionConflict> slamOptionConflicts(const SlamOptions& options) {
  // The typical first-read distance lies inside the read range, and the window used while closures keep coming
  // is the narrower one. The keys are the members' names, as in kRows.
#define SLAMR_PAIR(larger, limit) std::pair<std::string_view, std::string_view>(#larger, #limit)
  static constexpr std::array kPairs{
      SLAMR_PAIR(rfid_mean_read_range_m, rfid_read_range_m),
      SLAMR_PAIR(loop_recent_window_xy_m, loop_window_xy_m),
      SLAMR_PAIR(loop_recent_window_heading_rad, loop_window_heading_rad),
  };
#undef SLAMR_PAIR
  std::vector<SlamOptionConflict> out;
  for (const auto& [larger_key, limit_key] : kPairs) {
    const SlamOptionRow* larger = findSlamOption(larger_key);
    const SlamOptionRow* limit = findSlamOption(limit_key);
    if (slamOptionNumber(options, *larger) > slamOptionNumber(options, *limit)) out.push_back({larger, limit});
  }
  return out;
}

}  // namespace slamr
