// The Relocaliser on an analytic room (core/slam/testing/synthetic_room.h): the saved map holds the room, the robot
// stands in it among chairs the saved run never saw, so half its hits fall where the map has no wall. The
// submap search must still take the right place (its score is about half) and must not take a map of another room.
#include "core/slam/relocaliser.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

// The saved map: the room's walls occupied, the rest of the room free, outside unknown, 5 cm cells.
GridSnapshot rasterise(const std::vector<testing::Segment>& walls) {
  GridSnapshot map;
  map.resolution_m = 0.05;
  map.origin_x_m = -3.5;
  map.origin_y_m = -2.5;
  map.width_cells = 160;
  map.height_cells = 120;
  map.cells.assign(static_cast<std::size_t>(map.width_cells * map.height_cells), GridSnapshot::kUnknown);
  std::uint16_t outside = 0;  // walls beyond the map's extent are clipped
  auto cell = [&](double x, double y) -> std::uint16_t& {
    const int col = static_cast<int>(std::floor((x - map.origin_x_m) / map.resolution_m));
    const int row = static_cast<int>(std::floor((y - map.origin_y_m) / map.resolution_m));
    if (col < 0 || row < 0 || col >= map.width_cells || row >= map.height_cells) return outside;
    return map.cells[static_cast<std::size_t>(row * map.width_cells + col)];
  };
  for (double y = -1.95; y < 2.95; y += 0.05)
    for (double x = -2.95; x < 3.95; x += 0.05) cell(x, y) = GridSnapshot::kFree;
  for (const testing::Segment& w : walls) {
    const double length = std::hypot(w.x2 - w.x1, w.y2 - w.y1);
    for (double t = 0.0; t <= length; t += 0.01)
      cell(w.x1 + (w.x2 - w.x1) * t / length, w.y1 + (w.y2 - w.y1) * t / length) = GridSnapshot::kOccupied;
  }
  return map;
}

// Two seconds standing still at robot_pose (odometry at the origin): one search, at the first scan.
Relocalisation standAndLocalise(const GridSnapshot& saved, const std::vector<testing::Segment>& seen,
                                const Pose2D& robot_pose, const RelocaliserOptions& options) {
  Relocaliser relocaliser(saved, {}, SlamOptions{}, options);
  for (int k = 0; k < 20 && !relocaliser.decided(); ++k)
    relocaliser.push(testing::scanFrom(seen, robot_pose, 0.1 * k, Pose2D{}));
  relocaliser.finish();
  return relocaliser.result();
}

const Pose2D kStandingAt{-1.2, 1.4, 0.3};

// The analytic room made clearly one-sided (its two pillars alone leave a half turn fitting 95 % as well): a block
// in one corner and a cupboard along the west wall. Both are in the saved map.
std::vector<testing::Segment> savedRoom() {
  std::vector<testing::Segment> walls = testing::syntheticRoom();
  testing::addBox(walls, 3.3, 2.3, 0.7, 0.7);
  testing::addBox(walls, -2.6, -1.0, 0.4, 1.0);
  return walls;
}

// The room as the robot sees it now: a ring of chairs' legs round it, which the saved run never saw, hides about
// half of the walls; the room shows through the gaps.
std::vector<testing::Segment> roomWithChairs() {
  std::vector<testing::Segment> walls = savedRoom();
  constexpr int kLegs = 18;
  for (int k = 0; k < kLegs; ++k) {
    const double a = 2.0 * 3.141592653589793 * k / kLegs;
    testing::addBox(walls, kStandingAt.x_m + 0.7 * std::cos(a), kStandingAt.y_m + 0.7 * std::sin(a), 0.06, 0.06);
  }
  return walls;
}

TEST(RelocaliserSubmap, AcceptsTheRightPlaceWhenHalfTheHitsAreOfSurfacesTheSavedMapNeverSaw) {
  const Relocalisation found =
      standAndLocalise(rasterise(savedRoom()), roomWithChairs(), kStandingAt, RelocaliserOptions{});
  ASSERT_EQ(found.state, RelocaliserState::kLocalised) << found.describe();
  EXPECT_LT(found.last.score, GlobalLocalizerOptions{}.min_score);  // one scan's threshold would have refused it
  EXPECT_NEAR(found.start_map.x_m, kStandingAt.x_m, 0.1);
  EXPECT_NEAR(found.start_map.y_m, kStandingAt.y_m, 0.1);
  EXPECT_NEAR(normalizeAngle(found.start_map.heading_rad - kStandingAt.heading_rad), 0.0, 0.05);
}

TEST(RelocaliserSubmap, AMapOfAnotherRoomIsStillRefused) {
  std::vector<testing::Segment> other = testing::ringCorridor();
  testing::addBox(other, 4.5, -2.8, 0.4, 0.3);
  GridSnapshot saved = rasterise({});  // the same extent, free inside...
  const GridSnapshot walls = rasterise(other);
  for (std::size_t i = 0; i < saved.cells.size(); ++i)  // ...with the corridor's walls clipped to it
    if (walls.cells[i] == GridSnapshot::kOccupied) saved.cells[i] = GridSnapshot::kOccupied;
  const Relocalisation found = standAndLocalise(saved, roomWithChairs(), kStandingAt, RelocaliserOptions{});
  EXPECT_EQ(found.state, RelocaliserState::kFailed) << found.describe();
}

}  // namespace
}  // namespace slamr
