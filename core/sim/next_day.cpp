#include "core/sim/next_day.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/generator_random.h"
#include "core/sim/world_geometry.h"
#include "core/sim/world_validator.h"

namespace slamr::sim {
namespace {

// Along the tagged face, in the world frame. A box's tag may sit anywhere on a face (not at its middle): the
// face is the side the offset reaches relatively furthest towards; a cylinder's face is radial.
Vec2 alongTaggedFace(const WorldObject& object, const WorldTag& tag) {
  const Vec2 offset = tagOffset(object, tag);
  double normal = std::atan2(offset.y_m, offset.x_m);
  if (object.shape == ShapeKind::Box) {
    const bool x_face = std::abs(offset.x_m) * object.height_m >= std::abs(offset.y_m) * object.width_m;
    normal = object.angle_rad + (x_face ? (offset.x_m >= 0 ? 0.0 : 3.141592653589793)
                                        : (offset.y_m >= 0 ? 1.5707963267948966 : -1.5707963267948966));
  }
  return {-std::sin(normal), std::cos(normal)};
}

// Points round the object's outline at centre (a box's edges, a cylinder's rim), every few centimetres.
std::vector<Vec2> outline(const WorldObject& o, Vec2 centre) {
  std::vector<Vec2> out;
  constexpr int kSteps = 24;
  const double c = std::cos(o.angle_rad), s = std::sin(o.angle_rad);
  for (int k = 0; k < kSteps; ++k) {
    const double u = 2.0 * 3.141592653589793 * k / kSteps;
    if (o.shape == ShapeKind::Cylinder) {
      out.push_back({centre.x_m + o.radius_m * std::cos(u), centre.y_m + o.radius_m * std::sin(u)});
      continue;
    }
    // The square's rim stretched to the box: max-norm circle, so points spread round all four edges.
    const double dx = std::cos(u), dy = std::sin(u), m = std::max(std::abs(dx), std::abs(dy));
    const double lx = 0.5 * o.width_m * dx / m, ly = 0.5 * o.height_m * dy / m;
    out.push_back({centre.x_m + c * lx - s * ly, centre.y_m + s * lx + c * ly});
  }
  return out;
}

double outlineClearance_m(const WorldGeometry& geometry, const WorldObject& o, Vec2 centre) {
  double least = std::numeric_limits<double>::infinity();
  for (Vec2 p : outline(o, centre)) least = std::min(least, geometry.clearance_m(p));
  return least;
}

// The new place is free (its outline as clear of the rest as the old one was, up to clearance_m: an object
// against a wall may stay against it) and enclosed (a beam in each of eight directions meets something).
bool placeIsFree(const World& others, const WorldObject& object, Vec2 centre, double clearance_m) {
  const WorldGeometry geometry(others);
  const double needed = std::min(clearance_m, outlineClearance_m(geometry, object, object.centre) - 1e-3);
  if (geometry.clearance_m(centre) <= 0.0 || outlineClearance_m(geometry, object, centre) < needed) return false;
  for (int k = 0; k < 8; ++k)
    if (!geometry.castRay(centre, k * 0.7853981633974483, 50.0).hit) return false;
  return true;
}

std::vector<std::size_t> taggedObjects(const World& world) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < world.objects.size(); ++i)
    for (const WorldTag& t : world.tags)
      if (t.object == world.objects[i].name && std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
  return out;
}

double mm(double v) { return std::round(v * 1000.0) / 1000.0 + 0.0; }

// Moves `count` tagged objects in place; false when one found no free place.
bool moveSome(World& world, GeneratorRandom& rng, const NextDayOptions& options, std::vector<ObjectMove>& moved) {
  std::vector<std::size_t> tagged = taggedObjects(world);
  for (int k = 0; k < options.moved && !tagged.empty(); ++k) {
    const std::size_t pick = static_cast<std::size_t>(rng.integer(0, static_cast<int>(tagged.size()) - 1));
    const std::size_t index = tagged[pick];
    tagged.erase(tagged.begin() + static_cast<std::ptrdiff_t>(pick));
    const WorldObject object = world.objects[index];
    World others = world;
    others.objects.erase(others.objects.begin() + static_cast<std::ptrdiff_t>(index));
    const WorldTag& tag =
        *std::find_if(world.tags.begin(), world.tags.end(), [&](const WorldTag& t) { return t.object == object.name; });
    const Vec2 along = alongTaggedFace(object, tag);
    const double shift = rng.uniform(options.min_shift_m, options.max_shift_m) * (rng.chance(0.5) ? 1.0 : -1.0);
    const Vec2 centre{mm(object.centre.x_m + shift * along.x_m), mm(object.centre.y_m + shift * along.y_m)};
    if (!placeIsFree(others, object, centre, options.clearance_m)) return false;
    ObjectMove m{object.name, centre, std::nullopt, 0.0};
    applyMove(world, m);
    moved.push_back(std::move(m));
  }
  return static_cast<int>(moved.size()) == std::min<int>(options.moved, static_cast<int>(taggedObjects(world).size()));
}

// One object not moved goes; a new cylinder (untagged) stands where it stood.
void swapOne(World& world, GeneratorRandom& rng, const std::vector<ObjectMove>& moved, NextDay& out) {
  std::vector<std::size_t> spare;
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const bool was_moved =
        std::any_of(moved.begin(), moved.end(), [&](const ObjectMove& m) { return m.object == world.objects[i].name; });
    if (!was_moved) spare.push_back(i);
  }
  if (spare.empty()) return;
  const std::size_t index = spare[static_cast<std::size_t>(rng.integer(0, static_cast<int>(spare.size()) - 1))];
  const WorldObject gone = world.objects[index];
  world.objects.erase(world.objects.begin() + static_cast<std::ptrdiff_t>(index));
  std::erase_if(world.tags, [&](const WorldTag& t) { return t.object == gone.name; });
  WorldObject added;
  added.name = "new_" + gone.name;
  added.shape = ShapeKind::Cylinder;
  added.centre = gone.centre;
  added.radius_m = mm(std::min(0.15, 0.5 * (gone.shape == ShapeKind::Box ? std::min(gone.width_m, gone.height_m)
                                                                         : 2.0 * gone.radius_m)));
  world.objects.push_back(added);
  out.removed = gone.name;
  out.added = added.name;
}

}  // namespace

Result<NextDay> makeNextDay(const World& day1, const DriveScript& drive, std::uint64_t seed,
                            const NextDayOptions& options) {
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    GeneratorRandom rng(mixSeed(seed, static_cast<std::uint64_t>(attempt) + 1000));
    NextDay next;
    next.world = day1;
    next.world.moves.clear();
    if (!moveSome(next.world, rng, options, next.moved)) continue;
    swapOne(next.world, rng, next.moved, next);
    if (!validateWorld(next.world, drive).ok()) continue;
    next.world.name = day1.name + "_day2";
    next.world.description = day1.description + "; the next day: " + std::to_string(next.moved.size()) + " moved, '" +
                             next.removed + "' gone, '" + next.added + "' new";
    return next;
  }
  return makeError("next day of world '" + day1.name + "': no valid second state with " +
                   std::to_string(options.moved) + " moved objects in " + std::to_string(options.max_attempts) +
                   " attempts");
}

World withMovesDuringRun(const World& day1, const NextDay& next, double at_s) {
  World w = day1;
  w.name = day1.name + "_moving";
  for (ObjectMove m : next.moved) {
    m.at_s = at_s;
    w.moves.push_back(std::move(m));
  }
  return w;
}

}  // namespace slamr::sim
