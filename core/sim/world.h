#pragma once
// The simulator's 2D world: walls, objects (boxes, cylinders such as plant pots), RFID tags stuck on objects,
// and the robot's start pose. Plain data; the text format is in docs/world_format.md.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/pose2d.h"

namespace slamr::sim {

struct Vec2 {
  double x_m = 0.0;
  double y_m = 0.0;
  bool operator==(const Vec2&) const = default;
};

// How a face returns the laser: matte (white paint, wood) always does; a dark face (black plastic, dark
// fabric) returns too little light at range, a shiny one (metal, glass) mirrors the beam away at a slant.
// Only the URG's surface dropouts read it (UrgOptions::surface_dropouts); world format version 2.
enum class Surface { Matte, Dark, Shiny };

struct Wall {
  Vec2 a;
  Vec2 b;
  Surface surface = Surface::Matte;
  bool operator==(const Wall&) const = default;
};

enum class ShapeKind { Box, Cylinder };

struct WorldObject {
  std::string name;  // unique within the world; tags refer to it
  ShapeKind shape = ShapeKind::Box;
  Vec2 centre;
  double width_m = 0.0;   // box: extent along its own x axis
  double height_m = 0.0;  // box: extent along its own y axis
  double angle_rad = 0.0; // box: rotation of its x axis, counter-clockwise
  double radius_m = 0.0;  // cylinder
  Surface surface = Surface::Matte;
  bool operator==(const WorldObject&) const = default;
};

struct WorldTag {
  std::string id;      // 10 upper-case hex digits, as the ID-12 reports it
  std::string object;  // name of the object it is stuck on
  std::string label;   // suggested name for the tag table ("planta", "3"); may be empty
  std::optional<Vec2> offset;  // tag position in the object's frame; none = centre of the object's +x face
  bool operator==(const WorldTag&) const = default;
};

// A semi-dynamic object: at sim time at_s the object (and the tags stuck on it) is carried to centre, turned to
// angle_rad when one is given (a box; a cylinder has no angle). World format version 3.
struct ObjectMove {
  std::string object;
  Vec2 centre;
  std::optional<double> angle_rad;
  double at_s = 0.0;
  bool operator==(const ObjectMove&) const = default;
};

struct World {
  static constexpr int kFormatVersion = 3;  // 2 added the surface words, 3 the move lines (docs/world_format.md)
  static constexpr int kOldestReadableVersion = 1;  // each older version is the newer one without its additions
  std::string name;
  std::string description;
  Pose2D start;
  std::vector<Wall> walls;
  std::vector<WorldObject> objects;
  std::vector<WorldTag> tags;
  std::vector<ObjectMove> moves;  // in file order; the runner applies each when its time comes
  bool operator==(const World&) const = default;
};

// "matte", "dark", "shiny" as the world format writes them.
std::string_view surfaceName(Surface surface);
std::optional<Surface> surfaceFromName(std::string_view name);

const WorldObject* findObject(const World& world, std::string_view name);

// Carries the move's object to its new place (false when the world has no such object).
bool applyMove(World& world, const ObjectMove& move);

// Where a tag sits in the world frame; nullopt when its object does not exist.
std::optional<Vec2> tagPosition(const World& world, const WorldTag& tag);

// The tag's offset in its object's frame once the default (+x face centre) is applied.
Vec2 tagOffset(const WorldObject& object, const WorldTag& tag);

}  // namespace slamr::sim
