#include "core/sim/generated_layout.h"

#include <algorithm>
#include <cmath>

namespace slamr::sim {
namespace {

constexpr double kFaceToPath_m = 0.32;  // the shipped worlds' spacing: the reader passes ~7 cm from a tag
constexpr double kMinInset_m = 0.55;

// The loop's inset: deep enough for an object against the wall, shallow enough that opposite legs of the
// narrowest part stay apart (narrowest_m = the smallest width of the floor).
double chooseInset(GeneratorRandom& rng, double narrowest_m, double max_m = 1.3) {
  const double hi = std::clamp((narrowest_m - 0.7) / 2.0, kMinInset_m, max_m);
  return rng.uniform(kMinInset_m, hi);
}

struct Draft {
  std::vector<Vec2> vertices;
  double inset_m = 0.0;
};

Draft room(GeneratorRandom& rng, bool symmetric) {
  const double w = rng.uniform(3.0, 15.0);
  const double h = symmetric ? w * rng.uniform(0.97, 1.03) : rng.uniform(3.0, 15.0);
  return {rectangleVertices(0, 0, w, h), chooseInset(rng, std::min(w, h))};
}

// The north-east corner cut away.
Draft lshape(GeneratorRandom& rng) {
  const double w = rng.uniform(5.0, 15.0), h = rng.uniform(5.0, 15.0);
  const double arm_x = rng.uniform(0.35, 0.65) * w, arm_y = rng.uniform(0.35, 0.65) * h;  // the arms' widths
  const double inset = chooseInset(rng, std::min(arm_x, arm_y));
  return {{{0, 0}, {w, 0}, {w, arm_y}, {arm_x, arm_y}, {arm_x, h}, {0, h}}, inset};
}

// A notch cut into the north side, between two arms.
Draft ushape(GeneratorRandom& rng) {
  const double w = rng.uniform(7.0, 15.0), h = rng.uniform(5.0, 15.0);
  const double arm = rng.uniform(0.25, 0.38) * w, base = rng.uniform(0.35, 0.6) * h;
  const double inset = chooseInset(rng, std::min(arm, base));
  return {{{0, 0}, {w, 0}, {w, h}, {w - arm, h}, {w - arm, base}, {arm, base}, {arm, h}, {0, h}}, inset};
}

// Long and narrow: the loop runs down one side and back up the other; the end walls lie beyond the URG's range.
Draft corridor(GeneratorRandom& rng) {
  const double length = rng.uniform(8.0, 30.0), width = rng.uniform(2.0, 3.0);
  return {rectangleVertices(0, 0, length, width), chooseInset(rng, width, 0.9)};
}

// A door (a gap) in an edge that lies on the bounding box, with a closet behind it out of the floor.
void addDoor(FloorLayout& layout, std::size_t edge_index, GeneratorRandom& rng) {
  const OutlineEdge& e = layout.outline.edges[edge_index];
  const double width = rng.uniform(0.8, 1.0);
  if (e.length_m < width + 2.6) return;
  const double s0 = rng.uniform(1.3, e.length_m - 1.3 - width);
  layout.doors[edge_index].push_back({s0, s0 + width});
  const double side = rng.uniform(0.2, 0.7), depth = rng.uniform(0.6, 1.5);
  const Vec2 a = e.at(s0 - side, 0), b = e.at(s0 - side, -depth), c = e.at(s0 + width + side, -depth),
             d = e.at(s0 + width + side, 0);
  layout.walls.push_back({a, b});
  layout.walls.push_back({b, c});
  layout.walls.push_back({c, d});
}

bool onBoundingBox(const FloorOutline& outline, const OutlineEdge& e) {
  double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
  for (Vec2 v : outline.vertices) {
    lo_x = std::min(lo_x, v.x_m), lo_y = std::min(lo_y, v.y_m);
    hi_x = std::max(hi_x, v.x_m), hi_y = std::max(hi_y, v.y_m);
  }
  const Vec2 m = e.at(e.length_m / 2, 0);
  const double eps = 1e-9;
  return std::abs(m.x_m - lo_x) < eps || std::abs(m.x_m - hi_x) < eps || std::abs(m.y_m - lo_y) < eps ||
         std::abs(m.y_m - hi_y) < eps;
}

// The outline's walls, split where doors are.
void addOutlineWalls(FloorLayout& layout) {
  for (std::size_t i = 0; i < layout.outline.edges.size(); ++i) {
    const OutlineEdge& e = layout.outline.edges[i];
    auto doors = layout.doors[i];
    std::sort(doors.begin(), doors.end(), [](Interval a, Interval b) { return a.lo_m < b.lo_m; });
    double s = 0.0;
    for (const Interval& d : doors) {
      layout.walls.push_back({e.at(s, 0), e.at(d.lo_m, 0)});
      s = d.hi_m;
    }
    layout.walls.push_back({e.at(s, 0), e.at(e.length_m, 0)});
  }
}

// One wall of the office's inner block, from a to b, with a door into each room it bounds.
void blockWall(FloorLayout& layout, Vec2 a, Vec2 b, const std::vector<double>& partitions_s, GeneratorRandom& rng) {
  const double len = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  const Vec2 u{(b.x_m - a.x_m) / len, (b.y_m - a.y_m) / len};
  auto at = [&](double s) { return Vec2{a.x_m + u.x_m * s, a.y_m + u.y_m * s}; };
  double s = 0.0;
  std::vector<double> cuts = partitions_s;
  cuts.push_back(len);
  double room_start = 0.0;
  for (double cut : cuts) {
    const double room_len = cut - room_start;
    if (room_len > 1.8) {
      const double door_w = 0.9, d0 = room_start + rng.uniform(0.4, room_len - door_w - 0.4);
      layout.walls.push_back({at(s), at(d0)});
      s = d0 + door_w;
    }
    room_start = cut;
  }
  layout.walls.push_back({at(s), at(len)});
}

// A building ring: the loop runs round a corridor whose inner side is a block of rooms with doors and desks.
void office(FloorLayout& layout, GeneratorRandom& rng) {
  const double w = rng.uniform(12.0, 30.0), h = rng.uniform(8.0, 20.0), corridor_m = rng.uniform(2.0, 3.0);
  const double inset = rng.uniform(kMinInset_m, corridor_m - 0.6);
  layout.outline = makeOutline(rectangleVertices(0, 0, w, h), inset);
  const double x0 = corridor_m, y0 = corridor_m, x1 = w - corridor_m, y1 = h - corridor_m;
  layout.keep_out.push_back(rectangleVertices(x0 - 0.05, y0 - 0.05, x1 + 0.05, y1 + 0.05));
  // Rooms: partitions across the block every 3-6 m; a spine along it when the block is deep enough.
  std::vector<double> partitions;
  for (double s = rng.uniform(3.0, 6.0); s < (x1 - x0) - 2.5; s += rng.uniform(3.0, 6.0)) partitions.push_back(s);
  const bool spine = y1 - y0 > 6.0;
  const double ym = (y0 + y1) / 2.0;
  for (double p : partitions) layout.walls.push_back({{x0 + p, y0}, {x0 + p, y1}});
  if (spine) layout.walls.push_back({{x0, ym}, {x1, ym}});
  blockWall(layout, {x0, y0}, {x1, y0}, partitions, rng);
  std::vector<double> reversed;
  for (double p : partitions) reversed.insert(reversed.begin(), (x1 - x0) - p);
  blockWall(layout, {x1, y1}, {x0, y1}, reversed, rng);
  const std::vector<double> across_spine = spine ? std::vector<double>{(y1 - y0) / 2.0} : std::vector<double>{};
  blockWall(layout, {x0, y1}, {x0, y0}, across_spine, rng);
  blockWall(layout, {x1, y0}, {x1, y1}, across_spine, rng);
  // A desk in the middle of each room row.
  partitions.insert(partitions.begin(), 0.0);
  partitions.push_back(x1 - x0);
  int desk = 0;
  for (std::size_t i = 0; i + 1 < partitions.size(); ++i) {
    const double cx = x0 + (partitions[i] + partitions[i + 1]) / 2.0;
    for (double cy : spine ? std::vector<double>{(y0 + ym) / 2, (ym + y1) / 2} : std::vector<double>{(y0 + y1) / 2}) {
      WorldObject o;
      o.name = "desk_" + std::to_string(desk++);
      o.centre = {cx + rng.uniform(-0.3, 0.3), cy + rng.uniform(-0.3, 0.3)};
      o.width_m = rng.uniform(0.8, 1.6);
      o.height_m = rng.uniform(0.5, 0.8);
      o.angle_rad = rng.chance(0.3) ? rng.uniform(-0.4, 0.4) : 0.0;
      layout.furniture.push_back(o);
    }
  }
}

WorldKind concreteKind(WorldKind kind, GeneratorRandom& rng) {
  if (kind != WorldKind::Mixed) return kind;
  constexpr WorldKind kinds[] = {WorldKind::Room, WorldKind::LShape, WorldKind::UShape, WorldKind::Corridor,
                                 WorldKind::Office};
  return kinds[rng.integer(0, 4)];
}

}  // namespace

FloorLayout makeFloorLayout(WorldKind kind, GeneratorRandom& rng) {
  FloorLayout layout;
  const bool mixed = kind == WorldKind::Mixed;
  layout.kind = concreteKind(kind, rng);
  layout.symmetric = layout.kind == WorldKind::Room && rng.chance(mixed ? 0.6 : 0.3);
  layout.clutter_density = rng.uniform(0.0, mixed ? 0.12 : 0.06);
  if (layout.kind == WorldKind::Office) {
    office(layout, rng);
    layout.clutter_density = 0.0;  // the rooms' desks are its clutter; the ring stays clear
  } else {
    const Draft d = layout.kind == WorldKind::Room     ? room(rng, layout.symmetric)
                    : layout.kind == WorldKind::LShape ? lshape(rng)
                    : layout.kind == WorldKind::UShape ? ushape(rng)
                                                       : corridor(rng);
    layout.outline = makeOutline(d.vertices, d.inset_m);
  }
  layout.doors.assign(layout.outline.edges.size(), {});
  const double door_chance = mixed ? 0.6 : 0.35;
  for (std::size_t i = 0; i < layout.outline.edges.size(); ++i)
    if (onBoundingBox(layout.outline, layout.outline.edges[i]) && rng.chance(door_chance)) addDoor(layout, i, rng);
  addOutlineWalls(layout);
  return layout;
}

}  // namespace slamr::sim
