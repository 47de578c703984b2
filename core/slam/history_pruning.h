#pragma once
// Bounded memory for long runs: a keyframe whose view is already held by enough retained keyframes from earlier
// passes is redundant. Its laser hits (loop-closure search) and the integrated scans anchored to it (map
// rebuilds) are then dropped; its graph node and the per-scan poses stay. Retained keyframes therefore grow
// with the area covered (and the headings it was seen from), not with the time driven. A single pass never
// prunes anything: only a revisit can make a keyframe redundant. See docs/algorithm.md, "Bounded memory".
#include <vector>

#include "core/slam/keyframe.h"
#include "core/slam/pose_graph.h"

namespace slamr {

struct HistoryPruningOptions {
  bool enabled = true;
  double radius_m = 0.30;         // a retained keyframe this close...
  double heading_rad = 0.35;      // ...and facing within this much covers the new one's view
  int max_covering = 4;           // a keyframe covered by this many earlier passes is dropped
  double min_travel_gap_m = 5.0;  // only keyframes at least this much path older cover (an earlier pass), and
                                  // coverers count as separate passes when this much path lies between them
  double settle_travel_m = 1.5;   // decide once this much path is behind the keyframe: it has left the
                                  // loop-closure query (LoopClosureOptions::query_travel_m) and its pose settled
};

class HistoryPruner {
 public:
  explicit HistoryPruner(const HistoryPruningOptions& options) : m_options(options) {}

  // Call after each new keyframe. Returns the indices (into `keyframes`) that became redundant: the caller
  // drops their scan data. Each keyframe is decided once, in order, at its pose in `graph` at that time.
  std::vector<int> update(const std::vector<Keyframe>& keyframes, const PoseGraph& graph);

  std::size_t retainedCount() const { return m_retained.size(); }

 private:
  int coveringCount(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int candidate) const;

  HistoryPruningOptions m_options;
  int m_next = 0;               // first keyframe not decided yet
  std::vector<int> m_retained;  // decided and kept, in keyframe order
};

}  // namespace slamr
