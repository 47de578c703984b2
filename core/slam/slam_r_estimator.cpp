#include "core/slam/slam_r_estimator.h"

namespace slamr {

namespace {

// With the pose graph, a return to a known tag is an edge (tag_edges.h) rather than a Kalman nudge of the pose.
RfidOptions trackerOptionsFrom(const SlamOptions& o) {
  RfidOptions r = rfidOptionsFrom(o.tags);
  r.correct_pose = o.tags.use_tags && !o.back_end.use_loop_closure;
  return r;
}

}  // namespace

SlamREstimator::SlamREstimator(const SlamOptions& options)
    : m_options(options),
      m_front(options.front_end),
      m_back(options.back_end, options.tags),
      m_tags(trackerOptionsFrom(options)) {}

void SlamREstimator::addOdometry(const OdometryReading& odometry) {
  if (m_guard.acceptOdometry(odometry)) m_latest_odometry = odometry.pose;
}

ScanUpdate SlamREstimator::addScan(const LaserScan& scan) {
  ScanUpdate update;
  update.time_s = scan.time_s;
  if (!m_guard.acceptScan(scan)) {
    update.pose = m_front.pose();
    update.rejected = true;
    return update;
  }
  const std::optional<Pose2D> odometry = scan.has_odometry ? std::optional<Pose2D>(scan.odometry_pose)
                                                           : m_latest_odometry;
  const LocalScan placed = m_front.placeScan(scan, odometry, m_guard);
  if (odometry) m_read_motion.addScan(scan.time_s, *odometry);
  update.matched = placed.matched;
  update.match_score = placed.match_score;
  m_tags.addScan(m_front.pose(), placed.points.hits_robot, &m_front.grid());  // tagged objects' outlines, for labels
  keyframeIfNeeded(scan.time_s, placed.points);
  // Every scan is remembered relative to the newest keyframe, so later optimisations carry it along.
  const ScanAnchor anchor = m_back.addScanPose(scan.time_s, m_front.pose(), odometry);
  if (m_front.integrate(placed.points)) {
    m_back.addIntegratedScan(anchor, placed.points);
    update.integrated = true;
  }
  // A loop closure may have moved the pose: report the re-anchored one.
  update.pose = m_front.pose();
  m_last_scan_matched = update.matched;
  return update;
}

// The grid, graph and tags stay; the new run's odometry and read-time motion start afresh. The next keyframe's
// sequential edge joins the two runs through the relocalised pose.
bool SlamREstimator::continueAt(const Pose2D& map_pose) {
  m_front.restartAt(map_pose);
  m_latest_odometry.reset();
  m_read_motion = ReadTimeMotion{};
  m_last_scan_matched = false;
  return true;
}

void SlamREstimator::keyframeIfNeeded(double time_s, const ScanPoints& points) {
  if (!m_back.enabled() || !m_back.needsKeyframe(m_front.pose()) || points.hits_robot.empty()) return;
  follow(m_back.addKeyframe(time_s, m_front.pose(), m_front.travel_m(), points, m_front.layout()));
  m_back.pruneHistory();
}

// The back end optimised: the front end's pose (and maybe maps) and the tags follow the corrected graph.
void SlamREstimator::follow(std::optional<GraphCorrection> correction) {
  if (!correction) return;
  m_front.applyCorrection(std::move(*correction));
  m_tags.followGraph(m_back.graph());
}

void SlamREstimator::addTagRead(const TagRead& read) {
  // A tag is placed even with use_tags off (so it can be labelled); only the pose correction depends on it.
  // The read is placed from the pose at its own time, not the last scan's (read_time_motion.h), and at the
  // field's leading edge when the robot drives (rfid_landmarks.h, readLead).
  const Pose2D since_scan = m_read_motion.sinceLastScan(read.time_s);
  const Pose2D lead = m_tags.readLead(m_read_motion.forwardSpeedAt_mps(read.time_s));
  if (m_moved_tags.relocateIfMoved(read, m_front.pose() * since_scan,
                                   {m_tags, m_back.tagEdges(), m_back.graph(), m_back.keyframes(), m_front.grid(),
                                    m_front.travel_m(), m_last_scan_matched, lead}))
    return;
  const TagObservation seen = m_tags.observe(read, m_front.pose() * since_scan, m_front.travel_m(), lead);
  if (seen.corrected) m_front.setPose(seen.pose * since_scan.inverse());
  if (!m_back.keyframes().empty()) {
    if (seen.first_read) anchorNewTag(read.tag_id);
    const Pose2D tag_world = m_tags.tagPositionFor(m_front.pose() * since_scan, lead);
    follow(m_back.addTagRead(read, tag_world, m_front.travel_m(), m_front.layout()));
  }
  m_tags.keepLabelledCentre(read.tag_id);  // read in place: a later move starts here
}

void SlamREstimator::anchorNewTag(const std::string& tag_id) {
  const PoseGraph& graph = m_back.graph();
  const int node = m_back.keyframes().back().node;
  m_tags.anchorTo(tag_id, node, graph.node(node));
  // The object's outline also from what was seen on the approach (a box's side before the robot reaches it).
  for (const Keyframe& k : m_back.keyframes()) m_tags.addEarlierScan(tag_id, graph.node(k.node), k.hits_robot);
}

std::vector<std::pair<double, Pose2D>> SlamREstimator::trajectory() const {
  // The odometry smoothing was measured on the SICK logs only (see LocalTrajectoryBuilder::matchScan).
  return m_back.trajectory(!m_front.shortRangeSensor());
}

void SlamREstimator::addConstraint(const PoseGraphEdge& edge) { follow(m_back.addConstraint(edge, m_front.layout())); }

void SlamREstimator::optimizeNow() { follow(m_back.optimizeNow(m_front.layout())); }

std::unique_ptr<SlamEstimator> createSlamEstimator(const SlamOptions& options) {
  return std::make_unique<SlamREstimator>(options);
}

}  // namespace slamr
