#pragma once
// Every tunable of the estimator in one plain struct. Defaults are the ones docs/algorithm.md measured.
#include <cstdint>

namespace slamr {

struct SlamOptions {
  // Map (M)
  double resolution_m = 0.05;     // cell size
  double initial_size_m = 20.0;   // side of the square grid at start; it grows as the robot leaves it
  double hole_width_m = 0.50;     // tinySLAM's hole width: the obstacle "valley" written around a hit
                                  // (0.30 narrowed the matcher's basin: fr079 diverged, see docs/algorithm.md)
  int hit_quality = 50;           // tinySLAM's blend weight (out of 256) for rays with a hit
  int no_return_quality = 12;     // weight for no-return rays (free space up to no_return_clip_m)
  double no_return_clip_m = 5.0;  // how far a no-return ray clears space
  double max_range_m = 30.0;      // hits beyond this are not integrated nor matched
  // A short-range laser (maximum range at most match_weak_max_range_m, e.g. the URG-04LX) maps small rooms, where
  // the 0.50 m valley and 5 cm cells blur the objects the matcher needs: it gets finer cells and a narrower hole
  // (docs/algorithm.md, "Small rooms"). 0 = use resolution_m / hole_width_m for every sensor.
  double short_range_resolution_m = 0.025;
  double short_range_hole_width_m = 0.20;
  // Coarse-to-fine matching (issue 6): a second map with this cell size is kept beside the resolution_m one; the
  // random search runs on it, Gauss-Newton then polishes on the fine map. 0 (or not coarser than resolution_m) = off.
  // Long-range lasers only. With resolution_m 0.03, 0.04 is 7 % more accurate on Intel than the defaults but costs
  // mit-csail a quarter more CPU (92-131x real time against 149x), so it is not the default (docs/algorithm.md).
  double coarse_match_resolution_m = 0.0;

  // Scan integration
  double min_travel_m = 0.20;  // motion needed before a scan is written into the map
  double min_rotation_rad = 0.10;

  // Pose search (S): random-mutation hill climbing around the odometry prediction
  double search_sigma_xy_m = 0.10;
  double search_sigma_heading_rad = 0.15;
  int search_max_failures = 200;           // stop after this many failed trials in a row
  int search_halve_after = 10;             // failed trials before the step sizes are halved
  int search_max_halvings = 6;             // stop after this many halvings (0.10 m → 1.6 mm): Gauss-Newton takes over
  int refine_iterations = 8;               // Gauss-Newton steps on the interpolated map after the random search
  bool refine_first = false;               // Gauss-Newton from the prediction before the random search too
  double match_point_spacing_m = 0.0;      // thin hits closer than this before matching (0 = use every hit)
  bool search_from_last_motion = true;     // a second search from the last scan's motion repeated (constant
                                           // velocity); the better fit wins (catches wrong odometry steps);
                                           // long-range lasers only, as the smoothing below
  double max_match_correction_m = 0.5;     // a match farther than this from the odometry prediction is refused
  double max_match_correction_rad = 0.35;  // (kept as odometry) — see slam_r_estimator.cpp
  double max_match_distance = 30000.0;     // a match whose mean map value is worse than this is refused too
                                           // (unknown = 32768: the scan does not fit the map, trust odometry)
  double match_weak_ratio = 0.2;           // a match keeps odometry along a direction whose curvature is below this
                                           // fraction of the strongest (a corridor's axis); 0 = take the match as is
  double match_weak_max_range_m = 10.0;    // ...for sensors whose maximum range is at most this (URG: 5.6 m)
  double long_range_match_weak_ratio = 0.07;  // the same rule for longer-range sensors (SICK): only a nearly flat
                                              // axis, as in a corridor whose far features are few (0 = off)
  int min_match_points = 20;                  // fewer hits than this: trust odometry for that scan
  double max_odometry_jump_m = 5.0;           // an odometry step longer than this between scans is ignored as broken
  std::uint64_t seed = 1;                     // the search is deterministic for a fixed seed

