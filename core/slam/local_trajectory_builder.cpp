#include "core/slam/local_trajectory_builder.h"

#include <cmath>
#include <utility>

namespace slamr {

namespace {

ScanMatchOptions matchOptionsFrom(const FrontEndOptions& o) {
  ScanMatchOptions m;
  m.sigma_xy_m = o.matcher.search_sigma_xy_m;
  m.sigma_heading_rad = o.matcher.search_sigma_heading_rad;
  m.max_failures = o.matcher.search_max_failures;
  m.halve_after = o.matcher.search_halve_after;
  m.max_halvings = o.matcher.search_max_halvings;
  m.refine_iterations = o.matcher.refine_iterations;
  m.refine_first = o.matcher.refine_first;
  return m;
}

MapUpdateOptions mapUpdateFrom(const FrontEndOptions& o) {
  return {o.map.hole_width_m, o.map.hit_quality, o.map.no_return_quality};
}

}  // namespace

LocalTrajectoryBuilder::LocalTrajectoryBuilder(const FrontEndOptions& options)
    : m_options(options),
      m_grid(options.map.resolution_m, options.map.initial_size_m, 0.0, 0.0),
      m_matcher(matchOptionsFrom(options), options.matcher.seed),
      m_map_update(mapUpdateFrom(options)),
      m_resolution_m(options.map.resolution_m) {
  m_point_options.max_range_m = options.map.max_range_m;
  m_point_options.no_return_clip_m = options.map.no_return_clip_m;
  m_match_point_options = m_point_options;
  m_match_point_options.min_point_spacing_m = options.matcher.match_point_spacing_m;
}

// The map frame starts as the odometry frame; the grid is centred on the start, as logs whose odometry starts
// hundreds of metres from (0, 0) would otherwise allocate the whole empty span in between.
void LocalTrajectoryBuilder::startMaps(const LaserScan& scan, const std::optional<Pose2D>& odometry) {
  if (odometry) m_pose = *odometry;
  m_grid_centre = {m_pose.x_m, m_pose.y_m, 0.0};
  if (scan.range_max_m > 0.0f && scan.range_max_m <= m_options.match_weak_max_range_m) useShortRangeMap();
  m_grid = OccupancyGrid(m_resolution_m, m_options.map.initial_size_m, m_pose.x_m, m_pose.y_m);
  if (useCoarseMatch()) {
    m_coarse_grid =
        OccupancyGrid(m_options.map.coarse_match_resolution_m, m_options.map.initial_size_m, m_pose.x_m, m_pose.y_m);
  }
}

Pose2D LocalTrajectoryBuilder::predict(const Pose2D& odometry_now, double time_s, InputGuard& guard) const {
  if (!m_last_scan_odometry) return m_pose;
  Pose2D delta = relativePose(*m_last_scan_odometry, odometry_now);
  // A jump no robot can make between two scans is a broken odometry source, not motion: the pose stays and
  // the caller re-anchors odometry at the new reading.
  if (!(delta.translationNorm_m() <= m_options.max_odometry_jump_m)) {
    guard.noteOdometryJump(delta.translationNorm_m(), m_options.max_odometry_jump_m, time_s);
    delta = Pose2D{};
  }
  return m_pose * delta;
}

// In a small room seen by a short-range laser, 5 cm cells and a 0.5 m valley blur the objects the matcher relies
// on, and the blur biases it (the lap comes out short and turned, worse than odometry): see docs/algorithm.md.
void LocalTrajectoryBuilder::useShortRangeMap() {
  m_short_range_sensor = true;
  if (m_options.map.short_range_resolution_m > 0.0) m_resolution_m = m_options.map.short_range_resolution_m;
  if (m_options.map.short_range_hole_width_m > 0.0) m_map_update.hole_width_m = m_options.map.short_range_hole_width_m;
}

// The short-range map has its own fine cells and narrow hole (useShortRangeMap): no coarse search map there.
// A "coarse" map no coarser than the map itself would only cost time (and a tiny cell size memory): off.
bool LocalTrajectoryBuilder::useCoarseMatch() const {
  return m_options.map.coarse_match_resolution_m > m_resolution_m && !m_short_range_sensor;
}

// A short-range sensor leaves a corridor's axis to a few nearby features. A long-range one sees the corridor's
// ends, so its weak axis usually carries real information (fr079 needs it: its odometry is poor); only a nearly
// flat axis keeps odometry there (Intel's short, open-ended corridors, where the match stalls).
double LocalTrajectoryBuilder::weakRatio() const {
  return m_short_range_sensor ? m_options.match_weak_ratio : m_options.long_range_match_weak_ratio;
}

// Moved as far as the matched pose says, or as the odometry says. Against a map of one or two scans the match
// is biased back towards where they were taken (a few centimetres a scan, the hole's slope); by the matched pose
// alone the robot then never gets far enough from them to add a scan, and the bias holds it there while it
// drives on (0.36 m in 1.5 s where a reversed replay leaves a standing stop: gen_lshape_19, docs/algorithm.md).
constexpr double kStuckTravelFactor = 1.5;  // of min_travel_m: chosen on the generated tuning split (BENCHMARKS §10)

bool LocalTrajectoryBuilder::movedEnoughToIntegrate(const Pose2D& pose) const {
  if (!m_last_integrated_pose) return true;
  const auto enough = [&](const Pose2D& d) {
    return d.translationNorm_m() >= m_options.min_travel_m || std::abs(d.heading_rad) >= m_options.min_rotation_rad;
  };
  if (enough(relativePose(*m_last_integrated_pose, pose))) return true;
  // Short-range sensors only, as the weak ratio: on the SICK logs a long stall is the corridor, and a scan added
  // there moves Intel and fr079 (0.0191 → 0.0194 m, 0.0335 → 0.0339 m).
  if (!m_short_range_sensor || !m_scan_odometry || !m_last_integrated_odometry) return false;
  const Pose2D by_odometry = relativePose(*m_last_integrated_odometry, *m_scan_odometry);
  const double odometry_m = by_odometry.translationNorm_m();
  return odometry_m >= kStuckTravelFactor * m_options.min_travel_m && odometry_m <= m_options.max_odometry_jump_m;
}

LocalScan LocalTrajectoryBuilder::placeScan(const LaserScan& scan, const std::optional<Pose2D>& odometry,
                                            InputGuard& guard) {
  if (!m_last_scan_odometry && m_scans_integrated == 0) startMaps(scan, odometry);
  const Pose2D predicted = odometry ? predict(*odometry, scan.time_s, guard) : m_pose;
  if (odometry) m_last_scan_odometry = odometry;
  m_scan_odometry = odometry;

  LocalScan placed;
  placed.points = makeScanPoints(scan, m_point_options);
  if (placed.points.rays.empty()) guard.noteEmptyScan(scan.time_s);
  m_pose = predicted;
  if (m_options.matcher.match_point_spacing_m > 0.0) {
    matchInto(placed, makeScanPoints(scan, m_match_point_options), predicted);
  } else {
    matchInto(placed, placed.points, predicted);
  }
  advance(placed.points);
  return placed;
}

void LocalTrajectoryBuilder::matchInto(LocalScan& placed, const ScanPoints& match_points, const Pose2D& predicted) {
  if (m_scans_integrated == 0 || static_cast<int>(match_points.hits_robot.size()) < m_options.min_match_points) {
    return;
  }
  const MatchResult match = matchScan(match_points.hits_robot, predicted);
  // No robot moves that far off its odometry between two scans: such a "match" is the search wandering into
  // a wrong basin (typically when the scan sees mostly unmapped space), so odometry is kept instead.
  const Pose2D correction = relativePose(predicted, match.pose);
  if (correction.translationNorm_m() > m_options.max_match_correction_m ||
      std::abs(correction.heading_rad) > m_options.max_match_correction_rad ||
      match.distance > m_options.max_match_distance) {
    return;
  }
  m_pose = match.pose;
  const double weak_ratio = weakRatio();
  if (weak_ratio > 0.0) {
    const Eigen::Matrix3d curvature = scanCurvature(m_grid, match_points.hits_robot, match.pose);
    m_pose = keepPredictionAlongWeakDirections(predicted, match.pose, curvature, weak_ratio);
  }
  placed.matched = true;
  placed.match_score = match.distance;
}

// The travelled path and the last step, from the pose the scan was placed at.
void LocalTrajectoryBuilder::restartAt(const Pose2D& pose) {
  m_pose = pose;
  m_last_scan_odometry.reset();
  m_previous_pose.reset();
  m_last_step.reset();
}

void LocalTrajectoryBuilder::advance(const ScanPoints& points) {
  // A scan with no valid beam says nothing about the motion: the second search start keeps the last real step.
  if (m_previous_pose && !points.rays.empty()) m_last_step = relativePose(*m_previous_pose, m_pose);
  if (m_previous_pose) m_travel_m += relativePose(*m_previous_pose, m_pose).translationNorm_m();
  m_previous_pose = m_pose;
}

MatchResult LocalTrajectoryBuilder::matchFrom(const std::vector<Point2f>& hits, const Pose2D& start) {
  return m_coarse_grid ? m_matcher.matchCoarseToFine(*m_coarse_grid, m_grid, hits, start)
                       : m_matcher.match(m_grid, hits, start);
}

// The random search starts at the odometry prediction and mostly stays within a few centimetres of it. When the
// odometry step is wrong (fr079 logs a stretch of backward driving as forward) or the map is flat along the
// motion (a stall in Intel's corridors), the last scan's motion repeated is the better guess: the search also
// starts there, and the better fit of the two wins. Long-range lasers only, as the trajectory smoothing: both were
// measured on the SICK logs, and on the paper's rooms (URG) they moved Table 2 both ways (docs/algorithm.md).
MatchResult LocalTrajectoryBuilder::matchScan(const std::vector<Point2f>& hits, const Pose2D& predicted) {
  MatchResult best = matchFrom(hits, predicted);
  if (!m_options.matcher.search_from_last_motion || !m_last_step || m_short_range_sensor) return best;
  MatchResult other = matchFrom(hits, m_pose * *m_last_step);
  other.evaluations += best.evaluations;
  if (other.distance < best.distance) return other;
  best.evaluations = other.evaluations;
  return best;
}

bool LocalTrajectoryBuilder::integrate(const ScanPoints& points) {
  if (points.rays.empty() || !movedEnoughToIntegrate(m_pose)) return false;
  integrateScan(m_grid, m_pose, points, m_map_update);
  if (m_coarse_grid) integrateScan(*m_coarse_grid, m_pose, points, m_map_update);
  m_last_integrated_pose = m_pose;
  m_last_integrated_odometry = m_scan_odometry;
  ++m_scans_integrated;
  return true;
}

void LocalTrajectoryBuilder::applyCorrection(GraphCorrection correction) {
  const Pose2D& shift = correction.newest_keyframe_shift;
  m_pose = shift * m_pose;
  if (m_last_integrated_pose) m_last_integrated_pose = shift * *m_last_integrated_pose;
  m_previous_pose = m_pose;
  if (!correction.maps) return;
  m_grid = std::move(correction.maps->grid);
  if (m_coarse_grid && correction.maps->coarse_grid) m_coarse_grid = std::move(correction.maps->coarse_grid);
}

MapLayout LocalTrajectoryBuilder::layout() const {
  MapLayout layout;
  layout.resolution_m = m_resolution_m;
  layout.coarse_resolution_m = m_coarse_grid ? m_options.map.coarse_match_resolution_m : 0.0;
  layout.initial_size_m = m_options.map.initial_size_m;
  layout.centre_x_m = m_grid_centre.x_m;
  layout.centre_y_m = m_grid_centre.y_m;
  layout.update = m_map_update;
  return layout;
}

}  // namespace slamr
