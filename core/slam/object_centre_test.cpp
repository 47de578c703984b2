#include "core/slam/object_centre.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace slamr {
namespace {

class ObjectCentreTest : public ::testing::Test {
 protected:
  OccupancyGrid grid{0.02, 6.0, 0.0, 0.0};

  void mark(double x_m, double y_m) {
    const int col = static_cast<int>(grid.cellX(x_m)), row = static_cast<int>(grid.cellY(y_m));
    if (grid.contains(col, row)) grid.at(col, row) = OccupancyGrid::kObstacle;
  }
  // The outline of an arc of a circle, as the laser sees a plant pot from one side.
  void arc(double cx, double cy, double r, double from_rad, double to_rad) {
    for (double a = from_rad; a <= to_rad; a += 0.01) mark(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  // Three faces of a box (the fourth, far from the robot, unseen).
  void boxU(double cx, double cy, double w, double h) {
    for (double x = cx - w / 2; x <= cx + w / 2; x += 0.005) mark(x, cy - h / 2);
    for (double y = cy - h / 2; y <= cy + h / 2; y += 0.005) {
      mark(cx - w / 2, y);
      mark(cx + w / 2, y);
    }
  }
  void segment(double x0, double y0, double x1, double y1) {
    const double n = std::ceil(std::hypot(x1 - x0, y1 - y0) / 0.005);
    for (double i = 0; i <= n; ++i) mark(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n);
  }
  // A box standing against the wall y = wall_y (its back on the wall), seen from the room (y below): its front
  // face and both sides, and the wall on either side of it but not behind it.
  void cabinet(double x0, double x1, double front_y, double wall_y) {
    segment(x0, front_y, x1, front_y);
    segment(x0, front_y, x0, wall_y);
    segment(x1, front_y, x1, wall_y);
  }
  void wallWithGap(double y, double gap_x0, double gap_x1) {
    segment(-2.8, y, gap_x0, y);
    segment(gap_x1, y, 2.8, y);
  }
  static constexpr double kFacingUp = std::numbers::pi / 2.0;
};

// The cabinet merges with the wall in one blob; the label still goes to the middle of its footprint, between its
// front face and the wall, and half way along it (not at the tag, which is near one end).
TEST_F(ObjectCentreTest, BoxAgainstAWallIsCentredBetweenItsFrontFaceAndTheWall) {
  wallWithGap(1.0, -0.3, 0.5);
  cabinet(-0.3, 0.5, 0.6, 1.0);
  const auto c = findObjectCentre(grid, 0.3, 0.57, ObjectCentreOptions{}, Pose2D{0.3, 0.5, kFacingUp});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->x_m, 0.1, 0.02);
  EXPECT_NEAR(c->y_m, 0.8, 0.02);
}

// Longer than any bounded object: the extent along the wall comes from the protrusion, not a radius.
TEST_F(ObjectCentreTest, LongCabinetAgainstAWallIsCentredOnItsWholeLength) {
  wallWithGap(1.0, -1.6, 0.4);
  cabinet(-1.6, 0.4, 0.6, 1.0);
  const auto c = findObjectCentre(grid, 0.2, 0.57, ObjectCentreOptions{}, Pose2D{0.2, 0.5, kFacingUp});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->x_m, -0.6, 0.02);
  EXPECT_NEAR(c->y_m, 0.8, 0.02);
}

// A corner cabinet: its back on one wall, one side on the other; only its front face and free side stand out.
TEST_F(ObjectCentreTest, CornerCabinetIsCentredBetweenBothWalls) {
  segment(-1.5, 1.0, 2.8, 1.0);    // the back wall, hidden behind the cabinet from x = -1.5 to 0.3
  segment(-1.5, -2.0, -1.5, 1.0);  // the side wall
  cabinet(-1.5, 0.3, 0.6, 1.0);
  const auto c = findObjectCentre(grid, 0.0, 0.57, ObjectCentreOptions{}, Pose2D{0.0, 0.5, kFacingUp});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->x_m, -0.6, 0.02);
  EXPECT_NEAR(c->y_m, 0.8, 0.02);
}

// Nothing stands out of the wall where the tag is (the tag was read off the wall itself): no object, even with
// the reader's side known.
TEST_F(ObjectCentreTest, WallSeenFromTheReaderIsNotAnObject) {
  for (double x = -2.5; x <= 2.5; x += 0.01) mark(x, 1.0);
  cabinet(1.2, 1.8, 0.6, 1.0);  // another object further along the same wall
  EXPECT_FALSE(findObjectCentre(grid, 0.0, 0.93, ObjectCentreOptions{}, Pose2D{0.0, 0.85, kFacingUp}));
}

TEST_F(ObjectCentreTest, PlantPotSeenFromOneSideIsFittedAsACircle) {
  arc(1.0, 1.2, 0.2, -std::numbers::pi, 0.0);  // the lower half, towards the robot
  const auto c = findObjectCentre(grid, 1.0, 0.95, ObjectCentreOptions{});
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->circular);
  EXPECT_NEAR(c->x_m, 1.0, 0.02);
  EXPECT_NEAR(c->y_m, 1.2, 0.02);
}

TEST_F(ObjectCentreTest, BoxWithThreeVisibleFacesIsFittedAsARectangle) {
  boxU(-1.0, 0.5, 0.5, 0.36);
  const auto c = findObjectCentre(grid, -1.0, 0.25, ObjectCentreOptions{});
  ASSERT_TRUE(c);
  EXPECT_FALSE(c->circular);
  EXPECT_NEAR(c->x_m, -1.0, 0.02);
  EXPECT_NEAR(c->y_m, 0.5, 0.02);
}

TEST_F(ObjectCentreTest, WallIsNotAnObject) {
  for (double x = -2.5; x <= 2.5; x += 0.01) mark(x, -1.0);
  EXPECT_FALSE(findObjectCentre(grid, 0.0, -0.9, ObjectCentreOptions{}));
}

TEST_F(ObjectCentreTest, NothingMappedNearTheTag) {
  arc(1.0, 1.2, 0.2, -std::numbers::pi, 0.0);
  EXPECT_FALSE(findObjectCentre(grid, -1.5, -1.5, ObjectCentreOptions{}));
}

// Only the face towards the robot was seen; the tag estimate falls 2 cm behind that face (inside the box), so the
// tag alone would put the box on the robot's side. The reader's position says which side was seen.
TEST_F(ObjectCentreTest, SingleFaceBoxGoesBehindTheFaceOnTheSideAwayFromTheReader) {
  for (double y = 1.0; y <= 1.5; y += 0.005) {
    mark(0.5, y);
    mark(0.52, y);  // a face blurred by range noise: two cells thick
  }
  const ObjectCentreOptions options;
  const auto from_reader = findObjectCentre(grid, 0.49, 1.25, options, Pose2D{0.6, 1.25, 0.0});
  ASSERT_TRUE(from_reader);
  EXPECT_FALSE(from_reader->circular);
  EXPECT_LT(from_reader->x_m, 0.45);  // behind the face, away from the reader at x = 0.6
  EXPECT_NEAR(from_reader->y_m, 1.25, 0.02);
  const auto from_tag_only = findObjectCentre(grid, 0.49, 1.25, options);
  ASSERT_TRUE(from_tag_only);
  EXPECT_GT(from_tag_only->x_m, 0.55);  // the old rule: the wrong side
}

}  // namespace
}  // namespace slamr
