#include "core/sim/world_geometry.h"

#include <algorithm>
#include <cmath>

namespace slamr::sim {
namespace {

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// Ray (origin + t·dir, |dir| = 1) against segment ab: t of the crossing, or infinity.
double raySegment(Vec2 o, double dx, double dy, Vec2 a, Vec2 b) {
  const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m;
  const double denom = cross(dx, dy, ex, ey);
  if (std::abs(denom) < 1e-15) return std::numeric_limits<double>::infinity();  // parallel: grazing is no hit
  const double wx = a.x_m - o.x_m, wy = a.y_m - o.y_m;
  const double t = cross(wx, wy, ex, ey) / denom;
  const double u = cross(wx, wy, dx, dy) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

// Ray against a circle: the first t >= 0 on its boundary (0 when the origin is inside).
double rayCircle(Vec2 o, double dx, double dy, Vec2 c, double r) {
  const double fx = o.x_m - c.x_m, fy = o.y_m - c.y_m;
  const double b = fx * dx + fy * dy;
  const double cc = fx * fx + fy * fy - r * r;
  if (cc <= 0.0) return 0.0;
  const double disc = b * b - cc;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : std::numeric_limits<double>::infinity();
}

double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m;
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0.0 ? ((p.x_m - a.x_m) * ex + (p.y_m - a.y_m) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x_m - (a.x_m + t * ex), p.y_m - (a.y_m + t * ey));
}

}  // namespace

WorldGeometry::WorldGeometry(const World& world) {
  for (const Wall& w : world.walls) m_segments.push_back({w.a, w.b, -1, w.surface});
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& o = world.objects[i];
    const int index = static_cast<int>(i);
    if (o.shape == ShapeKind::Cylinder) {
      m_circles.push_back({o.centre, o.radius_m, index, o.surface});
      continue;
    }
    const double c = std::cos(o.angle_rad), s = std::sin(o.angle_rad);
    const double hw = o.width_m / 2.0, hh = o.height_m / 2.0;
    Vec2 corners[4];
    const double lx[4] = {hw, -hw, -hw, hw}, ly[4] = {hh, hh, -hh, -hh};
    for (int k = 0; k < 4; ++k)
      corners[k] = {o.centre.x_m + c * lx[k] - s * ly[k], o.centre.y_m + s * lx[k] + c * ly[k]};
    for (int k = 0; k < 4; ++k) m_segments.push_back({corners[k], corners[(k + 1) % 4], index, o.surface});
    m_boxes.push_back({o.centre, hw, hh, c, s});
  }
  for (const WorldTag& tag : world.tags) {
    const auto position = tagPosition(world, tag);
    if (!position) continue;
    const WorldObject* object = findObject(world, tag.object);
    m_tags.push_back({tag.id, tag.label, static_cast<int>(object - world.objects.data()), *position});
  }
}

// Brute force over all primitives: a 30 m office has ~150 segments, so a 682-ray scan costs ~0.1 M
// intersection tests (well under a millisecond), hundreds of times faster than the sensor's 10 Hz.
RayHit WorldGeometry::castRay(Vec2 origin, double angle_rad, double max_range_m) const {
  const double dx = std::cos(angle_rad), dy = std::sin(angle_rad);
  RayHit best;
  const Segment* best_segment = nullptr;
  const Circle* best_circle = nullptr;
  for (const Segment& seg : m_segments) {
    const double t = raySegment(origin, dx, dy, seg.a, seg.b);
    if (t < best.range_m) {
      best.range_m = t;
      best_segment = &seg;
    }
  }
  for (const Circle& circle : m_circles) {
    const double t = rayCircle(origin, dx, dy, circle.centre, circle.radius_m);
    if (t < best.range_m) {
      best.range_m = t;
      best_circle = &circle;
      best_segment = nullptr;
    }
  }
  if (!(best.range_m <= max_range_m)) return RayHit{};
  best.hit = true;
  best.point = {origin.x_m + dx * best.range_m, origin.y_m + dy * best.range_m};
  // The normal only matters for the laser's surface model; |cos| so either side of a wall counts alike.
  double nx = 0.0, ny = 0.0;
  if (best_circle) {
    best.object_index = best_circle->object_index;
    best.surface = best_circle->surface;
    nx = best.point.x_m - best_circle->centre.x_m;
    ny = best.point.y_m - best_circle->centre.y_m;
  } else {
    best.object_index = best_segment->object_index;
    best.surface = best_segment->surface;
    nx = -(best_segment->b.y_m - best_segment->a.y_m);
    ny = best_segment->b.x_m - best_segment->a.x_m;
  }
  const double norm = std::hypot(nx, ny);
  best.incidence_cos = norm > 0.0 ? std::abs(nx * dx + ny * dy) / norm : 1.0;
  return best;
}

double WorldGeometry::clearance_m(Vec2 p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& seg : m_segments) best = std::min(best, pointSegmentDistance(p, seg.a, seg.b));
  for (const Circle& circle : m_circles) {
    const double d = std::hypot(p.x_m - circle.centre.x_m, p.y_m - circle.centre.y_m) - circle.radius_m;
    best = std::min(best, std::abs(d));
    if (d < 0.0) return d;
  }
  for (const SolidBox& box : m_boxes) {
    const double rx = p.x_m - box.centre.x_m, ry = p.y_m - box.centre.y_m;
    const double lx = box.cos_a * rx + box.sin_a * ry, ly = -box.sin_a * rx + box.cos_a * ry;
    if (std::abs(lx) <= box.half_w && std::abs(ly) <= box.half_h) return -best;
  }
  return best;
}

}  // namespace slamr::sim
