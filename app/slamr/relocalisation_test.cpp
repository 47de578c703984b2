// Relocalisation against a saved map, end to end in the simulator: map a room once, then put the robot at random
// free poses of it and localise from one scan with no guess. Every accepted localisation is checked against the
// truth: none may be wrong, and most must succeed; a tag prior localises where the scan alone is ambiguous.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "core/sim/sim_recording.h"
#include "core/sim/world_catalog.h"
#include "core/sim/world_geometry.h"
#include "core/sim/world_parser.h"
#include "core/slam/estimator_runner.h"
#include "core/slam/estimator_factory.h"
#include "core/slam/global_localizer.h"

namespace slamr::cli {
namespace {

struct SavedSession {
  sim::World world;
  GridSnapshot map;
  std::vector<Landmark> tags;
};

SavedSession mapRoom(const sim::World& world, const char* drive_name) {
  auto drive = sim::loadDriveByName(drive_name);
  EXPECT_TRUE(drive);
  const sim::SimRecording rec = sim::recordDrive(world, *drive, sim::SimRunnerOptions{});
  EstimatorRunner runner(createSlamEstimator(SlamOptions{}));
  for (const Measurement& m : rec.measurements) runner.push(m);
  runner.finish();
  return {world, runner.estimator().mapSnapshot(), runner.estimator().landmarks()};
}

SavedSession mapRoom(const char* world_name, const char* drive_name) {
  auto world = sim::loadWorldByName(world_name);
  EXPECT_TRUE(world);
  return mapRoom(*world, drive_name);
}

// One scan from the true pose (world frame), as the robot sees it on arrival.
std::vector<Point2f> scanAt(const sim::World& world, const Pose2D& pose, std::uint64_t seed) {
  sim::World placed = world;
  placed.start = pose;
  sim::SimRunnerOptions options;
  options.seed = seed;
  options.rfid_enabled = false;
  sim::SimWorldRunner runner(placed, options);
  for (const sim::SimOutput& out : runner.advance(0.15)) {
    if (!std::holds_alternative<sim::SimScanOutput>(out)) continue;
    const LaserScan scan = std::get<LaserScan>(sim::toMeasurement(out, options.laser));
    return makeScanPoints(scan, ScanPointOptions{}).hits_robot;
  }
  return {};
}

// Random poses the robot could stand at: clear of everything by its body and a margin, inside the room, on a
// cell the saved map saw as free.
std::vector<Pose2D> randomFreePoses(const SavedSession& s, int count, std::uint64_t seed) {
  const sim::WorldGeometry geometry(s.world);
  std::mt19937_64 rng(seed);
  double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
  for (const sim::Wall& w : s.world.walls) {
    for (const sim::Vec2& v : {w.a, w.b}) {
      lo_x = std::min(lo_x, v.x_m), hi_x = std::max(hi_x, v.x_m);
      lo_y = std::min(lo_y, v.y_m), hi_y = std::max(hi_y, v.y_m);
    }
  }
  std::uniform_real_distribution<double> x(lo_x, hi_x), y(lo_y, hi_y), heading(-3.14159, 3.14159);
  std::vector<Pose2D> out;
  while (static_cast<int>(out.size()) < count) {
    const Pose2D p{x(rng), y(rng), heading(rng)};
    if (geometry.clearance_m({p.x_m, p.y_m}) < 0.35) continue;
    bool inside = true;  // a beam in every direction meets a wall (not outside through the cut corner)
    for (int k = 0; k < 8 && inside; ++k) inside = geometry.castRay({p.x_m, p.y_m}, k * 0.785398, 50.0).hit;
    if (!inside) continue;
    out.push_back(p);
  }
  return out;
}

double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

struct Tally {
  int accepted = 0;
  int wrong = 0;
  int tried = 0;
};

bool isRight(const GlobalLocalization& found, const Pose2D& truth) {
  return distance(found.pose, truth) < 0.15 &&
         std::abs(normalizeAngle(found.pose.heading_rad - truth.heading_rad)) < 0.1;
}

// Random starts, one scan each, no guess; every accepted result checked against the truth.
Tally localiseRandomStarts(const SavedSession& session, int count, const GlobalLocalizerOptions& options = {}) {
  const GlobalLocalizer localizer(session.map, options);
  Tally t;
  const std::vector<Pose2D> starts = randomFreePoses(session, count, 11);
  for (std::size_t k = 0; k < starts.size(); ++k) {
    ++t.tried;
    // The saved map's frame is the first session's odometry frame: the world moved by its start's inverse.
    const Pose2D truth = session.world.start.inverse() * starts[k];
    const GlobalLocalization found = localizer.localize(scanAt(session.world, starts[k], 100 + k));
    if (std::getenv("SLAMR_RELOC_DEBUG"))
      std::printf("%zu: %s err %.3f m %.3f rad\n", k, found.describe().c_str(), distance(found.pose, truth),
                  std::abs(normalizeAngle(found.pose.heading_rad - truth.heading_rad)));
    if (!found.accepted()) continue;
    ++t.accepted;
    if (!isRight(found, truth)) {
      ++t.wrong;
      ADD_FAILURE() << "wrong localisation at start " << k << ": " << found.describe();
    }
  }
  std::printf("relocalisation: %d of %d accepted, %d wrong\n", t.accepted, t.tried, t.wrong);
  return t;
}

// The paper's square room is symmetric under quarter turns but for its eight objects: from one scan most starts
// fit two or four places almost equally, and the margin refuses them. None may be accepted wrongly.
TEST(Relocalisation, InASymmetricRoomAmbiguousStartsAreRefusedNotGuessed) {
  const Tally t = localiseRandomStarts(mapRoom("square_8_objects", "square_8_objects"), 20);
  EXPECT_EQ(t.wrong, 0);
  EXPECT_GE(t.accepted, 1);
}

// The semi-rectangular room (one corner cut) is not symmetric: most starts are found from one scan.
TEST(Relocalisation, InAnAsymmetricRoomMostRandomStartsAreFoundAndNoneIsWrong) {
  const Tally t = localiseRandomStarts(mapRoom("semi_rectangular", "semi_rectangular"), 20);
  EXPECT_EQ(t.wrong, 0);
  EXPECT_GE(t.accepted, 14);  // 70 %
}

// The paper's square room with its eight objects taken out but two boxes, in a corner and against a wall: from
// most starts a quarter or half turn fits the walls as well, and the scores alone cannot choose; but the turned
// copies put the boxes' hits on floor the map saw free. That tells them apart, and none may be taken wrongly.
TEST(Relocalisation, HitsOnOpenFloorRuleOutTheTurnedCopiesOfARoom) {
  auto world = sim::parseWorld(
      "slamr-world 1\nname \"square room, two boxes\"\nstart 1.2 1.2 0\n"
      "wall 0 0 4 0\nwall 4 0 4 4\nwall 4 4 0 4\nwall 0 4 0 0\n"
      "box corner 0.45 0.45 0.5 0.5\nbox shelf 2.0 3.55 0.8 0.3\n",
      "two boxes");
  ASSERT_TRUE(world) << world.error().message;
  const SavedSession session = mapRoom(*world, "square_8_objects");
  GlobalLocalizerOptions scores_only;
  scores_only.min_contradicted_more = 1000000;  // no place ever contradicts that many more hits
  const Tally without = localiseRandomStarts(session, 20, scores_only);
  const Tally with = localiseRandomStarts(session, 20);
  EXPECT_EQ(without.wrong, 0);
  EXPECT_EQ(with.wrong, 0);
  EXPECT_GE(with.accepted, without.accepted + 5);
  EXPECT_GE(with.accepted, 17);  // measured 19 of 20 (8 by the scores alone)
}

// Beside a tagged object the reader's read is a strong prior: the search shrinks to the object's surroundings,
// and starts the square room leaves ambiguous are localised.
TEST(Relocalisation, ATagReadLocalisesWhereTheScanAloneIsAmbiguous) {
  const SavedSession session = mapRoom("square_8_objects", "square_8_objects");
  const GlobalLocalizer localizer(session.map);
  int with_tag = 0, tried = 0;
  for (const sim::WorldTag& tag : session.world.tags) {
    const Landmark* saved = nullptr;
    for (const Landmark& l : session.tags)
      if (l.tag_id == tag.id) saved = &l;
    if (!saved) continue;  // never read in the first session (tag 8)
    const sim::WorldObject& object = *sim::findObject(session.world, tag.object);
    const sim::Vec2 at = *sim::tagPosition(session.world, tag);
    const sim::Vec2 offset = sim::tagOffset(object, tag);
    const double norm = std::hypot(offset.x_m, offset.y_m);
    const sim::Vec2 n{offset.x_m / norm, offset.y_m / norm};
    // Where the robot stands to read it: 0.35 m out from the face, the reader (its right side) towards the tag.
    const Pose2D start{at.x_m + 0.35 * n.x_m, at.y_m + 0.35 * n.y_m, std::atan2(n.y_m, n.x_m) - 1.5707963};
    const Pose2D truth = session.world.start.inverse() * start;
    const GlobalLocalization found =
        localizer.localize(scanAt(session.world, start, 7), TagPrior{saved->x_m, saved->y_m});
    ++tried;
    if (found.accepted()) {
      EXPECT_TRUE(isRight(found, truth)) << "tag " << tag.id << ": " << found.describe();
      ++with_tag;
    }
  }
  std::printf("with a tag prior: %d of %d localised\n", with_tag, tried);
  EXPECT_EQ(tried, 7);
  EXPECT_GE(with_tag, 5);  // measured 5 of 7: beside a long bare face the scan still slides along it
}

TEST(Relocalisation, AnEmptyMapOrScanIsAClearRefusal) {
  const GlobalLocalizer empty(GridSnapshot{});
  EXPECT_EQ(empty.localize({{1.0f, 0.0f}}).verdict, LocalizationVerdict::kNoMap);
  const SavedSession session = mapRoom("square_8_objects", "square_8_objects");
  const GlobalLocalizer localizer(session.map);
  const GlobalLocalization none = localizer.localize({});
  EXPECT_EQ(none.verdict, LocalizationVerdict::kNoPoints);
  EXPECT_NE(none.describe().find("not localised"), std::string::npos);
}

}  // namespace
}  // namespace slamr::cli
