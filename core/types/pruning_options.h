#pragma once
// Bounded memory on revisits (core/slam/history_pruning.h): a keyframe whose place (within prune_radius_m, facing
// within prune_heading_rad) retained keyframes of prune_max_covering earlier passes already hold is dropped, with
// the integrated scans anchored to it; its graph node and per-scan poses stay. Passes are told apart by
// prune_min_travel_gap_m of path.

namespace slamr {

struct PruningOptions {
  bool prune_history = true;  // false = keep every keyframe's scan and every integrated scan
  double prune_radius_m = 0.30;
  double prune_heading_rad = 0.35;
  int prune_max_covering = 4;  // passes kept per place and heading (more = more memory); 4 leaves
                               // intel and fr079 bit-identical (2 and 3 prune a few there)
  double prune_min_travel_gap_m = 5.0;
};

}  // namespace slamr
