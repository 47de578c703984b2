#include "core/sim/world.h"

#include <cmath>

namespace slamr::sim {

std::string_view surfaceName(Surface surface) {
  switch (surface) {
    case Surface::Dark: return "dark";
    case Surface::Shiny: return "shiny";
    case Surface::Matte: break;
  }
  return "matte";
}

std::optional<Surface> surfaceFromName(std::string_view name) {
  for (Surface s : {Surface::Matte, Surface::Dark, Surface::Shiny})
    if (surfaceName(s) == name) return s;
  return std::nullopt;
}

const WorldObject* findObject(const World& world, std::string_view name) {
  for (const WorldObject& object : world.objects)
    if (object.name == name) return &object;
  return nullptr;
}

bool applyMove(World& world, const ObjectMove& move) {
  for (WorldObject& object : world.objects) {
    if (object.name != move.object) continue;
    object.centre = move.centre;
    if (move.angle_rad && object.shape == ShapeKind::Box) object.angle_rad = *move.angle_rad;
    return true;
  }
  return false;
}

Vec2 tagOffset(const WorldObject& object, const WorldTag& tag) {
  if (tag.offset) return *tag.offset;
  const double half = object.shape == ShapeKind::Box ? object.width_m / 2.0 : object.radius_m;
  return {half, 0.0};
}

std::optional<Vec2> tagPosition(const World& world, const WorldTag& tag) {
  const WorldObject* object = findObject(world, tag.object);
  if (!object) return std::nullopt;
  const Vec2 offset = tagOffset(*object, tag);
  const double angle = object->shape == ShapeKind::Box ? object->angle_rad : 0.0;
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec2{object->centre.x_m + c * offset.x_m - s * offset.y_m,
              object->centre.y_m + s * offset.x_m + c * offset.y_m};
}

}  // namespace slamr::sim
