#pragma once
// An orthogonal floor outline for the world generator: the free floor's boundary as a counter-clockwise
// polygon whose edges are walls, and the drive loop parallel to it at a fixed inset, edge by edge.
#include <vector>

#include "core/sim/world.h"

namespace slamr::sim {

// One wall edge seen from the floor: s runs along the wall from its start, depth into the room.
struct OutlineEdge {
  Vec2 start;
  Vec2 direction;  // unit, along the wall (counter-clockwise round the floor)
  Vec2 inward;     // unit, into the floor (the direction's left)
  double length_m = 0.0;
  bool convex_start = true;  // the floor turns left at the start corner (a room corner, not a re-entrant one)
  bool convex_end = true;
  double leg_start_s = 0.0;  // where the drive leg parallel to this wall starts and ends, in s
  double leg_end_s = 0.0;

  Vec2 at(double s_m, double depth_m) const {
    return {start.x_m + direction.x_m * s_m + inward.x_m * depth_m,
            start.y_m + direction.y_m * s_m + inward.y_m * depth_m};
  }
};

// vertices: counter-clockwise, every edge axis-parallel and longer than 2 * inset_m.
// The loop's vertex i is where the legs of edges i-1 and i meet.
struct FloorOutline {
  std::vector<Vec2> vertices;
  std::vector<OutlineEdge> edges;
  std::vector<Vec2> loop;  // the drive loop, inset_m inside every wall
  double inset_m = 0.0;
};

FloorOutline makeOutline(std::vector<Vec2> vertices, double inset_m);

// Axis-aligned rectangle, counter-clockwise from (x0, y0).
std::vector<Vec2> rectangleVertices(double x0, double y0, double x1, double y1);

bool insidePolygon(const std::vector<Vec2>& polygon, Vec2 p);
double distanceToPolyline(const std::vector<Vec2>& closed_polygon, Vec2 p);

}  // namespace slamr::sim
