#pragma once
// A known tag read again is either a loop closure (the object stayed; the read says where the robot is) or a moved
// object (someone carried the plant pot to another corner; the read says where the object is now). The laser
// decides: the scan matcher's pose at the read puts the tag somewhere, and a tag put further than a gate from where
// it is kept has moved. A moved tag is relocated to its new object's centre, with its history, and gives no
// pose-graph constraint, so a moved object never bends the path (issue 18).
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/keyframe.h"
#include "core/slam/occupancy_grid.h"
#include "core/slam/pose_graph.h"
#include "core/slam/rfid_landmarks.h"
#include "core/slam/tag_edges.h"
#include "core/types/measurements.h"

namespace slamr {

struct TagGateOptions {
  // The ID-12 reads a tag up to 0.12 m from its antenna, so two reads of a tag that stayed put may place it up to
  // 0.24 m apart from the reader's field alone. The laser-supported pose at the read adds its own error: a few
  // centimetres in a mapped room, up to about 0.15 m at the end of a lap before the loop is closed
  // (BENCHMARKS.md, the paper worlds' cycle closure). 0.24 + 0.15 with a margin is 0.45 m: a tag that stayed is
  // well inside, an object carried 0.5 m or more (issue 18's range) falls outside.
  double gate_m = 0.45;
};

enum class RereadVerdict { kLoopClosure, kMoved };

// stored_tag: where the tag is kept (map frame); seen_tag: where this read puts it from the laser-supported pose.
RereadVerdict classifyReread(const Pose2D& stored_tag, const Pose2D& seen_tag, const TagGateOptions& options);

// What the gate changes when a tag moved (borrowed from the estimator for one call).
struct TagRereadContext {
  LandmarkTracker& tags;
  TagEdgeBuilder& edges;
  const PoseGraph& graph;
  const std::vector<Keyframe>& keyframes;
  const OccupancyGrid& grid;
  double path_m = 0.0;
  // The pose at the read comes from a scan match. On odometry alone a large disagreement is drift, which the tag
  // is there to correct: then the read is always a loop closure.
  bool laser_supported = true;
  Pose2D lead;  // LandmarkTracker::readLead at this read
};

class MovedTagGate {
 public:
  explicit MovedTagGate(const TagGateOptions& options = {}) : m_options(options) {}

  // robot_pose: the laser-supported pose at the read's own time. True when the tag was found moved: it is then
  // relocated (the tracker and the edge builder start again from this read) and the read must make no constraint.
  bool relocateIfMoved(const TagRead& read, const Pose2D& robot_pose, const TagRereadContext& context);

  int movesFound() const { return m_moves_found; }

 private:
  TagGateOptions m_options;
  int m_moves_found = 0;
};

}  // namespace slamr
