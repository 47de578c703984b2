#include "core/slam/pose_graph_back_end.h"

#include <algorithm>
#include <cmath>

#include "core/slam/odometry_smoothing.h"

namespace slamr {

namespace {

LoopClosureOptions loopOptionsFrom(const LoopSearchOptions& o) {
  LoopClosureOptions l;
  l.search_radius_m = o.loop_search_radius_m;
  l.min_travel_gap_m = o.loop_min_travel_gap_m;
  l.max_point_range_m = o.loop_max_range_m;
  l.search.window_xy_m = o.loop_window_xy_m;
  l.search.window_heading_rad = o.loop_window_heading_rad;
  l.search.min_score = o.loop_min_score;
  l.rival_ratio = o.loop_rival_ratio;
  l.sigma_xy_m = o.loop_sigma_xy_m;
  l.sigma_heading_rad = o.loop_sigma_heading_rad;
  return l;
}

HistoryPruningOptions pruningOptionsFrom(const PruningOptions& o, const LoopClosureOptions& loop) {
  HistoryPruningOptions p;
  p.enabled = o.prune_history;
  p.radius_m = o.prune_radius_m;
  p.heading_rad = o.prune_heading_rad;
  p.max_covering = o.prune_max_covering;
  p.min_travel_gap_m = o.prune_min_travel_gap_m;
  p.settle_travel_m = loop.query_travel_m;  // the loop query still reads the keyframes this far back
  return p;
}

PoseGraphOptions graphOptionsFrom(const BackEndOptions& o) {
  PoseGraphOptions g;
  g.max_iterations = o.optimize_iterations;
  g.kernel_width = o.robust_kernel_width;
  g.robust_sequential = o.robust_sequential_edges;
  return g;
}

TagEdgeOptions tagEdgeOptionsFrom(const TagOptions& o) {
  TagEdgeOptions t;
  t.read_sigma_m = o.rfid_read_sigma_m;
  return t;
}

constexpr double kTagRebuildMinShift_m = 0.005;  // a tag edge redraws the map once any keyframe moved this much

Eigen::Matrix3d diagonalInformation(double sigma_xy_m, double sigma_heading_rad) {
  const double ixy = 1.0 / (sigma_xy_m * sigma_xy_m);
  return Eigen::Vector3d(ixy, ixy, 1.0 / (sigma_heading_rad * sigma_heading_rad)).asDiagonal();
}

}  // namespace

PoseGraphBackEnd::PoseGraphBackEnd(const BackEndOptions& options, const TagOptions& tags)
    : m_options(options),
      m_loop_options(loopOptionsFrom(options.loop_search)),
      m_graph_options(graphOptionsFrom(options)),
      m_tag_edges(tagEdgeOptionsFrom(tags)),
      m_tag_gate(tags.use_tags),
      m_pruner(pruningOptionsFrom(options.pruning, m_loop_options)) {}

bool PoseGraphBackEnd::needsKeyframe(const Pose2D& pose) const {
  if (m_keyframes.empty()) return true;
  const Pose2D d = relativePose(m_graph.node(m_keyframes.back().node), pose);
  return d.translationNorm_m() >= m_options.keyframe_travel_m ||
         std::abs(d.heading_rad) >= m_options.keyframe_rotation_rad;
}

std::optional<GraphCorrection> PoseGraphBackEnd::addKeyframe(double time_s, const Pose2D& pose, double travel_m,
                                                             const ScanPoints& points, const MapLayout& layout) {
  const int node = m_graph.addNode(pose);
  m_drawn_poses.push_back(pose);
  if (!m_keyframes.empty()) {
    PoseGraphEdge edge;
    edge.from = m_keyframes.back().node;
    edge.to = node;
    edge.measurement = relativePose(m_graph.node(edge.from), pose);
    edge.information = diagonalInformation(m_options.sequential_sigma_xy_m, m_options.sequential_sigma_heading_rad);
    edge.kind = EdgeKind::kSequential;
    m_graph.addEdge(edge);
  }
  m_keyframes.push_back({time_s, node, travel_m, points.hits_robot, points.laser_offset});
  ++m_stats.keyframes;
  const int current = static_cast<int>(m_keyframes.size()) - 1;
  std::optional<GraphCorrection> correction;
  const bool searching = m_search_worker && m_search_worker->busy();
  if (searching && current >= m_search_keyframe + m_options.loop_search_lag_keyframes) {
    correction = collectLoopSearch(layout);
  }
  if (!loopSearchDue()) return correction;
  if (m_options.loop_search_lag_keyframes <= 0) {
    return applyLoopSearch(findLoopClosure(m_keyframes, m_graph, current, loopOptionsFor(current), &m_loop_scratch),
                           current, layout);
  }
  // A lag longer than the search period: the previous search is applied here, before the next one starts.
  if (m_search_worker && m_search_worker->busy()) correction = collectLoopSearch(layout);
  if (!m_search_worker) m_search_worker = std::make_unique<LoopSearchWorker>();
  const LoopClosureOptions options = loopOptionsFor(current);
  m_search_worker->start(prepareLoopSearch(m_keyframes, m_graph, current, options), options);
  m_search_keyframe = current;
  return correction;
}

bool PoseGraphBackEnd::loopSearchDue() const {
  return m_options.loop_search.loop_search_every > 0 &&
         static_cast<int>(m_keyframes.size()) % m_options.loop_search.loop_search_every == 0;
}

void PoseGraphBackEnd::pruneHistory() {
  for (const int k : m_pruner.update(m_keyframes, m_graph)) {
    Keyframe& kf = m_keyframes[static_cast<std::size_t>(k)];
    std::vector<Point2f>().swap(kf.hits_robot);  // releases the storage (clear() and `= {}` keep the capacity)
    m_stats.scans_pruned += static_cast<int>(m_history.dropIntegrated(kf.node));
    ++m_stats.keyframes_pruned;
  }
}

ScanAnchor PoseGraphBackEnd::addScanPose(double time_s, const Pose2D& pose, const std::optional<Pose2D>& odometry) {
  ScanAnchor anchor;
  anchor.keyframe_node = m_keyframes.empty() ? -1 : m_keyframes.back().node;
  anchor.relative = anchor.keyframe_node < 0 ? pose : relativePose(m_graph.node(anchor.keyframe_node), pose);
  m_history.addPose(time_s, anchor.keyframe_node, anchor.relative);
  m_scan_odometry.push_back(odometry);
  return anchor;
}

void PoseGraphBackEnd::addIntegratedScan(const ScanAnchor& anchor, const ScanPoints& points) {
  if (enabled()) m_history.addIntegrated(anchor.keyframe_node, anchor.relative, points);
}

// Right after a closure the estimate is good: a smaller window is enough.
LoopClosureOptions PoseGraphBackEnd::loopOptionsFor(int current) const {
  LoopClosureOptions options = m_loop_options;
  if (current - m_last_closure_keyframe <= m_options.loop_search.loop_recent_keyframes) {
    options.search.window_xy_m = m_options.loop_search.loop_recent_window_xy_m;
    options.search.window_heading_rad = m_options.loop_search.loop_recent_window_heading_rad;
  }
  return options;
}

std::optional<GraphCorrection> PoseGraphBackEnd::collectLoopSearch(const MapLayout& layout) {
  return applyLoopSearch(m_search_worker->collect(), m_search_keyframe, layout);
}

std::optional<GraphCorrection> PoseGraphBackEnd::applyLoopSearch(const LoopClosureResult& found, int current,
                                                                 const MapLayout& layout) {
  if (found.verdict == LoopVerdict::kNoCandidates) return std::nullopt;
  ++m_stats.loop_searches;
  if (found.verdict == LoopVerdict::kAmbiguous) ++m_stats.loops_ambiguous;
  if (found.verdict == LoopVerdict::kLowScore) ++m_stats.loops_low_score;
  if (found.verdict == LoopVerdict::kSeenThrough) ++m_stats.loops_seen_through;
  if (found.verdict != LoopVerdict::kAccepted) return std::nullopt;
  ++m_stats.loops_accepted;
  m_last_closure_keyframe = current;
  m_graph.addEdge(found.edge);
  ++m_pending_closures;
  if (!closureNeedsOptimisation(found)) return std::nullopt;
  return optimize(layout, m_options.rebuild_min_shift_m);
}

// A closure that agrees with the estimate changes little: batch those, optimise at once for the others.
bool PoseGraphBackEnd::closureNeedsOptimisation(const LoopClosureResult& found) const {
  const Pose2D disagreement = relativePose(m_graph.node(found.edge.to), found.matched_pose);
  return disagreement.translationNorm_m() >= m_options.optimize_min_correction_m ||
         std::abs(disagreement.heading_rad) >= m_options.optimize_min_correction_rad ||
         m_pending_closures >= m_options.optimize_max_pending;
}

std::optional<GraphCorrection> PoseGraphBackEnd::addTagRead(const TagRead& read, const Pose2D& tag_world,
                                                            double travel_m, const MapLayout& layout) {
  if (m_keyframes.empty()) return std::nullopt;
  const auto edge = m_tag_edges.observe(read, m_graph, m_keyframes.back().node, tag_world, travel_m);
  if (!edge || !m_tag_gate.admits(*edge, read)) return std::nullopt;
  ++m_stats.tag_edges;
  m_graph.addEdge(*edge);
  // A tag return is rare and its correction is small (centimetres): below rebuild_min_shift_m the map would keep
  // the old poses and the next matches would drag the robot back onto them, so the map is always redrawn.
  return optimize(layout, kTagRebuildMinShift_m);
}

std::optional<GraphCorrection> PoseGraphBackEnd::addConstraint(const PoseGraphEdge& edge, const MapLayout& layout) {
  if (edge.from < 0 || edge.to < 0 || edge.from >= m_graph.nodeCount() || edge.to >= m_graph.nodeCount()) {
    return std::nullopt;
  }
  m_graph.addEdge(edge);
  return optimizeNow(layout);
}

std::optional<GraphCorrection> PoseGraphBackEnd::optimizeNow(const MapLayout& layout) {
  return optimize(layout, m_options.rebuild_min_shift_m);
}

std::optional<GraphCorrection> PoseGraphBackEnd::optimize(const MapLayout& layout, double rebuild_min_shift_m) {
  if (m_keyframes.empty()) return std::nullopt;
  const int last = m_keyframes.back().node;
  const Pose2D last_before = m_graph.node(last);
  m_graph.optimize(m_graph_options);
  m_pending_closures = 0;
  ++m_stats.optimizations;
  GraphCorrection correction;
  correction.newest_keyframe_shift = m_graph.node(last) * last_before.inverse();
  // The map is stale by the largest move of any keyframe since its scans were drawn.
  if (staleShift_m() >= rebuild_min_shift_m) correction.maps = rebuildMaps(layout);
  return correction;
}

double PoseGraphBackEnd::staleShift_m() const {
  double stale_m = 0.0;
  for (int k = 0; k < m_graph.nodeCount(); ++k) {
    const Pose2D& drawn = m_drawn_poses[static_cast<std::size_t>(k)];
    stale_m = std::max(stale_m, std::hypot(drawn.x_m - m_graph.node(k).x_m, drawn.y_m - m_graph.node(k).y_m));
  }
  return stale_m;
}

RebuiltMaps PoseGraphBackEnd::rebuildMaps(const MapLayout& layout) {
  RebuiltMaps maps{m_history.rebuild(m_graph, layout.resolution_m, layout.initial_size_m, layout.centre_x_m,
                                     layout.centre_y_m, layout.update),
                   std::nullopt};
  if (layout.coarse_resolution_m > 0.0) {
    maps.coarse_grid = m_history.rebuild(m_graph, layout.coarse_resolution_m, layout.initial_size_m, layout.centre_x_m,
                                         layout.centre_y_m, layout.update);
  }
  for (int k = 0; k < m_graph.nodeCount(); ++k) m_drawn_poses[static_cast<std::size_t>(k)] = m_graph.node(k);
  ++m_stats.map_rebuilds;
  return maps;
}

std::vector<std::pair<double, Pose2D>> PoseGraphBackEnd::trajectory(bool smooth_with_odometry) const {
  std::vector<std::pair<double, Pose2D>> poses = m_history.trajectory(m_graph);
  if (!smooth_with_odometry) return poses;
  OdometrySmoothingOptions smoothing;
  smoothing.weight = m_options.odometry_smoothing_weight;
  smoothing.robust_width_m = m_options.odometry_smoothing_width_m;
  smoothPositionsWithOdometry(poses, m_scan_odometry, smoothing);
  return poses;
}

}  // namespace slamr
