#include "core/slam/loop_closure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/slam/scan_points.h"
#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

using testing::Segment;

// The synthetic room's walls seen from `truth`, as hits in the robot frame.
std::vector<Point2f> hitsFrom(const std::vector<Segment>& walls, const Pose2D& truth) {
  const LaserScan scan = testing::scanFrom(walls, truth, 0.0, truth);
  return makeScanPoints(scan, ScanPointOptions{}).hits_robot;
}

// A corridor: two long parallel walls and nothing else, so any shift along it fits equally well.
std::vector<Segment> featurelessCorridor() { return {{-40, -1, 40, -1}, {-40, 1, 40, 1}}; }

struct Scene {
  std::vector<Keyframe> keyframes;
  PoseGraph graph;
};

// Old keyframes at their true poses far back along the path, then the current one at a drifted estimate.
Scene sceneWithDrift(const std::vector<Segment>& walls, const std::vector<Pose2D>& old_truth,
                     const Pose2D& current_truth, const Pose2D& drift) {
  Scene s;
  double travel = 0.0;
  for (const Pose2D& p : old_truth) {
    const int node = s.graph.addNode(p);
    s.keyframes.push_back({0.0, node, travel, hitsFrom(walls, p)});
    travel += 0.3;
  }
  const int node = s.graph.addNode(current_truth * drift);
  s.keyframes.push_back({0.0, node, travel + 50.0, hitsFrom(walls, current_truth)});
  return s;
}

TEST(LoopClosure, FindsTheTruePoseDespiteDrift) {
  const auto walls = testing::syntheticRoom();
  const std::vector<Pose2D> old_truth = {{-1.0, 0.5, 0.0}, {0.0, 0.3, 0.2}, {1.0, -0.6, 0.5}, {2.5, 0.0, 1.2}};
  const Pose2D truth{0.3, 0.1, -0.4};
  const Pose2D drift{0.45, -0.35, 0.12};  // the estimate is off by half a metre and 7°
  Scene s = sceneWithDrift(walls, old_truth, truth, drift);
  const LoopClosureOptions options;
  const LoopClosureResult r = findLoopClosure(s.keyframes, s.graph, 4, options);
  ASSERT_EQ(r.verdict, LoopVerdict::kAccepted);
  EXPECT_GT(r.score, 0.8);
  EXPECT_NEAR(r.matched_pose.x_m, truth.x_m, 0.03);
  EXPECT_NEAR(r.matched_pose.y_m, truth.y_m, 0.03);
  EXPECT_NEAR(r.matched_pose.heading_rad, truth.heading_rad, 0.01);
  // The edge says where the current keyframe is as seen from the nearest old one.
  const Pose2D implied = s.graph.node(r.edge.from) * r.edge.measurement;
  EXPECT_NEAR(implied.x_m, truth.x_m, 0.03);
  EXPECT_EQ(r.edge.to, 4);
  EXPECT_EQ(r.edge.kind, EdgeKind::kLoopClosure);
  EXPECT_EQ(r.seen_through, 0);  // at the true pose every hit lies where the old scans ended or never looked
}

// A wall put up since the old scans were taken lies on their free floor from the true pose and from the estimate
// alike: it does not refuse the closure, which the check only does when the match adds such points.
TEST(LoopClosure, AWallPutUpSinceTheOldScansDoesNotRefuseARightClosure) {
  const auto room = testing::syntheticRoom();
  auto partitioned = room;
  partitioned.push_back({-2.0, 1.8, 2.5, 1.8});
  const std::vector<Pose2D> old_truth = {{-1.0, 0.5, 0.0}, {0.0, 0.3, 0.2}, {1.0, -0.6, 0.5}, {2.5, 0.0, 1.2}};
  const Pose2D truth{0.3, 0.1, -0.4};
  Scene s = sceneWithDrift(room, old_truth, truth, Pose2D{0.02, -0.02, 0.005});
  s.keyframes.back().hits_robot = hitsFrom(partitioned, truth);
  const LoopClosureResult r = findLoopClosure(s.keyframes, s.graph, 4, LoopClosureOptions{});
  EXPECT_EQ(r.verdict, LoopVerdict::kAccepted);
  EXPECT_GT(r.seen_through, 20);  // the partition's hits
  EXPECT_NEAR(r.seen_through, r.seen_through_at_guess, 5);
}

