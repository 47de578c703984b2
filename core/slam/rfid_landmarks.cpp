#include "core/slam/rfid_landmarks.h"

#include <algorithm>
#include <cmath>

namespace slamr {

RfidOptions rfidOptionsFrom(const TagOptions& o) {
  RfidOptions r;
  r.reader_mount = {o.rfid_mount_x_m, o.rfid_mount_y_m, o.rfid_mount_heading_rad};
  r.mean_read_range_m = o.rfid_mean_read_range_m;
  r.read_range_m = o.rfid_read_range_m;
  r.read_sigma_m = o.rfid_read_sigma_m;
  r.object.max_object_radius_m = o.rfid_max_object_radius_m;
  r.correct_pose = o.use_tags;
  return r;
}

Pose2D LandmarkTracker::tagPositionFor(const Pose2D& robot_pose, const Pose2D& lead) const {
  return robot_pose * lead * (m_options.reader_mount * Pose2D{m_options.mean_read_range_m, 0.0, 0.0});
}

Pose2D LandmarkTracker::readLead(double forward_speed_mps) const {
  if (std::abs(forward_speed_mps) < m_options.still_below_mps) return {};
  const double r = m_options.read_range_m, d = std::min(m_options.mean_read_range_m, r);
  const double lead_m = std::sqrt(r * r - d * d);
  return {forward_speed_mps > 0.0 ? lead_m : -lead_m, 0.0, 0.0};
}

TagObservation LandmarkTracker::observe(const TagRead& read, const Pose2D& robot_pose, double path_length_m,
                                        const Pose2D& lead) {
  TagObservation out;
  out.pose = robot_pose;
  const Pose2D seen = tagPositionFor(robot_pose, lead);
  const auto it = m_index.find(read.tag_id);
  if (it == m_index.end()) {
    Landmark lm;
    lm.tag_id = read.tag_id;
    lm.reads = 1;
    lm.first_seen_s = read.time_s;
    m_index.emplace(read.tag_id, m_tracks.size());
    m_tracks.push_back(newTrack(std::move(lm), robot_pose, path_length_m, lead));
    m_tracks.back().landmark.last_seen_s = read.time_s;
    out.first_read = true;
    return out;
  }
  Track& t = m_tracks[it->second];
  ++t.landmark.reads;
  t.landmark.last_seen_s = read.time_s;
  const Pose2D stored = t.frame * Pose2D{t.landmark.x_m, t.landmark.y_m, 0.0};
  const double dx = stored.x_m - seen.x_m, dy = stored.y_m - seen.y_m;
  out.innovation_m = std::hypot(dx, dy);
  // A tag still in the field tells nothing new; only a return after a journey carries drift to correct.
  if (read.reread || !m_options.correct_pose) return out;
  const double travelled = std::max(0.0, path_length_m - t.path_at_fix_m);
  const double pose_var = std::pow(m_options.drift_per_metre * travelled, 2);
  const double read_var = m_options.read_sigma_m * m_options.read_sigma_m;
  if (pose_var <= 0.0 || out.innovation_m > m_options.max_correction_m) return out;
  const double gain = pose_var / (pose_var + read_var + t.landmark.variance_m2);
  out.pose.x_m += gain * dx;
  out.pose.y_m += gain * dy;
  out.corrected = true;
  // The landmark itself absorbs the rest, weighted the other way (information fusion of the two estimates);
  // the shift is turned back into the frame the landmark is kept in.
  const double lm_gain = t.landmark.variance_m2 / (pose_var + read_var + t.landmark.variance_m2);
  const double c = std::cos(t.frame.heading_rad), s = std::sin(t.frame.heading_rad);
  t.landmark.x_m -= lm_gain * (c * dx + s * dy);
  t.landmark.y_m -= lm_gain * (-s * dx + c * dy);
  t.landmark.variance_m2 *= (1.0 - lm_gain);
  t.path_at_fix_m = path_length_m;
  return out;
}

// A track whose tag is where a read at robot_pose puts it, with an empty outline grid (a hit counter) around it.
LandmarkTracker::Track LandmarkTracker::newTrack(Landmark lm, const Pose2D& robot_pose, double path_length_m,
                                                 const Pose2D& lead) const {
  const Pose2D seen = tagPositionFor(robot_pose, lead);
  // Wide enough for a bounded object around the tag, and for the walls and a long cabinet beside it.
  const double side_m = std::max(4.0 * m_options.object.max_object_radius_m + 2.0 * m_options.object.seed_search_m,
                                 2.0 * m_options.object.wall.window_m);
  lm.x_m = seen.x_m;
  lm.y_m = seen.y_m;
  lm.variance_m2 = m_options.read_sigma_m * m_options.read_sigma_m;
  Track t{std::move(lm),
          path_length_m,
          OccupancyGrid(m_options.hit_grid_resolution_m, side_m, seen.x_m, seen.y_m),
          robot_pose * m_options.reader_mount,
          -1,
          Pose2D{},
          Pose2D{},
          std::nullopt,
          false};
  std::fill_n(&t.hits.at(0, 0), static_cast<std::size_t>(t.hits.width()) * t.hits.height(), 0);
  return t;
}

std::optional<Pose2D> LandmarkTracker::storedTag(const std::string& tag_id) const {
  const auto it = m_index.find(tag_id);
  if (it == m_index.end()) return std::nullopt;
  const Track& t = m_tracks[it->second];
  return t.frame * Pose2D{t.landmark.x_m, t.landmark.y_m, 0.0};
}

std::optional<double> LandmarkTracker::lastSeen_s(const std::string& tag_id) const {
  const auto it = m_index.find(tag_id);
  if (it == m_index.end()) return std::nullopt;
  return m_tracks[it->second].landmark.last_seen_s;
}

void LandmarkTracker::relocate(const TagRead& read, const Pose2D& robot_pose, double path_length_m,
                               const OccupancyGrid* grid, const Pose2D& lead) {
  const auto it = m_index.find(read.tag_id);
  if (it == m_index.end()) return;
  Track& old = m_tracks[it->second];
  // Read again before the robot left it: the label as it stands is this visit's.
  const Pose2D from = old.labelled && !old.following ? old.frame * *old.labelled : placedCentre(old, grid);
  Landmark lm = old.landmark;
  ++lm.reads;
  lm.last_seen_s = read.time_s;
  Track fresh = newTrack(std::move(lm), robot_pose, path_length_m, lead);
  // "to" is where this read puts the tag; landmarks() reports the new object's centre once its outline is seen.
  fresh.landmark.moves.push_back({read.time_s, from.x_m, from.y_m, fresh.landmark.x_m, fresh.landmark.y_m});
  old = std::move(fresh);
}

void LandmarkTracker::keepLabelledCentre(const std::string& tag_id) {
  const auto it = m_index.find(tag_id);
  if (it != m_index.end()) m_tracks[it->second].following = true;  // the label is taken when the robot leaves
}

// The robot has just left the tag: the label as it stands now is what was seen of the object on this visit.
void LandmarkTracker::followLabel(Track& t, const Pose2D& robot_pose, const OccupancyGrid* grid) const {
  if (!t.following) return;
  const Pose2D tag = t.frame * Pose2D{t.landmark.x_m, t.landmark.y_m, 0.0};
  if (std::hypot(robot_pose.x_m - tag.x_m, robot_pose.y_m - tag.y_m) <= m_options.label_follow_m) return;
  t.labelled = t.frame.inverse() * placedCentre(t, grid);
  t.following = false;
}

void LandmarkTracker::anchorTo(const std::string& tag_id, int node, const Pose2D& node_pose) {
  const auto it = m_index.find(tag_id);
  if (it == m_index.end()) return;
  Track& t = m_tracks[it->second];
  t.node = node;
  t.node_at_anchor = t.frame.inverse() * node_pose;  // the node's pose in the track's own frame
}

void LandmarkTracker::followGraph(const PoseGraph& graph) {
  for (Track& t : m_tracks) {
    if (t.node >= 0 && t.node < graph.nodeCount()) t.frame = graph.node(t.node) * t.node_at_anchor.inverse();
  }
}

void LandmarkTracker::addHits(Track& t, const Pose2D& robot_pose, const std::vector<Point2f>& hits_robot) {
  const Pose2D centre = t.frame * Pose2D{t.landmark.x_m, t.landmark.y_m, 0.0};
  const double reach = 0.5 * t.hits.width() * t.hits.resolution_m();
  if (std::hypot(robot_pose.x_m - centre.x_m, robot_pose.y_m - centre.y_m) > reach + 6.0) return;
  const Pose2D in_frame = t.frame.inverse() * robot_pose;  // hits go into the grid's own frame
  for (const Point2f& p : hits_robot) {
    double x = 0.0, y = 0.0;
    in_frame.transformPoint(p.x_m, p.y_m, x, y);
    const int col = static_cast<int>(std::floor(t.hits.cellX(x))), row = static_cast<int>(std::floor(t.hits.cellY(y)));
    if (t.hits.contains(col, row) && t.hits.at(col, row) < 65535) ++t.hits.at(col, row);
  }
}

void LandmarkTracker::addScan(const Pose2D& robot_pose, const std::vector<Point2f>& hits_robot,
                              const OccupancyGrid* grid) {
  for (Track& t : m_tracks) {
    addHits(t, robot_pose, hits_robot);
    followLabel(t, robot_pose, grid);
  }
}

void LandmarkTracker::addEarlierScan(const std::string& tag_id, const Pose2D& robot_pose,
                                     const std::vector<Point2f>& hits_robot) {
  const auto it = m_index.find(tag_id);
  if (it != m_index.end()) addHits(m_tracks[it->second], robot_pose, hits_robot);
}

// The hit counts become an obstacle/free grid so the map's blob finder and shape fits serve both.
std::optional<ObjectCentre> LandmarkTracker::centreFromHits(const Track& t) const {
  bool any = false;
  const OccupancyGrid obstacles = outlineFromHits(t.hits, m_options.outline, any);
  if (!any) return std::nullopt;
  return findObjectCentre(obstacles, t.landmark.x_m, t.landmark.y_m, m_options.object, t.reader);
}

// The object's centre (map frame): from the local hit grid when it holds an outline, else from the map, else the
// tag itself.
Pose2D LandmarkTracker::placedCentre(const Track& t, const OccupancyGrid* grid) const {
  const Pose2D tag = t.frame * Pose2D{t.landmark.x_m, t.landmark.y_m, 0.0};
  if (const auto centre = centreFromHits(t)) return t.frame * Pose2D{centre->x_m, centre->y_m, 0.0};
  if (grid) {
    if (const auto in_map = findObjectCentre(*grid, tag.x_m, tag.y_m, m_options.object, t.frame * t.reader)) {
      return {in_map->x_m, in_map->y_m, 0.0};
    }
  }
  return tag;
}

std::vector<Landmark> LandmarkTracker::landmarks(const OccupancyGrid* grid) const {
  std::vector<Landmark> out;
  out.reserve(m_tracks.size());
  for (const Track& t : m_tracks) {
    Landmark l = t.landmark;
    const Pose2D placed = placedCentre(t, grid);
    l.x_m = placed.x_m;
    l.y_m = placed.y_m;
    // The latest move ends at the object's centre as it is known now (its outline grows after the relocation).
    if (!l.moves.empty()) l.moves.back().to_x_m = placed.x_m, l.moves.back().to_y_m = placed.y_m;
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace slamr
