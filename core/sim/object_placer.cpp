#include "core/sim/object_placer.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/sim/generated_names.h"

namespace slamr::sim {
namespace {

constexpr double kStraightAfterCorner_m = 0.6;  // the follower is back on its line this far past a corner
constexpr double kTagSpacing_m = 0.5;

Surface randomSurface(GeneratorRandom& rng, double dark, double shiny) {
  const double u = rng.unit();
  return u < dark ? Surface::Dark : u < dark + shiny ? Surface::Shiny : Surface::Matte;
}

// An object beside one wall, in the wall's frame (s along, depth into the room).
struct Slot {
  bool cylinder = false;
  double s0 = 0.0, s1 = 0.0;  // along-wall extent
  double depth_m = 0.0;       // box: its depth; cylinder: 2 r
  bool corner = false;
};

bool overlapsDoor(const std::vector<Interval>& doors, double s0, double s1) {
  return std::any_of(doors.begin(), doors.end(), [&](Interval d) { return s1 > d.lo_m - 0.15 && s0 < d.hi_m + 0.15; });
}

Slot randomSlot(GeneratorRandom& rng, double s0, double room_depth_m) {
  Slot slot;
  const double u = rng.unit();
  if (u < 0.35 && room_depth_m >= 0.16) {
    const double r = rng.uniform(0.08, std::min(0.4, room_depth_m / 2.0));
    slot.cylinder = true;
    slot.depth_m = 2.0 * r;
    slot.s0 = s0;
    slot.s1 = s0 + 2.0 * r;
    return slot;
  }
  const bool free_standing = u < 0.6 && room_depth_m >= 0.35;
  slot.depth_m = free_standing ? rng.uniform(0.2, room_depth_m - 0.12) : room_depth_m;
  slot.s0 = s0;
  slot.s1 = s0 + (free_standing ? rng.uniform(0.25, 1.0) : rng.uniform(0.3, 1.6));
  return slot;
}

// The slots along one wall: maybe a corner cabinet at a convex start, then objects with gaps between them.
std::vector<Slot> planWall(const OutlineEdge& e, double inset_m, const std::vector<Interval>& doors,
                           GeneratorRandom& rng) {
  std::vector<Slot> slots;
  const double depth = inset_m - kGeneratedFaceToPath_m;
  const double free_lo = e.convex_start ? inset_m - 0.1 : 0.05;
  const double free_hi = e.convex_end ? e.length_m - inset_m + 0.1 : e.length_m - 0.05;
  double cursor = free_lo;
  if (e.convex_start && e.length_m > inset_m + 2.4 && rng.chance(0.3)) {
    Slot corner;
    corner.corner = true;
    corner.s0 = 0.0;
    corner.s1 = rng.uniform(inset_m + 0.8, std::min(inset_m + 1.6, e.length_m / 2.0));
    corner.depth_m = depth;
    if (!overlapsDoor(doors, corner.s0, corner.s1)) {
      slots.push_back(corner);
      cursor = corner.s1;
    }
  }
  while (true) {
    const Slot slot = randomSlot(rng, cursor + rng.uniform(0.2, 2.0), depth);
    if (slot.s1 > free_hi) break;
    cursor = slot.s1;
    if (!overlapsDoor(doors, slot.s0, slot.s1)) slots.push_back(slot);
  }
  return slots;
}

struct Taggable {
  std::size_t object_index;
  Vec2 offset;     // in the object's frame
  double loop_s;   // along the whole loop, for spacing
};

class WallFiller {
 public:
  WallFiller(const FloorLayout& layout, World& world) : m_layout(layout), m_world(world) {}

  void fill(GeneratorRandom& rng) {
    const FloorOutline& outline = m_layout.outline;
    const std::uint64_t plan_seed = rng.bits();
    double loop_s = 0.0;
    for (std::size_t i = 0; i < outline.edges.size(); ++i) {
      // Near-symmetric rooms repeat one wall's plan on every wall, so the walls look alike to the laser.
      GeneratorRandom wall_rng(m_layout.symmetric ? plan_seed : mixSeed(plan_seed, i));
      const OutlineEdge& e = outline.edges[i];
      for (const Slot& slot : planWall(e, outline.inset_m, m_layout.doors[i], wall_rng)) add(e, slot, loop_s, rng);
      loop_s += e.length_m;
    }
  }

  std::vector<Taggable>& taggable() { return m_taggable; }

 private:
  void add(const OutlineEdge& e, const Slot& slot, double loop_s, GeneratorRandom& rng) {
    const double face_depth = m_layout.outline.inset_m - kGeneratedFaceToPath_m;
    const double mid_s = (slot.s0 + slot.s1) / 2.0;
    WorldObject o;
    o.surface = randomSurface(rng, 0.15, 0.1);
    const std::string index = std::to_string(m_world.objects.size());
    if (slot.cylinder) {
      const double r = slot.depth_m / 2.0;
      o.name = "pot_" + index;
      o.shape = ShapeKind::Cylinder;
      o.radius_m = r;
      o.centre = e.at(mid_s, face_depth - r);
    } else {
      o.name = (slot.corner ? "corner_" : slot.depth_m < face_depth ? "box_" : "cabinet_") + index;
      o.width_m = slot.s1 - slot.s0;
      o.height_m = slot.depth_m;
      o.angle_rad = normalizeAngle(std::atan2(e.direction.y_m, e.direction.x_m));
      o.centre = e.at(mid_s, face_depth - slot.depth_m / 2.0);
    }
    m_world.objects.push_back(o);
    // Where the reader passes in a straight line: past the corner turns at either end of the leg.
    const double tag_lo = std::max(e.leg_start_s + kStraightAfterCorner_m, 0.1);
    const double tag_hi = std::min(e.leg_end_s - kStraightAfterCorner_m, e.length_m - 0.1);
    const std::size_t object_index = m_world.objects.size() - 1;
    if (slot.cylinder) {
      if (mid_s < tag_lo || mid_s > tag_hi) return;
      const double r = o.radius_m;
      m_taggable.push_back({object_index, {e.inward.x_m * r, e.inward.y_m * r}, loop_s + mid_s});
      return;
    }
    const double lo = std::max(slot.s0 + 0.05, tag_lo), hi = std::min(slot.s1 - 0.05, tag_hi);
    if (lo > hi) return;
    const double s = rng.uniform(lo, hi);
    m_taggable.push_back({object_index, {s - mid_s, slot.depth_m / 2.0}, loop_s + s});
  }

