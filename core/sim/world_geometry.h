#pragma once
// The world compiled for queries: walls and box edges as segments, cylinders as circles, tags placed.
// Ray casting (laser), clearance (collisions) and tag lookup (RFID) all read this one structure.
#include <limits>
#include <string>
#include <vector>

#include "core/sim/world.h"

namespace slamr::sim {

struct RayHit {
  bool hit = false;
  double range_m = std::numeric_limits<double>::infinity();
  Vec2 point;
  int object_index = -1;  // index into World::objects, -1 for a wall or no hit
  Surface surface = Surface::Matte;
  double incidence_cos = 1.0;  // |cos| of the angle between the ray and the surface normal (1 = head-on)
};

struct PlacedTag {
  std::string id;
  std::string label;
  int object_index = -1;
  Vec2 position;  // world frame
};

class WorldGeometry {
 public:
  explicit WorldGeometry(const World& world);

  // The first surface along the ray from origin at bearing angle_rad (world frame), up to max_range_m.
  RayHit castRay(Vec2 origin, double angle_rad, double max_range_m) const;

  // Distance from point to the nearest surface; negative (by the depth) when inside a box or cylinder.
  double clearance_m(Vec2 point) const;

  const std::vector<PlacedTag>& tags() const { return m_tags; }
  std::size_t segmentCount() const { return m_segments.size(); }
  std::size_t circleCount() const { return m_circles.size(); }

 private:
  struct Segment {
    Vec2 a;
    Vec2 b;
    int object_index;
    Surface surface;
  };
  struct Circle {
    Vec2 centre;
    double radius_m;
    int object_index;
    Surface surface;
  };
  struct SolidBox {  // for the inside test of clearance
    Vec2 centre;
    double half_w, half_h, cos_a, sin_a;
  };

  std::vector<Segment> m_segments;
  std::vector<Circle> m_circles;
  std::vector<SolidBox> m_boxes;
  std::vector<PlacedTag> m_tags;
};

}  // namespace slamr::sim
