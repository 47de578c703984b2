#pragma once
// RFID tags as landmarks (the R of the paper's state). A first read creates a landmark at the tag's position;
// a later read of the same tag, after the robot has been away, is an unambiguous re-observation that pulls the
// pose back (a Kalman update of the position: the single-hypothesis equivalent of the paper's reweighting).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2d.h"
#include "core/types/landmark.h"
#include "core/types/measurements.h"
#include "core/slam/object_centre.h"
#include "core/slam/occupancy_grid.h"
#include "core/slam/outline_cells.h"
#include "core/slam/pose_graph.h"
#include "core/slam/scan_points.h"
#include "core/types/tag_options.h"

namespace slamr {

struct RfidOptions {
  Pose2D reader_mount{0.0, -0.25, -1.5707963267948966};  // antenna in the robot frame, facing out
  double mean_read_range_m = 0.10;                         // tag distance from the antenna at a read
  double read_range_m = 0.12;                              // the field's edge, where a tag enters it
  double still_below_mps = 0.02;  // slower than this the robot is standing: a tag read is anywhere in the field
  double read_sigma_m = 0.03;
  double drift_per_metre = 0.01;   // how fast the robot's position error grows with path length (1 σ)
  double max_correction_m = 2.0;   // a larger disagreement is reported, not applied
  bool correct_pose = true;        // false: tags are placed and labelled but never move the robot
  ObjectCentreOptions object;
  double hit_grid_resolution_m = 0.01;
  OutlineOptions outline;  // which counted cells are the object's outline (outline_cells.h)
  // After a read, the label keeps following the object's outline until the robot is this far from the tag: a
  // robot passing an object sees its far side within about this distance after the read.
  double label_follow_m = 2.0;
};

RfidOptions rfidOptionsFrom(const TagOptions& options);

struct TagObservation {
  bool first_read = false;
  bool corrected = false;
  Pose2D pose;                // the robot pose after the update
  double innovation_m = 0.0;  // stored tag position minus the position this read implies
};

class LandmarkTracker {
 public:
  explicit LandmarkTracker(const RfidOptions& options) : m_options(options) {}

  // path_length_m: distance the robot has travelled since the start (it sets how much to trust the pose).
  // lead: readLead() at the read, the tag's shift from the antenna's usual spot (the antenna itself stays put).
  TagObservation observe(const TagRead& read, const Pose2D& robot_pose, double path_length_m, const Pose2D& lead = {});

  // Laser hits near known tags are kept in a fine local grid per tag, so the object's outline is seen from every
  // viewpoint the robot passes, without the map's hole-width blur.
  // grid (may be null): the map, for the centre of an object whose outline the hit grid does not hold yet.
  void addScan(const Pose2D& robot_pose, const std::vector<Point2f>& hits_robot, const OccupancyGrid* grid = nullptr);
  // The same for one tag only: the scans seen before its first read (the keyframes), which often show the faces
  // of the object that the robot passes before it reaches the tag (a box's depth, seen on the approach).
  void addEarlierScan(const std::string& tag_id, const Pose2D& robot_pose, const std::vector<Point2f>& hits_robot);

  // Landmarks in first-read order, each at its object's centre when the object's outline is known: from the
  // local hit grid when it holds one, else from `grid` (may be null), else at the tag itself.
  std::vector<Landmark> landmarks(const OccupancyGrid* grid) const;
  bool empty() const { return m_tracks.empty(); }

  // Where a read places the tag, in the world, for the robot at robot_pose.
  Pose2D tagPositionFor(const Pose2D& robot_pose, const Pose2D& lead = {}) const;
  // A driving robot reads a tag as it enters the field, so the tag is at the field's leading edge: ahead of the
  // antenna along the motion by sqrt(read range² - mean read range²), 5-7 cm. Without it, a return read while
  // driving and a first read while standing beside the tag (a run that starts at one), or two passes in opposite
  // directions, disagree by that much and the tag edge bends the path by it. The shift, in the robot frame, for
  // the robot's forward speed at the read (physical time: positive is forwards also in a reversed replay). It
  // moves the tag only: the antenna (the side of the object that was seen, for its centre) stays where it was.
  Pose2D readLead(double forward_speed_mps) const;

  // Ties a tag to a keyframe of the pose graph (node at node_pose now): when an optimisation moves that keyframe,
  // followGraph moves the tag and its hit grid with it, so labels stay on their objects after a correction.
  void anchorTo(const std::string& tag_id, int node, const Pose2D& node_pose);
  void followGraph(const PoseGraph& graph);

  // Where the tag is kept now (map frame), and when it was last read; nullopt for an unknown tag.
  std::optional<Pose2D> storedTag(const std::string& tag_id) const;
  std::optional<double> lastSeen_s(const std::string& tag_id) const;
  // The tag's object was carried elsewhere (tag_consistency.h): the tag starts again where this read places it,
  // with a fresh outline grid (so the centre is found as at a first read), and the move joins its history. The
  // caller re-anchors it (anchorTo) and feeds it the recent scans (addEarlierScan).
  void relocate(const TagRead& read, const Pose2D& robot_pose, double path_length_m, const OccupancyGrid* grid,
                const Pose2D& lead = {});
  // A move's "from" is where the object was labelled while it still stood there: its centre at the last read that
  // left the tag in place, as it stood when the robot left the tag (label_follow_m). Not the centre at the move:
  // by then the outline grid also holds what the laser saw of the empty place and around it (the wall behind
  // joins the old footprint into one outline; the object's new place may fall inside the grid), and its centre
  // is neither the old nor the new one. Called after each such read (the object stands there now); the centre is
  // computed once per visit, when the robot leaves (addScan), as a read again before that takes the label as it is.
  void keepLabelledCentre(const std::string& tag_id);

 private:
  struct Track {
    Landmark landmark;           // x_m/y_m here: the fused tag position
    double path_at_fix_m = 0.0;  // path length when the landmark was last fixed
    OccupancyGrid hits;          // laser-hit counts around the tag (its outline: outline_cells.h)
    Pose2D reader;               // the antenna at the first read: the side of the object that was seen
    // The landmark and its hits are kept in the frame they were drawn in; `frame` maps it to the current map
    // frame (identity until the anchor keyframe is moved by an optimisation).
    int node = -1;
    Pose2D node_at_anchor;
    Pose2D frame;
    std::optional<Pose2D> labelled;  // the object's last label in place (track frame: it follows the graph)
    bool following = false;          // the robot has not left the tag since its last read in place: no label yet
  };
  std::optional<ObjectCentre> centreFromHits(const Track& track) const;
  Pose2D placedCentre(const Track& track, const OccupancyGrid* grid) const;
  Track newTrack(Landmark landmark, const Pose2D& robot_pose, double path_length_m, const Pose2D& lead) const;
  static void addHits(Track& track, const Pose2D& robot_pose, const std::vector<Point2f>& hits_robot);
  void followLabel(Track& track, const Pose2D& robot_pose, const OccupancyGrid* grid) const;

  RfidOptions m_options;
  std::vector<Track> m_tracks;
  std::map<std::string, std::size_t> m_index;
};

}  // namespace slamr
