#pragma once
// How much of a scan a pose contradicts: hits that the pose puts on floor the saved map saw as free, well away
// from any wall. The mean likelihood (what the search ranks by) cannot tell "a hit on free floor" from "a hit in
// space the map never saw", and in a room that is symmetric but for its furniture the walls outweigh the few hits
// on the furniture. Counting the hits that land on seen-free floor separates the true pose (its furniture hits lie
// on furniture) from its turned copies (theirs lie on the open floor).
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/likelihood_field.h"
#include "core/slam/scan_points.h"
#include "core/types/grid_snapshot.h"

namespace slamr {

struct ContradictionOptions {
  double field_below = 0.1;  // farther from any wall than a near miss: about 2 sigma of the field
  // Free beyond this fraction of the way from unknown to free: open floor seen free again and again. An object's
  // rim, which beams graze past, reads only partly free and must not count: the far side of a cylinder seen from
  // the true pose lands there.
  double free_fraction = 0.9;
};

// field: the saved map's walls as a likelihood field; a hit counts when its field value is below
// options.field_below and its map cell reads free beyond options.free_fraction.
int contradictedHits(const GridSnapshot& map, const LikelihoodField& field, const std::vector<Point2f>& hits_robot,
                     const Pose2D& pose, const ContradictionOptions& options = {});

// A map cell the map saw as clearly free: lighter than half-way from unknown to free.
bool seenFree(const GridSnapshot& map, int col, int row);

}  // namespace slamr
