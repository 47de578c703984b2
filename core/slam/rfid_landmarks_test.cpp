#include "core/slam/rfid_landmarks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

namespace slamr {
namespace {

TagRead readOf(const std::string& id, double time_s, bool reread = false) { return TagRead{time_s, id, reread}; }

TEST(LandmarkTracker, FirstReadPlacesTheTagBesideTheReader) {
  LandmarkTracker tracker{RfidOptions{}};
  const TagObservation o = tracker.observe(readOf("0C000621A5", 1.0), Pose2D{2.0, 1.0, 0.0}, 0.0);
  EXPECT_TRUE(o.first_read);
  EXPECT_FALSE(o.corrected);
  const auto lms = tracker.landmarks(nullptr);
  ASSERT_EQ(lms.size(), 1u);
  // Reader 0.25 m to the right of the robot, facing right; the tag 0.10 m further out.
  EXPECT_NEAR(lms[0].x_m, 2.0, 1e-9);
  EXPECT_NEAR(lms[0].y_m, 1.0 - 0.35, 1e-9);
  EXPECT_EQ(lms[0].reads, 1);
}

TEST(LandmarkTracker, ADrivingRobotReadsATagAtTheFieldsLeadingEdge) {
  const LandmarkTracker tracker{RfidOptions{}};
  // 0.12 m field, the tag typically 0.10 m out from the antenna: ahead along the motion by sqrt(0.12² - 0.10²).
  const double lead_m = std::sqrt(0.12 * 0.12 - 0.10 * 0.10);
  EXPECT_NEAR(tracker.readLead(0.4).x_m, lead_m, 1e-12);
  EXPECT_NEAR(tracker.readLead(-0.4).x_m, -lead_m, 1e-12);  // backing past it: behind
  EXPECT_EQ(tracker.readLead(0.0), Pose2D{});               // standing: anywhere in the field, the mean is beside
  EXPECT_EQ(tracker.readLead(0.01), Pose2D{});
  // A tag read standing beside it and read again driving in are one place: the second read's antenna is lead_m
  // short of the first one's.
  const Pose2D standing{2.0, 1.0, 0.0};
  const Pose2D driving_in{2.0 - lead_m, 1.0, 0.0};
  const Pose2D a = tracker.tagPositionFor(standing, tracker.readLead(0.0));
  const Pose2D b = tracker.tagPositionFor(driving_in, tracker.readLead(0.4));
  EXPECT_NEAR(a.x_m, b.x_m, 1e-12);
  EXPECT_NEAR(a.y_m, b.y_m, 1e-12);
}

TEST(LandmarkTracker, DriftedPoseIsPulledBackByAKnownTag) {
  LandmarkTracker tracker{RfidOptions{}};
  const Pose2D truth{2.0, 1.0, 0.0};
  tracker.observe(readOf("AA", 1.0), truth, 0.0);
  // After a 40 m loop the estimate believes it is 30 cm away from where it really is, at the same tag.
  const Pose2D drifted{2.3, 1.1, 0.0};
  const TagObservation o = tracker.observe(readOf("AA", 100.0), drifted, 40.0);
  ASSERT_TRUE(o.corrected);
  const double before = std::hypot(drifted.x_m - truth.x_m, drifted.y_m - truth.y_m);
  const double after = std::hypot(o.pose.x_m - truth.x_m, o.pose.y_m - truth.y_m);
  EXPECT_LT(after, 0.25 * before);
  EXPECT_NEAR(o.innovation_m, before, 1e-9);
}

TEST(LandmarkTracker, RereadWhileStillInTheFieldDoesNotCorrect) {
  LandmarkTracker tracker{RfidOptions{}};
  tracker.observe(readOf("AA", 1.0), Pose2D{}, 0.0);
  const TagObservation o = tracker.observe(readOf("AA", 1.2, true), Pose2D{0.05, 0.0, 0.0}, 0.05);
  EXPECT_FALSE(o.corrected);
  EXPECT_EQ(o.pose, (Pose2D{0.05, 0.0, 0.0}));
  EXPECT_EQ(tracker.landmarks(nullptr)[0].reads, 2);
}

TEST(LandmarkTracker, ImplausibleDisagreementIsNotApplied) {
  LandmarkTracker tracker{RfidOptions{}};
  tracker.observe(readOf("AA", 1.0), Pose2D{}, 0.0);
  const TagObservation o = tracker.observe(readOf("AA", 50.0), Pose2D{10.0, 0.0, 0.0}, 30.0);
  EXPECT_FALSE(o.corrected);
  EXPECT_EQ(o.pose.x_m, 10.0);
}

TEST(LandmarkTracker, LabelMovesToTheMappedObjectCentre) {
  OccupancyGrid grid(0.02, 6.0, 0.0, 0.0);
  // A plant pot of radius 0.15 m centred 0.5 m to the robot's right; the near half is mapped.
  for (double a = -3.1416; a <= 0.0; a += 0.01) {
    const double x = 0.15 * std::cos(a), y = -0.5 - 0.15 * std::sin(a);
    grid.at(static_cast<int>(grid.cellX(x)), static_cast<int>(grid.cellY(y))) = OccupancyGrid::kObstacle;
  }
  LandmarkTracker tracker{RfidOptions{}};
  tracker.observe(readOf("AA", 1.0), Pose2D{}, 0.0);
  const auto lm = tracker.landmarks(&grid)[0];
  EXPECT_NEAR(lm.x_m, 0.0, 0.02);
  EXPECT_NEAR(lm.y_m, -0.5, 0.02);
}

TEST(LandmarkTracker, NoReadsNoLandmarks) {
  LandmarkTracker tracker{RfidOptions{}};
  EXPECT_TRUE(tracker.empty());
  EXPECT_TRUE(tracker.landmarks(nullptr).empty());
}

}  // namespace
}  // namespace slamr

