#pragma once
// The one place that decides whether a return to a known RFID tag becomes a pose-graph constraint. Today that is
// the use_tags switch; a check that the tag has not been moved belongs here too, so every path is gated at once.
#include "core/slam/pose_graph.h"
#include "core/types/measurements.h"

namespace slamr {

class TagConstraintGate {
 public:
  explicit TagConstraintGate(bool use_tags) : m_use_tags(use_tags) {}

  // edge: the constraint the read would add (tag_edges.h), read: the read that made it.
  bool admits(const PoseGraphEdge& edge, const TagRead& read) const {
    static_cast<void>(edge);
    static_cast<void>(read);
    return m_use_tags;
  }

 private:
  bool m_use_tags;
};

}  // namespace slamr