  const FloorLayout& m_layout;
  World& m_world;
  std::vector<Taggable> m_taggable;
};

// Returns the s of the chosen tag on the first wall, if any (a candidate there goes first).
std::optional<double> chooseTags(std::vector<Taggable> candidates, GeneratorRandom& rng, int tag_target,
                                 std::uint64_t tag_seed, double first_wall_m, World& world) {
  for (std::size_t i = candidates.size(); i > 1; --i) std::swap(candidates[i - 1], candidates[rng.bits() % i]);
  const auto on_first = std::find_if(candidates.begin(), candidates.end(), [&](const Taggable& c) { return c.loop_s < first_wall_m; });
  std::optional<double> start_s;
  if (on_first != candidates.end() && tag_target > 0) {
    std::rotate(candidates.begin(), on_first, on_first + 1);
    start_s = candidates.front().loop_s;
  }
  std::vector<double> used_s;
  std::set<std::string> ids;
  int index = 0;
  for (const Taggable& c : candidates) {
    if (static_cast<int>(world.tags.size()) >= tag_target) break;
    if (std::any_of(used_s.begin(), used_s.end(), [&](double s) { return std::abs(s - c.loop_s) < kTagSpacing_m; }))
      continue;
    used_s.push_back(c.loop_s);
    std::string id;
    do id = generatedTagId(tag_seed, index++);
    while (ids.contains(id));
    ids.insert(id);
    WorldTag tag;
    tag.id = id;
    tag.object = world.objects[c.object_index].name;
    tag.label = generatedTagLabel(tag_seed, static_cast<int>(world.tags.size()));
    tag.offset = c.offset;
    world.tags.push_back(tag);
  }
  return start_s;
}

bool insideAny(const std::vector<std::vector<Vec2>>& polygons, Vec2 p) {
  return std::any_of(polygons.begin(), polygons.end(), [&](const auto& poly) { return insidePolygon(poly, p); });
}

double loopArea(const std::vector<Vec2>& loop) {
  double a = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 p = loop[i], q = loop[(i + 1) % loop.size()];
    a += p.x_m * q.y_m - q.x_m * p.y_m;
  }
  return std::abs(a) / 2.0;
}

}  // namespace

std::optional<double> placeWallObjects(const FloorLayout& layout, GeneratorRandom& rng, int tag_target,
                                       std::uint64_t tag_seed, World& world) {
  WallFiller filler(layout, world);
  filler.fill(rng);
  return chooseTags(filler.taggable(), rng, tag_target, tag_seed, layout.outline.edges[0].length_m, world);
}

void placeClutter(const FloorLayout& layout, GeneratorRandom& rng, World& world) {
  const std::vector<Vec2>& loop = layout.outline.loop;
  double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
  for (Vec2 v : loop) {
    lo_x = std::min(lo_x, v.x_m), lo_y = std::min(lo_y, v.y_m);
    hi_x = std::max(hi_x, v.x_m), hi_y = std::max(hi_y, v.y_m);
  }
  const int wanted = std::min(12, static_cast<int>(std::lround(layout.clutter_density * loopArea(loop))));
  std::vector<std::pair<Vec2, double>> placed;  // centre, bounding radius
  for (int tries = 0; tries < 300 && static_cast<int>(placed.size()) < wanted; ++tries) {
    WorldObject o;
    o.centre = {rng.uniform(lo_x, hi_x), rng.uniform(lo_y, hi_y)};
    double bound_m = 0.0;
    if (rng.chance(0.4)) {
      o.shape = ShapeKind::Cylinder;
      o.radius_m = rng.uniform(0.08, 0.5);
      bound_m = o.radius_m;
    } else {
      o.width_m = rng.uniform(0.2, 1.5);
      o.height_m = rng.uniform(0.2, 1.0);
      o.angle_rad = rng.uniform(-std::numbers::pi / 2, std::numbers::pi / 2);
      bound_m = std::hypot(o.width_m, o.height_m) / 2.0;
    }
    if (!insidePolygon(loop, o.centre) || insideAny(layout.keep_out, o.centre)) continue;
    if (distanceToPolyline(loop, o.centre) < bound_m + 0.55) continue;
    if (std::any_of(placed.begin(), placed.end(), [&](const auto& p) {
          return std::hypot(p.first.x_m - o.centre.x_m, p.first.y_m - o.centre.y_m) < p.second + bound_m + 0.3;
        }))
      continue;
    o.surface = randomSurface(rng, 0.15, 0.1);
    o.name = "clutter_" + std::to_string(world.objects.size());
    placed.push_back({o.centre, bound_m});
    world.objects.push_back(o);
  }
}

}  // namespace slamr::sim
