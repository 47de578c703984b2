#pragma once
// The back end (as Cartographer's PoseGraph2D): keyframes as graph nodes joined by the front end's motion, loop
// closures searched among old keyframes, RFID returns as constraints, the sparse optimisation, and the history of
// every scan anchored to a keyframe, from which the trajectory and corrected maps are drawn.
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/back_end_stats.h"
#include "core/slam/graph_correction.h"
#include "core/slam/history_pruning.h"
#include "core/slam/keyframe.h"
#include "core/slam/loop_closure.h"
#include "core/slam/loop_search_scratch.h"
#include "core/slam/loop_search_worker.h"
#include "core/slam/map_layout.h"
#include "core/slam/pose_graph.h"
#include "core/slam/scan_history.h"
#include "core/slam/scan_points.h"
#include "core/slam/tag_constraint_gate.h"
#include "core/slam/tag_edges.h"
#include "core/types/measurements.h"
#include "core/types/back_end_options.h"
#include "core/types/tag_options.h"

namespace slamr {

// Where one scan sits in the history: relative to the newest keyframe (or absolute before the first one).
struct ScanAnchor {
  int keyframe_node = -1;
  Pose2D relative;
};

class PoseGraphBackEnd {
 public:
  PoseGraphBackEnd(const BackEndOptions& options, const TagOptions& tags);

  bool enabled() const { return m_options.use_loop_closure; }
  bool needsKeyframe(const Pose2D& pose) const;
  // A new graph node at pose; every loop_search_every-th one searches for a closure, which may optimise.
  std::optional<GraphCorrection> addKeyframe(double time_s, const Pose2D& pose, double travel_m,
                                             const ScanPoints& points, const MapLayout& layout);
  // Drops the scans of keyframes that earlier passes already cover (after addKeyframe, once the front end
  // followed its correction).
  void pruneHistory();
  // Remembers a scan's pose (for the trajectory), relative to the newest keyframe.
  ScanAnchor addScanPose(double time_s, const Pose2D& pose, const std::optional<Pose2D>& odometry);
  void addIntegratedScan(const ScanAnchor& anchor, const ScanPoints& points);

  // A tag read placing the tag at tag_world: a return to a known tag may become a constraint (tag_edges.h,
  // gated by TagConstraintGate), which optimises and redraws the map.
  std::optional<GraphCorrection> addTagRead(const TagRead& read, const Pose2D& tag_world, double travel_m,
                                            const MapLayout& layout);
  // An external constraint between two keyframe nodes; ignored when a node does not exist.
  std::optional<GraphCorrection> addConstraint(const PoseGraphEdge& edge, const MapLayout& layout);
  std::optional<GraphCorrection> optimizeNow(const MapLayout& layout);

  // The per-scan trajectory at the optimised poses; smoothed with the odometry between scans when asked.
  std::vector<std::pair<double, Pose2D>> trajectory(bool smooth_with_odometry) const;

  const PoseGraph& graph() const { return m_graph; }
  const std::vector<Keyframe>& keyframes() const { return m_keyframes; }
  TagEdgeBuilder& tagEdges() { return m_tag_edges; }  // the moved-tag gate restarts a moved tag's edges
  const ScanHistory& history() const { return m_history; }
  const BackEndStats& stats() const { return m_stats; }

 private:
  bool loopSearchDue() const;
  LoopClosureOptions loopOptionsFor(int current) const;
  std::optional<GraphCorrection> collectLoopSearch(const MapLayout& layout);
  std::optional<GraphCorrection> applyLoopSearch(const LoopClosureResult& found, int current, const MapLayout& layout);
  bool closureNeedsOptimisation(const LoopClosureResult& found) const;
  std::optional<GraphCorrection> optimize(const MapLayout& layout, double rebuild_min_shift_m);
  double staleShift_m() const;
  RebuiltMaps rebuildMaps(const MapLayout& layout);

  BackEndOptions m_options;
  LoopClosureOptions m_loop_options;
  LoopSearchScratch m_loop_scratch;  // buffers reused by every loop search (saves page faults, not results)
  std::unique_ptr<LoopSearchWorker> m_search_worker;  // the second thread (loop_search_lag_keyframes > 0)
  int m_search_keyframe = -1;                          // keyframe index of the search it runs
  PoseGraphOptions m_graph_options;
  TagEdgeBuilder m_tag_edges;  // a return to a known tag → a pose-graph edge (tag_edges.h)
  TagConstraintGate m_tag_gate;

  PoseGraph m_graph;
  std::vector<Keyframe> m_keyframes;
  ScanHistory m_history;
  std::vector<std::optional<Pose2D>> m_scan_odometry;  // per history pose: the raw odometry at that scan
  HistoryPruner m_pruner;
  std::vector<Pose2D> m_drawn_poses;       // per graph node: the pose its scans have in the current map
  int m_pending_closures = 0;              // accepted closures not yet optimised
  int m_last_closure_keyframe = -1000000;  // keyframe index of the newest accepted closure
  BackEndStats m_stats;
};

}  // namespace slamr
