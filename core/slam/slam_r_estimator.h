#pragma once
// SLAM-R: the tinySLAM-shaped estimator. One hypothesis of the pose S, the map M, and (filled by the RFID issue)
// the landmarks R; a keyframe pose graph with loop closures keeps M globally consistent.
// See docs/algorithm.md for how each term of the paper's equations maps to this code.
#include <optional>
#include <utility>
#include <vector>

#include "core/slam/history_pruning.h"
#include "core/slam/input_guard.h"
#include "core/slam/keyframe.h"
#include "core/slam/loop_closure.h"
#include "core/slam/map_update.h"
#include "core/slam/odometry_smoothing.h"
#include "core/slam/occupancy_grid.h"
#include "core/slam/rfid_landmarks.h"
#include "core/slam/pose_graph.h"
#include "core/slam/read_time_motion.h"
#include "core/slam/scan_history.h"
#include "core/slam/scan_matcher.h"
#include "core/slam/estimator_factory.h"
#include "core/types/slam_estimator.h"
#include "core/slam/tag_edges.h"
#include "core/slam/tag_consistency.h"

namespace slamr {

// What the back end has done so far (for logs, tests and tuning).
struct BackEndStats {
  int keyframes = 0;
  int loop_searches = 0;
  int loops_accepted = 0;
  int loops_ambiguous = 0;
  int loops_low_score = 0;
  int optimizations = 0;
  int map_rebuilds = 0;
  int tag_edges = 0;  // returns to a known RFID tag that became pose-graph edges
  int keyframes_pruned = 0;  // keyframes whose scan was dropped as redundant (history_pruning.h)
  int scans_pruned = 0;      // integrated scans dropped with them
};

class SlamREstimator final : public SlamEstimator {
 public:
  explicit SlamREstimator(const SlamOptions& options);

  void addOdometry(const OdometryReading& odometry) override;
  ScanUpdate addScan(const LaserScan& scan) override;
  void addTagRead(const TagRead& read) override;

  Pose2D pose() const override { return m_pose; }
  GridSnapshot mapSnapshot() const override { return m_grid.snapshot(); }
  std::vector<Landmark> landmarks() const override { return m_tags.landmarks(&m_grid); }
  const SlamOptions& options() const override { return m_options; }
  std::vector<std::pair<double, Pose2D>> trajectory() const override;
  void setLogSink(LogSink sink) override { m_guard.setLogSink(std::move(sink)); }
  BadInputStats badInputs() const override { return m_guard.stats(); }

  const OccupancyGrid& grid() const { return m_grid; }
  const PoseGraph& poseGraph() const { return m_graph; }
  const std::vector<Keyframe>& keyframes() const { return m_keyframes; }
  const BackEndStats& backEndStats() const { return m_stats; }
  const ScanHistory& history() const { return m_history; }

  // Adds an external constraint between two keyframe nodes (the RFID re-read hook) and re-optimises.
  void addConstraint(const PoseGraphEdge& edge);
  // Optimises the graph now and, if it moved, rebuilds the map and re-anchors the current pose.
  void optimizeNow();

 private:
  // p(S_t | S_t-1, U_t): the odometry increment since the last scan applied to the last pose.
  Pose2D predict(const Pose2D& odometry_now, double time_s);
  bool movedEnoughToIntegrate(const Pose2D& pose) const;
  void useShortRangeMap();
  void optimizeNow(double rebuild_min_shift_m);
  bool needsKeyframe(const Pose2D& pose) const;
  bool useCoarseMatch() const;
  double weakRatio() const;
  MatchResult matchFrom(const std::vector<Point2f>& hits, const Pose2D& start);
  MatchResult matchScan(const std::vector<Point2f>& hits, const Pose2D& predicted);
  void addKeyframe(double time_s, const ScanPoints& points);
  void searchLoopClosure();
  void pruneHistory();

  SlamOptions m_options;
  InputGuard m_guard;  // validates every measurement at the entry points
  OccupancyGrid m_grid;
  std::optional<OccupancyGrid> m_coarse_grid;  // the search map of coarse-to-fine matching (none when off)
  ScanMatcher m_matcher;
  MapUpdateOptions m_map_update;
  double m_resolution_m;  // the map's cell size (finer for a short-range laser, see useShortRangeMap)
  bool m_short_range_sensor = false;  // decided at the first scan (useShortRangeMap); every range-dependent
                                      // choice reads it: map, search map, weak ratio, second start, smoothing
  ScanPointOptions m_point_options;
  ScanPointOptions m_match_point_options;
  LoopClosureOptions m_loop_options;
  LoopSearchScratch m_loop_scratch;  // buffers reused by every loop search (saves page faults, not results)
  PoseGraphOptions m_graph_options;

  Pose2D m_pose;
  std::optional<Pose2D> m_last_scan_odometry;  // odometry at the previous scan
  std::optional<Pose2D> m_latest_odometry;     // newest ODOM reading, for scans that carry none
  std::optional<Pose2D> m_last_integrated_pose;
  std::optional<Pose2D> m_previous_pose;       // pose at the previous scan, for the travelled path
  std::optional<Pose2D> m_last_step;           // motion between the last two scans (the second search start)
  double m_travel_m = 0.0;
  LandmarkTracker m_tags;  // R: RFID landmarks (rfid_landmarks.h)
  TagEdgeBuilder m_tag_edges;  // a return to a known tag → a pose-graph edge (tag_edges.h)
  MovedTagGate m_moved_tags;   // ... unless the laser says the tag's object moved (tag_consistency.h)
  bool m_last_scan_matched = false;  // the pose is laser-supported (the gate's condition), not odometry alone
  ReadTimeMotion m_read_motion;  // moves a tag read's pose from the last scan to the read's own time
  int m_scans_integrated = 0;
  Pose2D m_grid_centre;  // where the grid was first centred (the first pose); rebuilds start there too

  PoseGraph m_graph;
  std::vector<Keyframe> m_keyframes;
  ScanHistory m_history;
  std::vector<std::optional<Pose2D>> m_scan_odometry;  // per history pose: the raw odometry at that scan
  HistoryPruner m_pruner;
  std::vector<Pose2D> m_drawn_poses;  // per graph node: the pose its scans have in the current map
  int m_pending_closures = 0;         // accepted closures not yet optimised
  int m_last_closure_keyframe = -1000000;  // keyframe index of the newest accepted closure
  BackEndStats m_stats;
};

}  // namespace slamr
