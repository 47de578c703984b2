#pragma once
// Exploration targets: frontier cells (known free beside unknown), grouped into 8-connected clusters, each
// with a goal the robot can reach and a score that prefers large frontiers close by (path distance, not
// straight-line: a frontier behind a wall is far).
#include <vector>

#include "core/common/pose2d.h"
#include "core/nav/cost_map.h"

namespace slamr::nav {

class FrontierWatch;

struct FrontierOptions {
  int min_cells = 8;               // smaller clusters are speckle, not openings
  double min_size_m = 0.3;         // and so are shorter ones, whatever the cell size (8 cells are 0.2 m at 2.5 cm)
  // Information gain: the unknown area reachable from the frontier within gain_radius_m without crossing an
  // occupied cell (4-connected, so a wall's diagonal gaps do not leak). The unknown inside an object, or in the
  // fuzz of a wall, is closed in and small; an opening into unmapped floor is not. Below min_gain_m2 the frontier
  // is not worth visiting: explore ends instead of touring speckle until its timeout.
  double gain_radius_m = 1.0;
  double min_gain_m2 = 0.5;
  double size_weight = 1.0;        // score per metre of frontier...
  double distance_weight = 0.5;    // ...less this per metre of path to it
  double goal_search_radius_m = 0.6;  // a frontier in an obstacle's inflation is reached from a cell this close
  // A frontier's size counts only its cells that its goal sees within this distance: a long cluster that runs
  // round the outside of a wall (the free band the laser leaves there), joined to a piece inside, had the size of
  // the whole wall, outscored every real opening and sent explore the length of a corridor to see the piece.
  double view_radius_m = 2.0;
};

struct Frontier {
  double goal_x_m = 0.0;  // a reachable traversable cell at the frontier: where the robot is sent
  double goal_y_m = 0.0;
  double centroid_x_m = 0.0;
  double centroid_y_m = 0.0;
  int cells = 0;  // the cells its goal sees (FrontierOptions::view_radius_m)
  double size_m = 0.0;
  double gain_m2 = 0.0;          // unknown area behind it (see FrontierOptions)
  double path_distance_m = 0.0;  // from the robot to the goal
  double score = 0.0;
};

// A free cell with an unknown 4-neighbour.
bool isFrontierCell(const CostMap& map, int col, int row);

// Reachable frontiers, best first. The map should not allow unknown cells (frontier goals are on known ground).
// Cells the watch has retired (frontier_watch.h) are no frontier.
std::vector<Frontier> findFrontiers(const CostMap& map, const Pose2D& robot, const FrontierOptions& options = {},
                                    const FrontierWatch* watch = nullptr);

}  // namespace slamr::nav
