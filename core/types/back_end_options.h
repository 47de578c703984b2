#pragma once
// The back end (core/slam/pose_graph_back_end.h): keyframes → pose graph → loop closures → sparse optimisation
// → map rebuild, and the per-scan trajectory drawn from it.
#include "core/types/loop_search_options.h"
#include "core/types/pruning_options.h"

namespace slamr {

struct BackEndOptions {
  LoopSearchOptions loop_search;
  PruningOptions pruning;

  bool use_loop_closure = true;         // false = the plain tinySLAM filter (no graph, no rebuilds)
  double keyframe_travel_m = 0.20;      // a new keyframe (graph node) after this much motion...
  double keyframe_rotation_rad = 0.10;  // ...or this much turning
  double sequential_sigma_xy_m = 0.02;  // assumed std of a front-end edge between consecutive keyframes
  double sequential_sigma_heading_rad = 0.005;
  double robust_kernel_width = 3.0;         // Cauchy kernel width on loop edges, in sigmas
  bool robust_sequential_edges = false;     // the kernel on front-end edges too (lets closures overrule a bad match)
  int optimize_iterations = 15;             // Levenberg-Marquardt iterations per optimisation
  double optimize_min_correction_m = 0.03;  // optimise at once when a closure disagrees with the estimate by this...
  double optimize_min_correction_rad = 0.01;
  int optimize_max_pending = 10;      // ...else once this many agreeing closures have piled up
  double rebuild_min_shift_m = 0.20;  // rebuild the map once a keyframe moved this much since it was drawn
  // 0: a loop search runs at its keyframe, on the estimator's thread. n > 0: it runs on a second thread beside the
  // front end and its result is applied when the n-th keyframe after it is made (the front end waits there if the
  // search is not done), so results never depend on thread timing. At most loop_search_every is useful. Off by
  // default: applying closures later moves the relation errors (5: intel 0.01957 m, fr079 0.03409 m against
  // 0.01910 m and 0.03345 m at 0; BENCHMARKS.md §1), so it is a speed option (`slamr map --loop-lag 5`).
  int loop_search_lag_keyframes = 0;
  // The per-scan trajectory: positions smoothed with the odometry between scans (odometry_smoothing.h).
  // Long-range lasers only (the paper's rooms keep their matched poses: docs/algorithm.md).
  double odometry_smoothing_weight = 1.0;    // (match noise / odometry noise per scan step)^2; 0 = off
  double odometry_smoothing_width_m = 0.01;  // Cauchy width: a step that far off odometry (a slip) counts little
};

}  // namespace slamr
