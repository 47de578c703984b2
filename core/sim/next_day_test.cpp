// A world's second state: the walls stay, tagged objects moved 0.5-2 m along their tagged face, one object gone
// and one new, the same drive still valid; the same seed gives the same second state.
#include "core/sim/next_day.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/world_generator.h"
#include "core/sim/world_validator.h"
#include "core/sim/world_writer.h"

namespace slamr::sim {
namespace {

GeneratedWorld roomWithTags() {
  for (std::uint64_t seed = 3;; ++seed) {
    auto g = generateWorld(seed, WorldKind::Room);
    if (g && g->world.tags.size() >= 3) return *g;
  }
}

TEST(NextDay, MovesTaggedObjectsWithinTheRangeAndKeepsTheWalls) {
  const GeneratedWorld day1 = roomWithTags();
  auto next = makeNextDay(day1.world, day1.drive, 5, NextDayOptions{.moved = 2});
  ASSERT_TRUE(next) << next.error().message;
  EXPECT_EQ(next->world.walls, day1.world.walls);
  ASSERT_EQ(next->moved.size(), 2u);
  for (const ObjectMove& m : next->moved) {
    const WorldObject* before = findObject(day1.world, m.object);
    const WorldObject* after = findObject(next->world, m.object);
    ASSERT_TRUE(before && after);
    const double shift = std::hypot(after->centre.x_m - before->centre.x_m, after->centre.y_m - before->centre.y_m);
    EXPECT_GE(shift, 0.5 - 1e-3);
    EXPECT_LE(shift, 2.0 + 1e-3);
  }
  EXPECT_FALSE(next->removed.empty());
  EXPECT_FALSE(findObject(next->world, next->removed));
  EXPECT_TRUE(findObject(next->world, next->added));
  EXPECT_TRUE(validateWorld(next->world, day1.drive).ok());
}

TEST(NextDay, TheSameSeedGivesTheSameSecondState) {
  const GeneratedWorld day1 = roomWithTags();
  auto a = makeNextDay(day1.world, day1.drive, 9);
  auto b = makeNextDay(day1.world, day1.drive, 9);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(writeWorld(a->world), writeWorld(b->world));
}

TEST(NextDay, MovesDuringTheRunAreMoveLinesOnTheFirstState) {
  const GeneratedWorld day1 = roomWithTags();
  auto next = makeNextDay(day1.world, day1.drive, 5);
  ASSERT_TRUE(next);
  const World moving = withMovesDuringRun(day1.world, *next, 30.0);
  EXPECT_EQ(moving.objects, day1.world.objects);
  ASSERT_EQ(moving.moves.size(), next->moved.size());
  EXPECT_DOUBLE_EQ(moving.moves[0].at_s, 30.0);
  EXPECT_EQ(moving.moves[0].centre, next->moved[0].centre);
}

}  // namespace
}  // namespace slamr::sim
