#pragma once
// A keyframe: one node of the pose graph, with the scan it saw (for loop-closure search and map rebuilds).
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/scan_points.h"

namespace slamr {

struct Keyframe {
  double time_s = 0.0;
  int node = 0;                      // index in the pose graph; the pose lives there
  double travel_m = 0.0;             // path length driven before this keyframe (to skip "recent" neighbours)
  std::vector<Point2f> hits_robot;   // laser hits in the robot frame; empty once pruned (history_pruning.h)
  Pose2D laser_offset{};             // where the rays to those hits started, in the robot frame
};

}  // namespace slamr
