#pragma once
// The back end's loop-closure search: which old keyframes are candidates, the branch-and-bound window, when a
// closure is accepted and how much its edge weighs.

namespace slamr {

struct LoopSearchOptions {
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
};

}  // namespace slamr