// The candidates' field, as solveLoopSearch renders it.
LikelihoodField fieldOf(const LoopSearchInput& input, const LoopClosureOptions& options) {
  LikelihoodField field(options.resolution_m, -6.0, -5.0, 7.0, 6.0);
  for (const LoopSearchInput::View& old : input.candidates) field.addPoints(old.pose, old.hits, options.field_sigma_m);
  return field;
}

// The measure the check stands on: at the true pose the query lies where the old scans ended or never looked; moved
// 0.8 m into the room (office_loop's wrong closure was 0.78 m off) its walls lie on floor they saw through.
TEST(LoopClosure, AQueryMovedIntoTheRoomPutsItsWallsOnFloorTheOldScansSawThrough) {
  const auto room = testing::syntheticRoom();
  const std::vector<Pose2D> old_truth = {{-1.0, 0.5, 0.0}, {0.0, 0.3, 0.2}, {1.0, -0.6, 0.5}, {2.5, 0.0, 1.2}};
  const Pose2D truth{0.3, 0.1, -0.4};
  const Scene s = sceneWithDrift(room, old_truth, truth, Pose2D{});
  const LoopClosureOptions options;
  const LoopSearchInput input = prepareLoopSearch(s.keyframes, s.graph, 4, options);
  ASSERT_EQ(input.candidates.size(), 4u);
  const LikelihoodField field = fieldOf(input, options);
  const auto n = static_cast<double>(input.query.size());
  EXPECT_LT(seenThroughPoints(field, input, truth, options), 0.01 * n);
  const Pose2D moved = truth * Pose2D{0.8, 0.0, 0.0};
  EXPECT_GT(seenThroughPoints(field, input, moved, options), options.max_seen_through_fraction * n);
}

void expectSameResult(const LoopClosureResult& a, const LoopClosureResult& b) {
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.rival_score, b.rival_score);
  EXPECT_EQ(a.matched_pose.x_m, b.matched_pose.x_m);
  EXPECT_EQ(a.matched_pose.y_m, b.matched_pose.y_m);
  EXPECT_EQ(a.matched_pose.heading_rad, b.matched_pose.heading_rad);
  EXPECT_EQ(a.edge.from, b.edge.from);
}

// The scratch buffers keep the previous search's field and pyramid (other sizes, other values): a search that
// reuses them must give exactly what a search with fresh buffers gives.
TEST(LoopClosure, ReusedScratchBuffersGiveTheFreshResult) {
  const auto walls = testing::syntheticRoom();
  const std::vector<Pose2D> old_truth = {{-1.0, 0.5, 0.0}, {0.0, 0.3, 0.2}, {1.0, -0.6, 0.5}, {2.5, 0.0, 1.2}};
  const Scene wide = sceneWithDrift(walls, old_truth, Pose2D{0.3, 0.1, -0.4}, Pose2D{0.45, -0.35, 0.12});
  const Scene small = sceneWithDrift(walls, {{0.0, 0.0, 0.0}, {0.5, 0.2, 0.1}}, Pose2D{0.2, -0.1, 0.3},
                                     Pose2D{-0.2, 0.15, -0.05});
  LoopClosureOptions narrow;
  narrow.search.window_xy_m = 0.3;  // fewer pyramid levels than the scratch already holds
  narrow.search.window_heading_rad = 0.1;
  LoopSearchScratch scratch;
  const LoopClosureResult first = findLoopClosure(wide.keyframes, wide.graph, 4, LoopClosureOptions{}, &scratch);
  ASSERT_EQ(first.verdict, LoopVerdict::kAccepted);
  EXPECT_FALSE(scratch.field.empty());  // handed back for the next search
  const LoopClosureResult reused = findLoopClosure(small.keyframes, small.graph, 2, narrow, &scratch);
  ASSERT_EQ(reused.verdict, LoopVerdict::kAccepted);
  expectSameResult(reused, findLoopClosure(small.keyframes, small.graph, 2, narrow));
  const LoopClosureResult again = findLoopClosure(wide.keyframes, wide.graph, 4, LoopClosureOptions{}, &scratch);
  expectSameResult(again, first);
}

