#include "core/slam/free_space_contradiction.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace slamr {
namespace {

// A 2 m × 2 m map at 0.05 m: a wall along x = 1.0, open floor seen free left of it, an object's rim (partly free)
// at x = 0.3, and never-seen space right of the wall.
struct Room {
  GridSnapshot map;
  LikelihoodField field{0.05, 0.0, 0.0, 2.0, 2.0};
};

Room makeRoom() {
  Room room;
  GridSnapshot& map = room.map;
  map.width_cells = 40;
  map.height_cells = 40;
  map.cells.assign(40 * 40, GridSnapshot::kUnknown);
  std::vector<Point2f> wall;
  for (int row = 0; row < 40; ++row) {
    for (int col = 0; col < 20; ++col) map.cells[row * 40 + col] = GridSnapshot::kFree;
    map.cells[row * 40 + 6] = 55000;  // a rim: beams grazed past it, but it is not open floor
    map.cells[row * 40 + 20] = GridSnapshot::kOccupied;
    wall.push_back({1.025f, static_cast<float>(0.05 * row + 0.025)});
  }
  room.field.addPoints(Pose2D{}, wall, 0.05);
  return room;
}

TEST(FreeSpaceContradiction, OnlyHitsOnOpenFloorFarFromAnyWallCount) {
  const Room room = makeRoom();
  const Pose2D robot{0.0, 0.0, 0.0};
  EXPECT_EQ(contradictedHits(room.map, room.field, {{0.52f, 1.0f}, {0.62f, 0.4f}}, robot), 2);  // open floor
  EXPECT_EQ(contradictedHits(room.map, room.field, {{1.02f, 1.0f}, {0.98f, 0.3f}}, robot), 0);  // on the wall
  EXPECT_EQ(contradictedHits(room.map, room.field, {{0.96f, 1.0f}}, robot), 0);  // free cell, but a near miss
  EXPECT_EQ(contradictedHits(room.map, room.field, {{1.6f, 1.0f}}, robot), 0);   // never seen
  EXPECT_EQ(contradictedHits(room.map, room.field, {{0.32f, 1.0f}}, robot), 0);  // the rim
  EXPECT_EQ(contradictedHits(room.map, room.field, {{-0.5f, 1.0f}}, robot), 0);  // off the map
}

TEST(FreeSpaceContradiction, ThePoseMovesTheHits) {
  const Room room = makeRoom();
  const std::vector<Point2f> hits{{0.5f, 0.0f}};                                 // half a metre ahead
  EXPECT_EQ(contradictedHits(room.map, room.field, hits, {0.52, 1.0, 0.0}), 0);  // onto the wall
  EXPECT_EQ(contradictedHits(room.map, room.field, hits, {0.0, 1.0, 0.0}), 1);   // onto open floor
}

TEST(FreeSpaceContradiction, ARimCountsOnlyBelowItsFreeness) {
  const Room room = makeRoom();
  ContradictionOptions loose;
  loose.free_fraction = 0.5;
  EXPECT_EQ(contradictedHits(room.map, room.field, {{0.32f, 1.0f}}, {}, loose), 1);
  EXPECT_TRUE(seenFree(room.map, 6, 10));
  EXPECT_FALSE(seenFree(room.map, 30, 10));
}

}  // namespace
}  // namespace slamr
