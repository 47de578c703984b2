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
};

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
