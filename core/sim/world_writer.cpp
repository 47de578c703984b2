#include "core/sim/world_writer.h"

#include "core/sim/sim_text.h"

namespace slamr::sim {
namespace {

std::string numbers(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) out += " " + formatDouble(v);
  return out;
}

// Matte is the default and is not written, so a world without surfaces reads the same in either version.
std::string surfaceSuffix(Surface surface) {
  return surface == Surface::Matte ? std::string() : " " + std::string(surfaceName(surface));
}

std::string objectLine(const WorldObject& o) {
  if (o.shape == ShapeKind::Cylinder)
    return "cylinder " + quoteIfNeeded(o.name) + numbers({o.centre.x_m, o.centre.y_m, o.radius_m}) +
           surfaceSuffix(o.surface);
  return "box " + quoteIfNeeded(o.name) + numbers({o.centre.x_m, o.centre.y_m, o.width_m, o.height_m, o.angle_rad}) +
         surfaceSuffix(o.surface);
}

std::string tagLine(const WorldTag& t) {
  std::string line = "tag " + t.id + " " + quoteIfNeeded(t.object);
  // With an offset the label is always written (an empty one as ""), so the line has 6 tokens and
  // "tag ID obj dx dy" can never read back as a label.
  if (t.offset) return line + " " + quoteIfNeeded(t.label) + numbers({t.offset->x_m, t.offset->y_m});
  if (!t.label.empty()) line += " " + quoteIfNeeded(t.label);
  return line;
}

std::string moveLine(const ObjectMove& m) {
  std::string line = "move " + quoteIfNeeded(m.object) + numbers({m.centre.x_m, m.centre.y_m});
  if (m.angle_rad) line += numbers({*m.angle_rad});
  return line + " at" + numbers({m.at_s});
}

}  // namespace

std::string writeWorld(const World& world) {
  std::string out = "slamr-world " + std::to_string(World::kFormatVersion) + "\n";
  if (!world.name.empty()) out += "name " + quoteIfNeeded(world.name) + "\n";
  if (!world.description.empty()) out += "description " + quoteIfNeeded(world.description) + "\n";
  out += "start" + numbers({world.start.x_m, world.start.y_m, world.start.heading_rad}) + "\n";
  for (const Wall& w : world.walls) out += "wall" + numbers({w.a.x_m, w.a.y_m, w.b.x_m, w.b.y_m}) + surfaceSuffix(w.surface) + "\n";
  for (const WorldObject& o : world.objects) out += objectLine(o) + "\n";
  for (const WorldTag& t : world.tags) out += tagLine(t) + "\n";
  for (const ObjectMove& m : world.moves) out += moveLine(m) + "\n";
  return out;
}

}  // namespace slamr::sim
