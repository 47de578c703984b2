#include "core/slam/free_space_contradiction.h"

#include <cmath>

namespace slamr {

namespace {

// Lighter than this fraction of the way from unknown to free.
bool freeBeyond(const GridSnapshot& map, int col, int row, double fraction) {
  return col >= 0 && row >= 0 && col < map.width_cells && row < map.height_cells &&
         map.at(col, row) > GridSnapshot::kUnknown + fraction * (GridSnapshot::kFree - GridSnapshot::kUnknown);
}

}  // namespace

bool seenFree(const GridSnapshot& map, int col, int row) { return freeBeyond(map, col, row, 0.5); }

int contradictedHits(const GridSnapshot& map, const LikelihoodField& field, const std::vector<Point2f>& hits_robot,
                     const Pose2D& pose, const ContradictionOptions& options) {
  int contradicted = 0;
  for (const Point2f& p : hits_robot) {
    double x = 0.0, y = 0.0;
    pose.transformPoint(p.x_m, p.y_m, x, y);
    double d_dx = 0.0, d_dy = 0.0;
    if (field.sample(x, y, d_dx, d_dy) >= options.field_below) continue;
    const int col = static_cast<int>(std::floor((x - map.origin_x_m) / map.resolution_m));
    const int row = static_cast<int>(std::floor((y - map.origin_y_m) / map.resolution_m));
    if (freeBeyond(map, col, row, options.free_fraction)) ++contradicted;
  }
  return contradicted;
}

}  // namespace slamr
