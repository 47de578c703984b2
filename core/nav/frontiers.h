#pragma once
// Exploration targets: frontier cells (known free beside unknown), grouped into 8-connected clusters, each
// with a goal the robot can reach and a score that prefers large frontiers close by (path distance, not
// straight-line: a frontier behind a wall is far).
#include <vector>

#include "core/common/pose2d.h"
#include "core/nav/cost_map.h"

namespace slamr::nav {

struct FrontierOptions {
  int min_cells = 8;               // smaller clusters are speckle, not openings
  double size_weight = 1.0;        // score per metre of frontier...
  double distance_weight = 0.5;    // ...less this per metre of path to it
  double goal_search_radius_m = 0.6;  // a frontier in an obstacle's inflation is reached from a cell this close
};

struct Frontier {
  double goal_x_m = 0.0;  // a reachable traversable cell at the frontier: where the robot is sent
  double goal_y_m = 0.0;
  double centroid_x_m = 0.0;
  double centroid_y_m = 0.0;
  int cells = 0;
  double size_m = 0.0;
  double path_distance_m = 0.0;  // from the robot to the goal
  double score = 0.0;
};

// Reachable frontiers, best first. The map should not allow unknown cells (frontier goals are on known ground).
std::vector<Frontier> findFrontiers(const CostMap& map, const Pose2D& robot, const FrontierOptions& options = {});

}  // namespace slamr::nav