  // Global consistency: keyframes → pose graph → loop closures → sparse optimisation → map rebuild.
  bool use_loop_closure = true;         // false = the plain tinySLAM filter (no graph, no rebuilds)
  double keyframe_travel_m = 0.20;      // a new keyframe (graph node) after this much motion...
  double keyframe_rotation_rad = 0.10;  // ...or this much turning
  double sequential_sigma_xy_m = 0.02;  // assumed std of a front-end edge between consecutive keyframes
  double sequential_sigma_heading_rad = 0.005;
  int loop_search_every = 5;             // search for a loop closure at every n-th keyframe
  double loop_search_radius_m = 4.0;     // old keyframes this close to the estimate are candidates
  double loop_min_travel_gap_m = 10.0;   // ...when driven past at least this much path ago
  double loop_window_xy_m = 1.5;         // branch-and-bound window: ±x, ±y...
  double loop_window_heading_rad = 0.5;  // ...and ±heading around the estimate
  double loop_recent_window_xy_m = 0.3;  // smaller window while closures keep coming (the estimate is good)...
  double loop_recent_window_heading_rad = 0.1;
  int loop_recent_keyframes = 20;  // ...i.e. one was accepted within this many keyframes
  double loop_max_range_m = 10.0;  // hits used by the loop search
  double loop_min_score = 0.5;     // mean likelihood a closure needs (0..1)
  double loop_rival_ratio = 0.9;   // reject when a different pose scores this fraction of the best
  double loop_sigma_xy_m = 0.05;   // assumed std of a loop-closure edge
  double loop_sigma_heading_rad = 0.02;
  double robust_kernel_width = 3.0;         // Cauchy kernel width on loop edges, in sigmas
  bool robust_sequential_edges = false;     // the kernel on front-end edges too (lets closures overrule a bad match)
  int optimize_iterations = 15;             // Levenberg-Marquardt iterations per optimisation
  double optimize_min_correction_m = 0.03;  // optimise at once when a closure disagrees with the estimate by this...
  double optimize_min_correction_rad = 0.01;
  int optimize_max_pending = 10;      // ...else once this many agreeing closures have piled up
  double rebuild_min_shift_m = 0.20;  // rebuild the map once a keyframe moved this much since it was drawn
  // The per-scan trajectory: positions smoothed with the odometry between scans (odometry_smoothing.h).
  // Long-range lasers only (the paper's rooms keep their matched poses: docs/algorithm.md).
  double odometry_smoothing_weight = 1.0;    // (match noise / odometry noise per scan step)^2; 0 = off
  double odometry_smoothing_width_m = 0.01;  // Cauchy width: a step that far off odometry (a slip) counts little

  // Bounded memory on revisits (history_pruning.h): a keyframe whose place (within prune_radius_m, facing within
  // prune_heading_rad) retained keyframes of prune_max_covering earlier passes already hold is dropped, with the
  // integrated scans anchored to it; its graph node and per-scan poses stay. Passes are told apart by
  // prune_min_travel_gap_m of path.
  bool prune_history = true;  // false = keep every keyframe's scan and every integrated scan
  double prune_radius_m = 0.30;
  double prune_heading_rad = 0.35;
  int prune_max_covering = 4;  // passes kept per place and heading (more = more memory); 4 leaves
                               // intel and fr079 bit-identical (2 and 3 prune a few there)
  double prune_min_travel_gap_m = 5.0;

  // Landmarks (R): RFID tags (rfid_landmarks.h)
  bool use_tags = true;
  double rfid_read_range_m = 0.12;       // the reader's maximum read range (ID-12LA with an ISO card)
  double rfid_mean_read_range_m = 0.10;  // where a tag typically is when first read: near the edge of the field
  double rfid_mount_x_m = 0.0;           // reader antenna in the robot frame: on the right side, facing out
  double rfid_mount_y_m = -0.25;
  double rfid_mount_heading_rad = -1.5707963267948966;
  double rfid_read_sigma_m = 0.03;        // spread of the tag's position relative to the reader at a read
  double rfid_max_object_radius_m = 0.6;  // larger blobs are walls, not tagged objects
};

}  // namespace slamr