namespace slamr {
namespace {

TEST(LandmarkTracker, LaserOutlineFromSeveralViewpointsGivesTheCentre) {
  LandmarkTracker tracker{RfidOptions{}};
  const Pose2D at_read{0.0, 0.0, 0.0};
  tracker.observe(readOf("AA", 1.0), at_read, 0.0);
  // A pot of radius 0.2 m whose centre is 0.6 m to the right of the first read; the robot drives past it and
  // each scan sees the half facing it.
  const double cx = 0.0, cy = -0.6, r = 0.2;
  for (int k = 0; k < 30; ++k) {
    const Pose2D pose{-1.0 + 0.07 * k, 0.0, 0.0};
    std::vector<Point2f> hits;
    for (double a = 0.0; a < 6.2832; a += 0.05) {
      const double x = cx + r * std::cos(a), y = cy + r * std::sin(a);
      if ((x - cx) * (pose.x_m - cx) + (y - cy) * (pose.y_m - cy) <= 0.0) continue;  // the far side is hidden
      const Pose2D local = relativePose(pose, Pose2D{x, y, 0.0});
      hits.push_back({static_cast<float>(local.x_m), static_cast<float>(local.y_m)});
    }
    tracker.addScan(pose, hits);
  }
  const Landmark lm = tracker.landmarks(nullptr)[0];
  EXPECT_NEAR(lm.x_m, cx, 0.02);
  EXPECT_NEAR(lm.y_m, cy, 0.02);
}

}  // namespace
}  // namespace slamr

namespace slamr {
namespace {

// A 0.50 m wide, 0.36 m deep box below the path, tagged on the face the robot passes (as object 7 of
// square_8_objects): after the read only that face is in view, its west side only on the approach.
std::vector<Point2f> boxSeenFrom(const Pose2D& pose) {
  constexpr double kWest = -0.25, kEast = 0.25, kTop = -0.35, kBottom = -0.71;
  std::vector<std::pair<double, double>> world;
  for (double x = kWest; x <= kEast + 1e-9; x += 0.005) world.emplace_back(x, kTop);
  if (pose.x_m < kWest) {
    for (double y = kBottom; y <= kTop + 1e-9; y += 0.005) world.emplace_back(kWest, y);
  }
  std::vector<Point2f> hits;
  for (const auto& [x, y] : world) {
    const Pose2D local = relativePose(pose, Pose2D{x, y, 0.0});
    hits.push_back({static_cast<float>(local.x_m), static_cast<float>(local.y_m)});
  }
  return hits;
}

Landmark boxLabel(bool with_the_approach) {
  LandmarkTracker tracker{RfidOptions{}};
  tracker.observe(readOf("AB", 10.0), Pose2D{0.0, 0.0, 0.0}, 2.0);  // the tag: (0, −0.35), on the top face
  if (with_the_approach) {
    for (int k = 0; k < 8; ++k) {
      const Pose2D before{-1.6 + 0.2 * k, 0.0, 0.0};  // the keyframes driven before the read
      tracker.addEarlierScan("AB", before, boxSeenFrom(before));
    }
  }
  tracker.addEarlierScan("unknown tag", Pose2D{}, boxSeenFrom(Pose2D{-1.0, 0.0, 0.0}));  // ignored
  for (int k = 0; k < 5; ++k) {
    const Pose2D after{0.05 * k, 0.0, 0.0};
    tracker.addScan(after, boxSeenFrom(after));
  }
  return tracker.landmarks(nullptr).at(0);
}

TEST(LandmarkTracker, OutlineSeenOnTheApproachGivesTheBoxItsDepth) {
  const Landmark with = boxLabel(true);
  EXPECT_NEAR(with.x_m, 0.0, 0.02);
  EXPECT_NEAR(with.y_m, -0.53, 0.02);
  // From the passed face alone the box is assumed square (0.50 m deep): 7 cm too far from the path.
  const Landmark without = boxLabel(false);
  EXPECT_GT(std::abs(without.y_m + 0.53), 0.05);
}

}  // namespace
}  // namespace slamr