TEST(LoopClosure, ClosedLoopOptimisesToWithinCentimetres) {
  const auto walls = testing::syntheticRoom();
  const std::vector<Pose2D> old_truth = {{-1.0, 0.5, 0.0}, {0.0, 0.3, 0.2}, {1.0, -0.6, 0.5}};
  const Pose2D truth{0.2, 0.2, 0.1};
  Scene s = sceneWithDrift(walls, old_truth, truth, Pose2D{-0.3, 0.25, -0.08});
  // The chain from the last old keyframe to the current one carries the drift (a long way round, in effect).
  PoseGraphEdge odo;
  odo.from = 2;
  odo.to = 3;
  odo.measurement = relativePose(s.graph.node(2), s.graph.node(3));
  odo.information = Eigen::Matrix3d::Identity();  // weak: it stands for many metres of dead reckoning
  s.graph.addEdge(odo);
  for (int k = 1; k < 3; ++k) {
    s.graph.addEdge({k - 1, k, relativePose(old_truth[k - 1], old_truth[k]),
                     Eigen::Matrix3d::Identity() * 1e4, EdgeKind::kSequential});
  }
  const LoopClosureResult r = findLoopClosure(s.keyframes, s.graph, 3, LoopClosureOptions{});
  ASSERT_EQ(r.verdict, LoopVerdict::kAccepted);
  s.graph.addEdge(r.edge);
  s.graph.optimize(PoseGraphOptions{});
  const Pose2D& fixed = s.graph.node(3);
  EXPECT_LT(std::hypot(fixed.x_m - truth.x_m, fixed.y_m - truth.y_m), 0.03);
  EXPECT_NEAR(fixed.heading_rad, truth.heading_rad, 0.01);
}

TEST(LoopClosure, RejectsAnAmbiguousCorridor) {
  const auto walls = featurelessCorridor();
  const std::vector<Pose2D> old_truth = {{-2.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  Scene s = sceneWithDrift(walls, old_truth, Pose2D{0.5, 0.0, 0.0}, Pose2D{0.3, 0.1, 0.05});
  LoopClosureOptions options;
  options.max_point_range_m = 4.0;  // the walls' far ends would otherwise pin the shift
  const LoopClosureResult r = findLoopClosure(s.keyframes, s.graph, 4, options);
  EXPECT_NE(r.verdict, LoopVerdict::kAccepted);
  EXPECT_EQ(r.verdict, LoopVerdict::kAmbiguous);
}

TEST(LoopClosure, RejectsAPlaceThatDoesNotMatch) {
  // The old keyframes saw the room; the current one is in a corridor that merely lies nearby.
  const auto room = testing::syntheticRoom();
  Scene s;
  for (int k = 0; k < 3; ++k) {
    const Pose2D p{-1.0 + k, 0.0, 0.0};
    s.keyframes.push_back({0.0, s.graph.addNode(p), 0.3 * k, hitsFrom(room, p)});
  }
  std::vector<Segment> elsewhere = {{-5, -0.7, 5, -0.7}, {-5, 0.7, 5, 0.7}, {2.0, -0.7, 2.0, 0.7}};
  s.keyframes.push_back({0.0, s.graph.addNode({0.0, 0.0, 0.0}), 100.0, hitsFrom(elsewhere, Pose2D{})});
  const LoopClosureResult r = findLoopClosure(s.keyframes, s.graph, 3, LoopClosureOptions{});
  EXPECT_EQ(r.verdict, LoopVerdict::kLowScore);
}

TEST(LoopClosure, RecentKeyframesAreNotCandidates) {
  const auto walls = testing::syntheticRoom();
  Scene s;
  for (int k = 0; k < 4; ++k) {
    const Pose2D p{-1.0 + 0.3 * k, 0.0, 0.0};
    s.keyframes.push_back({0.0, s.graph.addNode(p), 0.3 * k, hitsFrom(walls, p)});
  }
  const LoopClosureResult r = findLoopClosure(s.keyframes, s.graph, 3, LoopClosureOptions{});
  EXPECT_EQ(r.verdict, LoopVerdict::kNoCandidates);
}

TEST(LoopClosure, QueryJoinsRecentKeyframesOnePointPerCell) {
  const auto walls = testing::syntheticRoom();
  Scene s;
  const Pose2D a{0.0, 0.0, 0.0}, b{0.2, 0.0, 0.0};
  s.keyframes.push_back({0.0, s.graph.addNode(a), 0.0, hitsFrom(walls, a)});
  s.keyframes.push_back({0.0, s.graph.addNode(b), 0.2, hitsFrom(walls, b)});
  LoopClosureOptions options;
  const auto one = buildQueryPoints({s.keyframes[0]}, s.graph, 0, options);
  const auto both = buildQueryPoints(s.keyframes, s.graph, 1, options);
  EXPECT_GT(both.size(), one.size());  // the second scan adds cells the first missed
  EXPECT_LT(both.size(), 2 * s.keyframes[0].hits_robot.size());  // but shared walls are not doubled
}

}  // namespace
}  // namespace slamr
