#pragma once
// Fills a generated floor plan: objects along the walls on the loop's right (against the wall, standing
// free, in corners; boxes and cylinders of many sizes, some dark or shiny), RFID tags on the faces the reader
// passes, and clutter inside the loop kept clear of it.
#include <cstdint>
#include <optional>

#include "core/sim/generated_layout.h"
#include "core/sim/world.h"

namespace slamr::sim {

inline constexpr double kGeneratedFaceToPath_m = 0.32;  // tagged faces from the loop, as in the shipped worlds

// Adds objects and up to tag_target tags (fewer when the walls have no room) to world. tag_seed names the tags.
// Returns where along the first wall (s) a tag stands, when one does: the drive starts and ends beside it, so the
// reader reads it at the start and again at the end, and the tag can close the loop.
std::optional<double> placeWallObjects(const FloorLayout& layout, GeneratorRandom& rng, int tag_target,
                                       std::uint64_t tag_seed, World& world);

// Adds clutter inside the loop, at least 0.55 m (body radius and a margin) from it.
void placeClutter(const FloorLayout& layout, GeneratorRandom& rng, World& world);

}  // namespace slamr::sim
