#include "core/slam/slam_r_estimator.h"

#include <algorithm>
#include <cmath>

namespace slamr {

namespace {

ScanMatchOptions matchOptionsFrom(const SlamOptions& o) {
  ScanMatchOptions m;
  m.sigma_xy_m = o.search_sigma_xy_m;
  m.sigma_heading_rad = o.search_sigma_heading_rad;
  m.max_failures = o.search_max_failures;
  m.halve_after = o.search_halve_after;
  m.max_halvings = o.search_max_halvings;
  m.refine_iterations = o.refine_iterations;
  m.refine_first = o.refine_first;
  return m;
}

MapUpdateOptions mapUpdateFrom(const SlamOptions& o) {
  return {o.hole_width_m, o.hit_quality, o.no_return_quality};
}

LoopClosureOptions loopOptionsFrom(const SlamOptions& o) {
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

HistoryPruningOptions pruningOptionsFrom(const SlamOptions& o, const LoopClosureOptions& loop) {
  HistoryPruningOptions p;
  p.enabled = o.prune_history;
  p.radius_m = o.prune_radius_m;
  p.heading_rad = o.prune_heading_rad;
  p.max_covering = o.prune_max_covering;
  p.min_travel_gap_m = o.prune_min_travel_gap_m;
  p.settle_travel_m = loop.query_travel_m;  // the loop query still reads the keyframes this far back
  return p;
}

PoseGraphOptions graphOptionsFrom(const SlamOptions& o) {
  PoseGraphOptions g;
  g.max_iterations = o.optimize_iterations;
  g.kernel_width = o.robust_kernel_width;
  g.robust_sequential = o.robust_sequential_edges;
  return g;
}

// With the pose graph, a return to a known tag is an edge (tag_edges.h) rather than a Kalman nudge of the pose.
RfidOptions trackerOptionsFrom(const SlamOptions& o) {
  RfidOptions r = rfidOptionsFrom(o);
  r.correct_pose = o.use_tags && !o.use_loop_closure;
  return r;
}

TagEdgeOptions tagEdgeOptionsFrom(const SlamOptions& o) {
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

SlamREstimator::SlamREstimator(const SlamOptions& options)
    : m_options(options),
      m_grid(options.resolution_m, options.initial_size_m, 0.0, 0.0),
      m_matcher(matchOptionsFrom(options), options.seed),
      m_map_update(mapUpdateFrom(options)),
      m_resolution_m(options.resolution_m),
      m_loop_options(loopOptionsFrom(options)),
      m_graph_options(graphOptionsFrom(options)),
      m_tags(trackerOptionsFrom(options)),
      m_tag_edges(tagEdgeOptionsFrom(options)),
      m_pruner(pruningOptionsFrom(options, m_loop_options)) {
  m_point_options.max_range_m = options.max_range_m;
  m_point_options.no_return_clip_m = options.no_return_clip_m;
  m_match_point_options = m_point_options;
  m_match_point_options.min_point_spacing_m = options.match_point_spacing_m;
}

void SlamREstimator::addOdometry(const OdometryReading& odometry) {
  if (m_guard.acceptOdometry(odometry)) m_latest_odometry = odometry.pose;
}

void SlamREstimator::addTagRead(const TagRead& read) {
  // A tag is placed even with use_tags off (so it can be labelled); only the pose correction depends on it.
  // The read is placed from the pose at its own time, not the last scan's (read_time_motion.h).
  const Pose2D since_scan = m_read_motion.sinceLastScan(read.time_s);
  if (m_moved_tags.relocateIfMoved(read, m_pose * since_scan,
                                   {m_tags, m_tag_edges, m_graph, m_keyframes, m_grid, m_travel_m,
                                    m_last_scan_matched}))
    return;
  const TagObservation seen = m_tags.observe(read, m_pose * since_scan, m_travel_m);
  if (seen.corrected) m_pose = seen.pose * since_scan.inverse();
  if (m_keyframes.empty()) return;
  const int node = m_keyframes.back().node;
  if (seen.first_read) {
    m_tags.anchorTo(read.tag_id, node, m_graph.node(node));
    // The object's outline also from what was seen on the approach (a box's side before the robot reaches it).
    for (const Keyframe& k : m_keyframes) m_tags.addEarlierScan(read.tag_id, m_graph.node(k.node), k.hits_robot);
  }
  const auto edge = m_tag_edges.observe(read, m_graph, node, m_tags.tagPositionFor(m_pose * since_scan), m_travel_m);
  if (edge && m_options.use_tags) {
    ++m_stats.tag_edges;
    m_graph.addEdge(*edge);
    // A tag return is rare and its correction is small (centimetres): below rebuild_min_shift_m the map would keep
    // the old poses and the next matches would drag the robot back onto them, so the map is always redrawn.
    optimizeNow(kTagRebuildMinShift_m);
  }
}

Pose2D SlamREstimator::predict(const Pose2D& odometry_now, double time_s) {
  if (!m_last_scan_odometry) return m_pose;
  Pose2D delta = relativePose(*m_last_scan_odometry, odometry_now);
  // A jump no robot can make between two scans is a broken odometry source, not motion: the pose stays and
  // the caller re-anchors odometry at the new reading.
  if (!(delta.translationNorm_m() <= m_options.max_odometry_jump_m)) {
    m_guard.noteOdometryJump(delta.translationNorm_m(), m_options.max_odometry_jump_m, time_s);
    delta = Pose2D{};
  }
  return m_pose * delta;
}

// In a small room seen by a short-range laser, 5 cm cells and a 0.5 m valley blur the objects the matcher relies
// on, and the blur biases it (the lap comes out short and turned, worse than odometry): see docs/algorithm.md.
void SlamREstimator::useShortRangeMap() {
  m_short_range_sensor = true;
  if (m_options.short_range_resolution_m > 0.0) m_resolution_m = m_options.short_range_resolution_m;
  if (m_options.short_range_hole_width_m > 0.0) m_map_update.hole_width_m = m_options.short_range_hole_width_m;
}

// The short-range map has its own fine cells and narrow hole (useShortRangeMap): no coarse search map there.
// A "coarse" map no coarser than the map itself would only cost time (and a tiny cell size memory): off.
bool SlamREstimator::useCoarseMatch() const {
  return m_options.coarse_match_resolution_m > m_resolution_m && !m_short_range_sensor;
}

// A short-range sensor leaves a corridor's axis to a few nearby features. A long-range one sees the corridor's
// ends, so its weak axis usually carries real information (fr079 needs it: its odometry is poor); only a nearly
// flat axis keeps odometry there (Intel's short, open-ended corridors, where the match stalls).
double SlamREstimator::weakRatio() const {
  return m_short_range_sensor ? m_options.match_weak_ratio : m_options.long_range_match_weak_ratio;
}

bool SlamREstimator::movedEnoughToIntegrate(const Pose2D& pose) const {
  if (!m_last_integrated_pose) return true;
  const Pose2D d = relativePose(*m_last_integrated_pose, pose);
  return d.translationNorm_m() >= m_options.min_travel_m ||
         std::abs(d.heading_rad) >= m_options.min_rotation_rad;
}

ScanUpdate SlamREstimator::addScan(const LaserScan& scan) {
  if (!m_guard.acceptScan(scan)) {
    ScanUpdate rejected;
    rejected.time_s = scan.time_s;
    rejected.pose = m_pose;
    rejected.rejected = true;
    return rejected;
  }
  const std::optional<Pose2D> odometry = scan.has_odometry ? std::optional<Pose2D>(scan.odometry_pose)
                                                           : m_latest_odometry;
  const bool first = !m_last_scan_odometry && m_scans_integrated == 0;
  if (first && odometry) m_pose = *odometry;  // the map frame starts as the odometry frame
  if (first) {
    // Centre the grid on the start: logs whose odometry starts hundreds of metres from (0, 0) would
    // otherwise allocate the whole empty span in between.
    m_grid_centre = {m_pose.x_m, m_pose.y_m, 0.0};
    if (scan.range_max_m > 0.0f && scan.range_max_m <= m_options.match_weak_max_range_m) useShortRangeMap();
    m_grid = OccupancyGrid(m_resolution_m, m_options.initial_size_m, m_pose.x_m, m_pose.y_m);
    if (useCoarseMatch()) {
      m_coarse_grid = OccupancyGrid(m_options.coarse_match_resolution_m, m_options.initial_size_m, m_pose.x_m,
                                    m_pose.y_m);
    }
  }
  const Pose2D predicted = odometry ? predict(*odometry, scan.time_s) : m_pose;
  if (odometry) m_last_scan_odometry = odometry;
  if (odometry) m_read_motion.addScan(scan.time_s, *odometry);

  ScanUpdate update;
  update.time_s = scan.time_s;
  const ScanPoints points = makeScanPoints(scan, m_point_options);
  if (points.rays.empty()) m_guard.noteEmptyScan(scan.time_s);
  const ScanPoints match_points =
      m_options.match_point_spacing_m > 0.0 ? makeScanPoints(scan, m_match_point_options) : points;
  m_pose = predicted;
  if (m_scans_integrated > 0 && static_cast<int>(match_points.hits_robot.size()) >= m_options.min_match_points) {
    const MatchResult match = matchScan(match_points.hits_robot, predicted);
    // No robot moves that far off its odometry between two scans: such a "match" is the search wandering into
    // a wrong basin (typically when the scan sees mostly unmapped space), so odometry is kept instead.
    const Pose2D correction = relativePose(predicted, match.pose);
    if (correction.translationNorm_m() <= m_options.max_match_correction_m &&
        std::abs(correction.heading_rad) <= m_options.max_match_correction_rad &&
        match.distance <= m_options.max_match_distance) {
      m_pose = match.pose;
      const double weak_ratio = weakRatio();
      if (weak_ratio > 0.0) {
        const Eigen::Matrix3d curvature = scanCurvature(m_grid, match_points.hits_robot, match.pose);
        m_pose = keepPredictionAlongWeakDirections(predicted, match.pose, curvature, weak_ratio);
      }
      update.matched = true;
      update.match_score = match.distance;
    }
  }
  // A scan with no valid beam says nothing about the motion: the second search start keeps the last real step.
  if (m_previous_pose && !points.rays.empty()) m_last_step = relativePose(*m_previous_pose, m_pose);
  if (m_previous_pose) m_travel_m += relativePose(*m_previous_pose, m_pose).translationNorm_m();
  m_previous_pose = m_pose;
  m_tags.addScan(m_pose, points.hits_robot);  // outlines of tagged objects, for label placement
  if (m_options.use_loop_closure && needsKeyframe(m_pose) && !points.hits_robot.empty()) {
    addKeyframe(scan.time_s, points);
  }
  // Every scan is remembered relative to the newest keyframe, so later optimisations carry it along.
  const int anchor = m_keyframes.empty() ? -1 : m_keyframes.back().node;
  const Pose2D relative = anchor < 0 ? m_pose : relativePose(m_graph.node(anchor), m_pose);
  m_history.addPose(scan.time_s, anchor, relative);
  m_scan_odometry.push_back(odometry);
  if (!points.rays.empty() && movedEnoughToIntegrate(m_pose)) {
    integrateScan(m_grid, m_pose, points, m_map_update);
    if (m_coarse_grid) integrateScan(*m_coarse_grid, m_pose, points, m_map_update);
    if (m_options.use_loop_closure) m_history.addIntegrated(anchor, relative, points);
    m_last_integrated_pose = m_pose;
    ++m_scans_integrated;
    update.integrated = true;
  }
  // A loop closure may have moved the pose: report the re-anchored one.
  update.pose = m_pose;
  m_last_scan_matched = update.matched;
  return update;
}

MatchResult SlamREstimator::matchFrom(const std::vector<Point2f>& hits, const Pose2D& start) {
  return m_coarse_grid ? m_matcher.matchCoarseToFine(*m_coarse_grid, m_grid, hits, start)
                       : m_matcher.match(m_grid, hits, start);
}

// The random search starts at the odometry prediction and mostly stays within a few centimetres of it. When the
// odometry step is wrong (fr079 logs a stretch of backward driving as forward) or the map is flat along the
// motion (a stall in Intel's corridors), the last scan's motion repeated is the better guess: the search also
// starts there, and the better fit of the two wins. Long-range lasers only, as the trajectory smoothing: both were
// measured on the SICK logs, and on the paper's rooms (URG) they moved Table 2 both ways (docs/algorithm.md).
MatchResult SlamREstimator::matchScan(const std::vector<Point2f>& hits, const Pose2D& predicted) {
  MatchResult best = matchFrom(hits, predicted);
  if (!m_options.search_from_last_motion || !m_last_step || m_short_range_sensor) return best;
  MatchResult other = matchFrom(hits, m_pose * *m_last_step);
  other.evaluations += best.evaluations;
  if (other.distance < best.distance) return other;
  best.evaluations = other.evaluations;
  return best;
}

bool SlamREstimator::needsKeyframe(const Pose2D& pose) const {
  if (m_keyframes.empty()) return true;
  const Pose2D d = relativePose(m_graph.node(m_keyframes.back().node), pose);
  return d.translationNorm_m() >= m_options.keyframe_travel_m ||
         std::abs(d.heading_rad) >= m_options.keyframe_rotation_rad;
}

void SlamREstimator::addKeyframe(double time_s, const ScanPoints& points) {
  const int node = m_graph.addNode(m_pose);
  m_drawn_poses.push_back(m_pose);
  if (!m_keyframes.empty()) {
    PoseGraphEdge edge;
    edge.from = m_keyframes.back().node;
    edge.to = node;
    edge.measurement = relativePose(m_graph.node(edge.from), m_pose);
    edge.information = diagonalInformation(m_options.sequential_sigma_xy_m, m_options.sequential_sigma_heading_rad);
    edge.kind = EdgeKind::kSequential;
    m_graph.addEdge(edge);
  }
  m_keyframes.push_back({time_s, node, m_travel_m, points.hits_robot});
  ++m_stats.keyframes;
  if (m_options.loop_search_every > 0 && static_cast<int>(m_keyframes.size()) % m_options.loop_search_every == 0) {
    searchLoopClosure();
  }
  pruneHistory();
}

void SlamREstimator::pruneHistory() {
  for (const int k : m_pruner.update(m_keyframes, m_graph)) {
    Keyframe& kf = m_keyframes[static_cast<std::size_t>(k)];
    std::vector<Point2f>().swap(kf.hits_robot);  // releases the storage (clear() and `= {}` keep the capacity)
    m_stats.scans_pruned += static_cast<int>(m_history.dropIntegrated(kf.node));
    ++m_stats.keyframes_pruned;
  }
}

void SlamREstimator::searchLoopClosure() {
  const int current = static_cast<int>(m_keyframes.size()) - 1;
  LoopClosureOptions options = m_loop_options;
  if (current - m_last_closure_keyframe <= m_options.loop_recent_keyframes) {
    options.search.window_xy_m = m_options.loop_recent_window_xy_m;
    options.search.window_heading_rad = m_options.loop_recent_window_heading_rad;
  }
  const LoopClosureResult found = findLoopClosure(m_keyframes, m_graph, current, options, &m_loop_scratch);
  if (found.verdict == LoopVerdict::kNoCandidates) return;
  ++m_stats.loop_searches;
  if (found.verdict == LoopVerdict::kAmbiguous) ++m_stats.loops_ambiguous;
  if (found.verdict == LoopVerdict::kLowScore) ++m_stats.loops_low_score;
  if (found.verdict != LoopVerdict::kAccepted) return;
  ++m_stats.loops_accepted;
  m_last_closure_keyframe = current;
  m_graph.addEdge(found.edge);
  ++m_pending_closures;
  // A closure that agrees with the estimate changes little: batch those, optimise at once for the others.
  const Pose2D disagreement = relativePose(m_graph.node(found.edge.to), found.matched_pose);
  if (disagreement.translationNorm_m() >= m_options.optimize_min_correction_m ||
      std::abs(disagreement.heading_rad) >= m_options.optimize_min_correction_rad ||
      m_pending_closures >= m_options.optimize_max_pending) {
    optimizeNow();
  }
}

std::vector<std::pair<double, Pose2D>> SlamREstimator::trajectory() const {
  std::vector<std::pair<double, Pose2D>> poses = m_history.trajectory(m_graph);
  if (m_short_range_sensor) return poses;  // measured on the SICK logs only (see matchScan)
  OdometrySmoothingOptions smoothing;
  smoothing.weight = m_options.odometry_smoothing_weight;
  smoothing.robust_width_m = m_options.odometry_smoothing_width_m;
  smoothPositionsWithOdometry(poses, m_scan_odometry, smoothing);
  return poses;
}

void SlamREstimator::addConstraint(const PoseGraphEdge& edge) {
  if (edge.from < 0 || edge.to < 0 || edge.from >= m_graph.nodeCount() || edge.to >= m_graph.nodeCount()) return;
  m_graph.addEdge(edge);
  optimizeNow();
}

void SlamREstimator::optimizeNow() { optimizeNow(m_options.rebuild_min_shift_m); }

void SlamREstimator::optimizeNow(double rebuild_min_shift_m) {
  if (m_keyframes.empty()) return;
  const int last = m_keyframes.back().node;
  const Pose2D last_before = m_graph.node(last);
  m_graph.optimize(m_graph_options);
  m_pending_closures = 0;
  ++m_stats.optimizations;
  // Re-anchor the filter's state on the corrected newest keyframe.
  const Pose2D correction = m_graph.node(last) * last_before.inverse();
  m_pose = correction * m_pose;
  if (m_last_integrated_pose) m_last_integrated_pose = correction * *m_last_integrated_pose;
  m_previous_pose = m_pose;
  m_tags.followGraph(m_graph);
  // The map is stale by the largest move of any keyframe since its scans were drawn.
  double stale_m = 0.0;
  for (int k = 0; k < m_graph.nodeCount(); ++k) {
    const Pose2D& drawn = m_drawn_poses[static_cast<std::size_t>(k)];
    stale_m = std::max(stale_m, std::hypot(drawn.x_m - m_graph.node(k).x_m, drawn.y_m - m_graph.node(k).y_m));
  }
  if (stale_m >= rebuild_min_shift_m) {
    m_grid = m_history.rebuild(m_graph, m_resolution_m, m_options.initial_size_m, m_grid_centre.x_m,
                               m_grid_centre.y_m, m_map_update);
    if (m_coarse_grid) {
      m_coarse_grid = m_history.rebuild(m_graph, m_options.coarse_match_resolution_m, m_options.initial_size_m,
                                        m_grid_centre.x_m, m_grid_centre.y_m, m_map_update);
    }
    for (int k = 0; k < m_graph.nodeCount(); ++k) m_drawn_poses[static_cast<std::size_t>(k)] = m_graph.node(k);
    ++m_stats.map_rebuilds;
  }
}

std::unique_ptr<SlamEstimator> createSlamEstimator(const SlamOptions& options) {
  return std::make_unique<SlamREstimator>(options);
}

}  // namespace slamr