namespace slamr {
namespace {

// What a robot at `pose` sees of a pot of radius 0.2 m at (cx, cy): the half facing it.
std::vector<Point2f> potSeenFrom(const Pose2D& pose, double cx, double cy) {
  std::vector<Point2f> hits;
  for (double a = 0.0; a < 6.2832; a += 0.05) {
    const double x = cx + 0.2 * std::cos(a), y = cy + 0.2 * std::sin(a);
    if ((x - cx) * (pose.x_m - cx) + (y - cy) * (pose.y_m - cy) <= 0.0) continue;
    const Pose2D local = relativePose(pose, Pose2D{x, y, 0.0});
    hits.push_back({static_cast<float>(local.x_m), static_cast<float>(local.y_m)});
  }
  return hits;
}

// Issue 18: the pot is read at (0, -0.6), passed and left; then carried to (0.38, -0.6), touching its old place.
// Coming back, the robot sees the pot at its new place before it reads the tag again, and the tag's outline grid
// joins the old footprint and the new one into one outline: the centre recomputed from it is neither place. The
// move starts where the pot was labelled in place. (The tracker is called directly: the gate is the caller's.)
TEST(LandmarkTracker, AMoveStartsWhereTheObjectWasLabelledNotWhereTheMixedOutlinePutsIt) {
  LandmarkTracker tracker{RfidOptions{}};
  tracker.observe(readOf("AA", 1.0), Pose2D{0.0, 0.0, 0.0}, 0.0);
  tracker.keepLabelledCentre("AA");
  for (int k = 0; k < 30; ++k) {
    const Pose2D pose{-1.0 + 0.07 * k, 0.0, 0.0};  // driving past: the label follows the far side coming into view
    tracker.addScan(pose, potSeenFrom(pose, 0.0, -0.6));
  }
  tracker.addScan(Pose2D{5.0, 0.0, 0.0}, {});  // gone: the label stays as it stands
  const Landmark labelled = tracker.landmarks(nullptr).at(0);
  ASSERT_NEAR(labelled.x_m, 0.0, 0.02);
  ASSERT_NEAR(labelled.y_m, -0.6, 0.02);
  for (int k = 0; k < 30; ++k) {  // back, with the pot carried
    const Pose2D pose{-1.0 + 0.07 * k, 0.0, 0.0};
    tracker.addScan(pose, potSeenFrom(pose, 0.38, -0.6));
  }
  const Landmark mixed = tracker.landmarks(nullptr).at(0);
  EXPECT_GT(std::hypot(mixed.x_m - 0.0, mixed.y_m + 0.6), 0.05) << "the outline grid should mix old and new";
  tracker.relocate(readOf("AA", 30.0), Pose2D{0.38, 0.0, 0.0}, 4.0, nullptr);
  const Landmark moved = tracker.landmarks(nullptr).at(0);
  ASSERT_EQ(moved.moves.size(), 1u);
  EXPECT_NEAR(moved.moves[0].from_x_m, labelled.x_m, 1e-9);
  EXPECT_NEAR(moved.moves[0].from_y_m, labelled.y_m, 1e-9);
}

}  // namespace
}  // namespace slamr
