#pragma once
// What one optimisation of the pose graph hands back to the front end: how far the newest keyframe moved (the
// front end re-anchors its pose on it) and, when the old maps are stale, maps redrawn from the corrected poses.
#include <optional>

#include "core/common/pose2d.h"
#include "core/slam/occupancy_grid.h"

namespace slamr {

struct RebuiltMaps {
  OccupancyGrid grid;
  std::optional<OccupancyGrid> coarse_grid;  // only when the layout has a coarse search map
};

struct GraphCorrection {
  Pose2D newest_keyframe_shift;  // new pose of the newest keyframe * its old pose^-1
  std::optional<RebuiltMaps> maps;
};

}  // namespace slamr
