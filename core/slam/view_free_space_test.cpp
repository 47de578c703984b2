#include "core/slam/view_free_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace slamr {
namespace {

// A laser 0.16 m ahead of the robot's centre sees a wall across its path at x = 3 m (robot frame), from y = -2 to 2,
// one hit every 0.25° as the URG's beams would land.
std::vector<Point2f> wallAcross(const Pose2D& laser) {
  std::vector<Point2f> hits;
  const double wall_x = 3.0 - laser.x_m;
  for (double b = -0.58; b <= 0.58; b += 0.25 * 3.14159265358979323846 / 180.0) {
    const double r = wall_x / std::cos(b);
    hits.push_back({static_cast<float>(laser.x_m + r * std::cos(b)), static_cast<float>(r * std::sin(b))});
  }
  return hits;
}

TEST(ViewFreeSpace, FloorBeforeTheWallWasSeenThrough) {
  const Pose2D laser{0.16, 0.0, 0.0};
  const ViewFreeSpace view(wallAcross(laser), laser);
  EXPECT_TRUE(view.sawThrough(1.5, 0.0));
  EXPECT_TRUE(view.sawThrough(2.7, 1.0));
}

TEST(ViewFreeSpace, TheWallItselfAndWhatLiesBehindItAreNot) {
  const Pose2D laser{0.16, 0.0, 0.0};
  const ViewFreeSpace view(wallAcross(laser), laser);
  EXPECT_FALSE(view.sawThrough(2.95, 0.0));  // within the margin of the hit: the wall's own blur
  EXPECT_FALSE(view.sawThrough(3.5, 0.0));   // behind the wall: never seen
}

TEST(ViewFreeSpace, BearingsWithoutHitsSawNothing) {
  const Pose2D laser{0.16, 0.0, 0.0};
  const ViewFreeSpace view(wallAcross(laser), laser);
  EXPECT_FALSE(view.sawThrough(-1.0, 0.0));  // behind the laser
  EXPECT_FALSE(view.sawThrough(0.5, 2.0));   // beside it, beyond the wall's bearings
  EXPECT_FALSE(view.sawThrough(0.2, 0.0));   // at the laser itself
}

// The rays start at the laser, not at the robot's centre: a point in front of the wall as the centre would see it
// lies outside the bearings the laser, nearer the wall, saw it on.
TEST(ViewFreeSpace, RaysStartAtTheLaserMount) {
  const Pose2D laser{1.0, 0.0, 0.0};
  std::vector<Point2f> hits;
  for (double y = -0.5; y <= 0.5; y += 0.01) hits.push_back({2.0f, static_cast<float>(y)});  // 1 m before the laser
  const ViewFreeSpace from_laser(hits, laser);
  const ViewFreeSpace from_centre(hits, Pose2D{});
  EXPECT_TRUE(from_laser.sawThrough(1.6, 0.1));
  EXPECT_FALSE(from_laser.sawThrough(1.5, 0.3));  // 31° off the laser's axis; the wall spans 27° each side
  EXPECT_TRUE(from_centre.sawThrough(1.5, 0.3));  // 11° off the centre's: inside the 14° it would span
}

}  // namespace
}  // namespace slamr
