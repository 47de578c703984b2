#include "core/sim/floor_outline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slamr::sim {
namespace {

double dot(Vec2 a, Vec2 b) { return a.x_m * b.x_m + a.y_m * b.y_m; }

double segmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 e{b.x_m - a.x_m, b.y_m - a.y_m};
  const double len2 = dot(e, e);
  const double t = len2 > 0.0 ? std::clamp(dot({p.x_m - a.x_m, p.y_m - a.y_m}, e) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x_m - (a.x_m + t * e.x_m), p.y_m - (a.y_m + t * e.y_m));
}

}  // namespace

// With axis-parallel edges the two inset lines meeting at a corner cross exactly at
// corner + inset * (inward normal before + inward normal after), convex corner or re-entrant alike.
FloorOutline makeOutline(std::vector<Vec2> vertices, double inset_m) {
  FloorOutline out;
  out.vertices = std::move(vertices);
  out.inset_m = inset_m;
  const std::size_t n = out.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = out.vertices[i], b = out.vertices[(i + 1) % n];
    OutlineEdge e;
    e.start = a;
    e.length_m = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    e.direction = {(b.x_m - a.x_m) / e.length_m, (b.y_m - a.y_m) / e.length_m};
    e.inward = {-e.direction.y_m, e.direction.x_m};
    out.edges.push_back(e);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const OutlineEdge& before = out.edges[(i + n - 1) % n];
    const OutlineEdge& after = out.edges[i];
    out.loop.push_back({out.vertices[i].x_m + inset_m * (before.inward.x_m + after.inward.x_m),
                        out.vertices[i].y_m + inset_m * (before.inward.y_m + after.inward.y_m)});
  }
  for (std::size_t i = 0; i < n; ++i) {
    OutlineEdge& e = out.edges[i];
    const OutlineEdge& next = out.edges[(i + 1) % n];
    const OutlineEdge& prev = out.edges[(i + n - 1) % n];
    e.convex_start = dot(prev.inward, e.direction) > 0.0;  // turning left onto this edge
    e.convex_end = dot(e.inward, next.direction) > 0.0;
    e.leg_start_s = e.convex_start ? inset_m : -inset_m;
    e.leg_end_s = e.convex_end ? e.length_m - inset_m : e.length_m + inset_m;
  }
  return out;
}

std::vector<Vec2> rectangleVertices(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

bool insidePolygon(const std::vector<Vec2>& polygon, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y_m > p.y_m) != (b.y_m > p.y_m) &&
        p.x_m < (b.x_m - a.x_m) * (p.y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m)
      inside = !inside;
  }
  return inside;
}

double distanceToPolyline(const std::vector<Vec2>& polygon, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i)
    best = std::min(best, segmentDistance(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  return best;
}

}  // namespace slamr::sim
