#pragma once
// What the back end has done so far (for logs, tests and tuning).

namespace slamr {

struct BackEndStats {
  int keyframes = 0;
  int loop_searches = 0;
  int loops_accepted = 0;
  int loops_ambiguous = 0;
  int loops_low_score = 0;
  int loops_seen_through = 0;  // refused: the match put walls on floor an old scan saw through
  int optimizations = 0;
  int map_rebuilds = 0;
  int tag_edges = 0;         // returns to a known RFID tag that became pose-graph edges
  int keyframes_pruned = 0;  // keyframes whose scan was dropped as redundant (history_pruning.h)
  int scans_pruned = 0;      // integrated scans dropped with them
};

}  // namespace slamr
