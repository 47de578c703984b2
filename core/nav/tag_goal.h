#pragma once
// Where to send the robot for a tagged object: on the object's free side, facing it, a standoff from its
// surface. The landmark is the object's estimated centre (docs/rfid.md); rays from it find the surface on each
// bearing; the free side is the widest run of bearings whose standoff point the robot can stand on, and the
// approach is the bearing of that side that looks out into the open room, square to a face.
#include "core/common/pose2d.h"
#include "core/common/result.h"
#include "core/nav/cost_map.h"

namespace slamr::nav {

struct TagGoalOptions {
  double standoff_m = 0.4;            // from the object's surface to the robot's centre
  double standoff_slack_m = 0.2;      // pushed out up to this much further when the exact standoff is blocked
  double max_object_radius_m = 0.6;   // the surface is searched this far from the centre
  int bearings = 72;                  // every 5°
  double view_cap_m = 1.5;            // a free view past the standoff point longer than this counts the same
  double corner_penalty = 2.0;        // metres of view given up per metre of surface distance (corners)
  double robot_distance_weight = 0.1; // metres of view given up per metre between the robot and the point
  double clearance_buffer_m = 0.04;   // the standoff point keeps this much more than the inflation clear
  // No side from the landmark itself (it lies off its object): the object is looked for among the obstacles
  // this close to it, from at most nearby_candidates assumed centres this far apart.
  double object_search_radius_m = 1.0;
  int nearby_candidates = 48;
  double candidate_spacing_m = 0.1;
};

// Fails, naming the tag position, when it lies outside the map or no side of the object can be stood on, from
// the landmark or from the obstacles around it (options.object_search_radius_m).
// robot (may be null) breaks ties towards the side the robot is on.
Result<Pose2D> tagApproachPose(const CostMap& map, double tag_x_m, double tag_y_m, const Pose2D* robot = nullptr,
                               const TagGoalOptions& options = {});

}  // namespace slamr::nav
