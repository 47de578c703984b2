#pragma once
// The world generator's floor plans, one per kind: the outline the drive loop follows (its walls on the robot's
// right), doors with closets behind them, and what stands apart from the outline (an office's inner block of
// rooms and their desks). Objects along the walls and clutter are placed afterwards (object_placer.h).
#include <utility>
#include <vector>

#include "core/sim/floor_outline.h"
#include "core/sim/generator_random.h"
#include "core/sim/world.h"

namespace slamr::sim {

enum class WorldKind { Room, LShape, UShape, Corridor, Office, Mixed };

struct Interval {
  double lo_m = 0.0;
  double hi_m = 0.0;
};

struct FloorLayout {
  WorldKind kind = WorldKind::Room;  // never Mixed: the kind actually drawn
  FloorOutline outline;
  std::vector<Wall> walls;
  std::vector<std::vector<Interval>> doors;  // per outline edge, in s: no object may stand there
  std::vector<WorldObject> furniture;        // untagged, off the loop (an office's desks)
  std::vector<std::vector<Vec2>> keep_out;   // polygons clutter must stay out of (the office's inner block)
  bool symmetric = false;                    // near-symmetric: the same objects on every leg
  double clutter_density = 0.0;              // clutter objects per square metre inside the loop
};

// rng decides sizes, doors and options; kind Mixed picks one of the others and turns the options up.
FloorLayout makeFloorLayout(WorldKind kind, GeneratorRandom& rng);

}  // namespace slamr::sim
