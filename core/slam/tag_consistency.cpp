#include "core/slam/tag_consistency.h"

#include <cmath>

namespace slamr {

RereadVerdict classifyReread(const Pose2D& stored_tag, const Pose2D& seen_tag, const TagGateOptions& options) {
  const double disagreement_m = std::hypot(stored_tag.x_m - seen_tag.x_m, stored_tag.y_m - seen_tag.y_m);
  return disagreement_m > options.gate_m ? RereadVerdict::kMoved : RereadVerdict::kLoopClosure;
}

bool MovedTagGate::relocateIfMoved(const TagRead& read, const Pose2D& robot_pose, const TagRereadContext& c) {
  // A tag still in the field is the same visit: whatever it says was settled by the visit's first read.
  if (read.reread || !c.laser_supported) return false;
  const auto stored = c.tags.storedTag(read.tag_id);
  if (!stored) return false;
  const Pose2D seen = c.tags.tagPositionFor(robot_pose, c.lead);
  if (classifyReread(*stored, seen, m_options) == RereadVerdict::kLoopClosure) return false;
  ++m_moves_found;
  const double previous_read_s = c.tags.lastSeen_s(read.tag_id).value_or(read.time_s);
  c.tags.relocate(read, robot_pose, c.path_m, &c.grid, c.lead);
  if (c.keyframes.empty()) {
    c.edges.restartAt(read, c.graph, -1, seen, c.path_m);
    return true;
  }
  const int node = c.keyframes.back().node;
  c.tags.anchorTo(read.tag_id, node, c.graph.node(node));
  // The object was carried after its previous read: only what was seen since then can show its new outline.
  for (const Keyframe& k : c.keyframes)
    if (k.time_s > previous_read_s) c.tags.addEarlierScan(read.tag_id, c.graph.node(k.node), k.hits_robot);
  c.edges.restartAt(read, c.graph, node, seen, c.path_m);
  return true;
}

}  // namespace slamr
