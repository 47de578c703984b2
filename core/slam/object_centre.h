#pragma once
// Finds the centre of a tagged object in the occupancy grid: the paper's improved label placement puts the label
// at the object's centre, not where the reader happened to be.
#include <optional>

#include "core/common/pose2d.h"
#include "core/slam/occupancy_grid.h"
#include "core/slam/wall_object_footprint.h"

namespace slamr {

struct ObjectCentreOptions {
  double max_object_radius_m = 0.6;  // an obstacle reaching further from the tag is a wall, not an object
  double seed_search_m = 0.35;       // how far from the tag the object's surface may be
  double occupied_fraction = 0.25;   // cells below this fraction of "free" count as obstacle
  double single_face_thickness_m = 0.10;  // a box thinner than this was seen from one side only (a face
                                          // blurred by 1-2 cm of range noise and pose error is 7-8 cm thick)
  WallFootprintOptions wall;              // an obstacle that reaches further: an object against a wall or a wall
};

struct ObjectCentre {
  double x_m = 0.0;
  double y_m = 0.0;
  bool circular = false;  // fitted as a pot/cylinder rather than a box
  int cells = 0;          // obstacle cells of the object
};

// The obstacle blob nearest to (tag_x_m, tag_y_m): circle fit for round objects, minimum-area rectangle for boxes,
// whichever explains the cells better. nullopt when no bounded blob is near (nothing mapped yet, or a wall).
// reader: where the antenna was when the tag was read (heading unused): the side of the box's face that was seen.
// Without it the tag is taken as that side, which fails when the tag estimate falls just behind the face.
std::optional<ObjectCentre> findObjectCentre(const OccupancyGrid& grid, double tag_x_m, double tag_y_m,
                                             const ObjectCentreOptions& options,
                                             const std::optional<Pose2D>& reader = std::nullopt);

}  // namespace slamr
