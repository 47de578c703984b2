// The validator: a good world passes; a drive into a box, a tag the reader never reaches and a room too big
// for the laser are each caught.
#include "core/sim/world_validator.h"

#include <gtest/gtest.h>

#include "core/sim/world_catalog.h"
#include "core/sim/world_generator.h"

namespace slamr::sim {
namespace {

TEST(WorldValidator, TheShippedTaggedRoomPassesExceptItsHiddenTag) {
  auto world = loadWorldByName("square_8_objects");
  auto drive = loadDriveByName("square_8_objects");
  ASSERT_TRUE(world && drive);
  const ValidationReport r = validateWorld(*world, *drive);
  EXPECT_TRUE(r.finished);
  EXPECT_TRUE(r.collisionFree()) << r.summary();
  EXPECT_TRUE(r.scansHit()) << r.summary();
  EXPECT_TRUE(r.closed()) << r.summary();
  // Tag 8 faces the wall on purpose (the paper read 7 of 8): the validator must say so.
  EXPECT_FALSE(r.tagsReadable());
  int unread = 0;
  for (const TagCheck& t : r.tags) unread += !t.read;
  EXPECT_EQ(unread, 1);
  EXPECT_NE(r.summary().find("0C000621AC"), std::string::npos);
}

TEST(WorldValidator, CatchesADriveIntoAnObject) {
  WorldCandidate c = generateCandidate(3, WorldKind::Room);
  ASSERT_TRUE(validateWorld(c.world, c.drive).ok());
  // A pillar on the first leg, just ahead of the start.
  WorldObject pillar;
  pillar.name = "pillar";
  pillar.shape = ShapeKind::Cylinder;
  pillar.radius_m = 0.2;
  pillar.centre = {c.world.start.x_m + 1.0 * std::cos(c.world.start.heading_rad),
                   c.world.start.y_m + 1.0 * std::sin(c.world.start.heading_rad)};
  c.world.objects.push_back(pillar);
  const ValidationReport r = validateWorld(c.world, c.drive, ValidationOptions{.max_time_s = 200.0});
  EXPECT_FALSE(r.collisionFree());
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.summary().find("collision-free: NO"), std::string::npos);
}

TEST(WorldValidator, CatchesAnUnreadableTag) {
  for (std::uint64_t seed = 1; seed < 30; ++seed) {
    WorldCandidate c = generateCandidate(seed, WorldKind::Room);
    if (c.world.tags.empty() || !validateWorld(c.world, c.drive).ok()) continue;
    // The same tag moved to its object's far side, which faces the wall.
    WorldTag& tag = c.world.tags.front();
    tag.offset = Vec2{-tag.offset->x_m, -tag.offset->y_m};
    const ValidationReport r = validateWorld(c.world, c.drive);
    EXPECT_TRUE(r.collisionFree());
    EXPECT_FALSE(r.tagsReadable());
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.summary().find(tag.id), std::string::npos);
    return;
  }
  FAIL() << "no tagged room among seeds 1-29";
}

TEST(WorldValidator, CatchesScansWithoutHits) {
  World w;  // one short wall in an open field: most scans see nothing
  w.walls = {{{0, -1}, {0, 1}}};
  w.start = Pose2D{1, 0, 0};
  DriveScript d;
  d.steps = {{DriveStepKind::Goto, 3, 0}, {DriveStepKind::Goto, 1, 0}};
  const ValidationReport r = validateWorld(w, d);
  EXPECT_TRUE(r.collisionFree());
  EXPECT_FALSE(r.scansHit());
}

}  // namespace
}  // namespace slamr::sim
