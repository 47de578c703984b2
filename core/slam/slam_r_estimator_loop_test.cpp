// The estimator with its back end on a synthetic loop: keyframes, loop closures, corrected trajectory.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "core/slam/slam_r_estimator.h"
#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

using testing::Segment;

// A ring corridor (2.5 m wide) around a central block, with boxes that make each stretch distinguishable.
std::vector<Segment> ringWorld() {
  std::vector<Segment> w = testing::ringCorridor();
  testing::addBox(w, 0.5, -3.6, 0.25, 0.25);
  testing::addBox(w, 5.5, 0.8, 0.3, 0.3);
  testing::addBox(w, -2.0, 3.7, 0.2, 0.2);
  testing::addBox(w, -5.6, -1.5, 0.35, 0.35);
  testing::addBox(w, 3.8, 3.6, 0.15, 0.15);
  return w;
}

// Twice round the ring, counter-clockwise along the corridor's centre line, turning in place at the corners.
std::vector<Pose2D> ringPath() {
  const std::vector<std::pair<double, double>> corners = {{-4.5, -2.75}, {4.5, -2.75}, {4.5, 2.75}, {-4.5, 2.75}};
  std::vector<Pose2D> path;
  double heading = 0.0;
  for (int lap = 0; lap < 2; ++lap) {
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const auto [x0, y0] = corners[c];
      const auto [x1, y1] = corners[(c + 1) % corners.size()];
      const double len = std::hypot(x1 - x0, y1 - y0);
      const int steps = static_cast<int>(len / 0.1);
      for (int k = 0; k < steps; ++k) {
        const double t = static_cast<double>(k) / steps;
        path.push_back({x0 + t * (x1 - x0), y0 + t * (y1 - y0), heading});
      }
      for (int k = 1; k <= 10; ++k) path.push_back({x1, y1, normalizeAngle(heading + k * M_PI / 20.0)});
      heading = normalizeAngle(heading + M_PI / 2.0);
    }
  }
  return path;
}

// Wheel odometry that over-turns by 4% and over-counts distance by 3%: metres of drift after a lap.
std::vector<Pose2D> biasedOdometry(const std::vector<Pose2D>& path) {
  std::vector<Pose2D> odo = {path[0]};
  for (std::size_t i = 1; i < path.size(); ++i) {
    Pose2D d = relativePose(path[i - 1], path[i]);
    d.x_m *= 1.03;
    d.y_m *= 1.03;
    d.heading_rad *= 1.04;
    odo.push_back(odo.back() * d);
  }
  return odo;
}

struct LoopRun {
  std::vector<std::pair<double, Pose2D>> trajectory;
  BackEndStats stats;
  std::vector<std::uint16_t> cells;
};

LoopRun drive(const SlamOptions& options) {
  const auto walls = ringWorld();
  const auto path = ringPath();
  const auto odo = biasedOdometry(path);
  SlamREstimator estimator{options};
  for (std::size_t k = 0; k < path.size(); ++k) {
    estimator.addScan(testing::scanFrom(walls, path[k], 0.2 * static_cast<double>(k), odo[k]));
  }
  return {estimator.trajectory(), estimator.backEndStats(), estimator.mapSnapshot().cells};
}

double worstError(const std::vector<std::pair<double, Pose2D>>& trajectory, const std::vector<Pose2D>& truth) {
  double worst = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Pose2D& p = trajectory[k].second;
    worst = std::max(worst, std::hypot(p.x_m - truth[k].x_m, p.y_m - truth[k].y_m));
  }
  return worst;
}

// Mean distance between the estimates of the same true pose on lap 1 and lap 2 (the path repeats exactly).
double revisitError(const std::vector<std::pair<double, Pose2D>>& trajectory) {
  const std::size_t lap = trajectory.size() / 2;
  double sum = 0.0;
  for (std::size_t k = 0; k < lap; ++k) {
    const Pose2D d = relativePose(trajectory[k].second, trajectory[k + lap].second);
    sum += d.translationNorm_m();
  }
  return sum / static_cast<double>(lap);
}

TEST(SlamREstimatorLoop, ClosesTheLoopAndKeepsEveryScanWithinCentimetres) {
  const auto path = ringPath();
  const auto odo = biasedOdometry(path);
  const double odo_end_error = std::hypot(odo.back().x_m - path.back().x_m, odo.back().y_m - path.back().y_m);
  ASSERT_GT(odo_end_error, 1.0);  // odometry alone is metres off: the test needs real drift to mean anything

  const LoopRun run = drive(SlamOptions{});
  ASSERT_EQ(run.trajectory.size(), path.size());  // one corrected pose per scan, in order
  EXPECT_DOUBLE_EQ(run.trajectory[5].first, 1.0);
  EXPECT_GT(run.stats.keyframes, 50);
  EXPECT_GT(run.stats.loops_accepted, 0);       // the second lap re-observes the first
  EXPECT_GT(run.stats.optimizations, 0);
  SlamOptions no_back_end;
  no_back_end.back_end.use_loop_closure = false;
  const double without = worstError(drive(no_back_end).trajectory, path);
  // The front end alone is already good here (the worst error sits in the first lap's turns, before any
  // closure); the back end must keep that while re-expressing every scan through the optimised graph.
  EXPECT_LT(worstError(run.trajectory, path), std::max(0.12, without + 0.02));
  // Global consistency, as the Kümmerle relations measure it: the same place on both laps must coincide.
  EXPECT_LT(revisitError(run.trajectory), 0.03) << "without back end " << without;
  const Pose2D& end = run.trajectory.back().second;
  EXPECT_LT(std::hypot(end.x_m - path.back().x_m, end.y_m - path.back().y_m), 0.05);
}

TEST(SlamREstimatorLoop, DeterministicForAFixedSeed) {
  const LoopRun a = drive(SlamOptions{});
  const LoopRun b = drive(SlamOptions{});
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) EXPECT_EQ(a.trajectory[k].second, b.trajectory[k].second);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.stats.loops_accepted, b.stats.loops_accepted);
}

// The loop search on its own thread, applied a fixed number of keyframes later: the result must not depend on
// how fast that thread runs. The second run shares the cores with two busy threads, so its searches finish at
// other moments relative to the front end; every pose, every cell and every count must still be the same.
TEST(SlamREstimatorLoop, SearchBesideTheFrontEndIsDeterministicUnderLoad) {
  SlamOptions options;
  options.back_end.loop_search_lag_keyframes = 5;
  const LoopRun quiet = drive(options);
  std::atomic<bool> stop{false};
  std::vector<std::thread> load;
  for (int k = 0; k < 2; ++k) {
    load.emplace_back([&stop] {
      volatile double x = 1.0;
      while (!stop.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
    });
  }
  const LoopRun loaded = drive(options);
  stop = true;
  for (std::thread& t : load) t.join();
  ASSERT_GT(quiet.stats.loops_accepted, 0);  // the lagged path was taken, not only searches that found nothing
  ASSERT_EQ(quiet.trajectory.size(), loaded.trajectory.size());
  for (std::size_t k = 0; k < quiet.trajectory.size(); ++k) {
    EXPECT_EQ(quiet.trajectory[k].second, loaded.trajectory[k].second) << "scan " << k;
  }
  EXPECT_EQ(quiet.cells, loaded.cells);
  EXPECT_EQ(quiet.stats.loop_searches, loaded.stats.loop_searches);
  EXPECT_EQ(quiet.stats.loops_accepted, loaded.stats.loops_accepted);
  EXPECT_EQ(quiet.stats.optimizations, loaded.stats.optimizations);
}

// Applied later, a closure still closes the loop as well as one applied at once.
TEST(SlamREstimatorLoop, SearchBesideTheFrontEndStillClosesTheLoop) {
  SlamOptions at_once;
  at_once.back_end.loop_search_lag_keyframes = 0;
  SlamOptions lagged;
  lagged.back_end.loop_search_lag_keyframes = 5;
  const LoopRun a = drive(at_once), b = drive(lagged);
  EXPECT_GT(b.stats.loops_accepted, 0);
  EXPECT_LT(revisitError(b.trajectory), 0.03);
  EXPECT_LT(revisitError(b.trajectory), revisitError(a.trajectory) + 0.005);
}

TEST(SlamREstimatorLoop, WithoutTheBackEndThereIsNoGraphButStillATrajectory) {
  SlamOptions options;
  options.back_end.use_loop_closure = false;
  const LoopRun run = drive(options);
  EXPECT_EQ(run.trajectory.size(), ringPath().size());
  EXPECT_EQ(run.stats.keyframes, 0);
  EXPECT_EQ(run.stats.loops_accepted, 0);
}

TEST(SlamREstimatorLoop, ExternalConstraintHookReoptimises) {
  const auto walls = ringWorld();
  const auto path = ringPath();
  SlamREstimator estimator{SlamOptions{}};
  for (std::size_t k = 0; k < 60; ++k) estimator.addScan(testing::scanFrom(walls, path[k], 0.2 * k, path[k]));
  const int last = estimator.poseGraph().nodeCount() - 1;
  ASSERT_GT(last, 3);
  const int optimizations = estimator.backEndStats().optimizations;
  // An RFID re-read says node `last` sits exactly where the graph already has it: nothing may move.
  PoseGraphEdge edge;
  edge.from = 0;
  edge.to = last;
  edge.measurement = relativePose(estimator.poseGraph().node(0), estimator.poseGraph().node(last));
  edge.kind = EdgeKind::kTagReread;
  const Pose2D before = estimator.pose();
  estimator.addConstraint(edge);
  EXPECT_EQ(estimator.backEndStats().optimizations, optimizations + 1);
  EXPECT_NEAR(estimator.pose().x_m, before.x_m, 1e-3);
  EXPECT_NEAR(estimator.pose().y_m, before.y_m, 1e-3);
}

// One lap and a little of the next with loop-closure searches off, so only a tag can close the loop, and with scan
// matching off (every scan has "too few" points), so the pose is the biased odometry and drifts deliberately. The
// tag read beside the start is read again after the lap and becomes a pose-graph edge that pulls the pose back.
struct TagLap {
  Pose2D end;
  Pose2D truth_end;
  BackEndStats stats;
  std::vector<std::pair<double, Pose2D>> trajectory;
  int tag_edges_in_graph = 0;
};

TagLap driveWithTag(bool use_tags, bool read_tags) {
  const auto walls = ringWorld();
  const auto path = ringPath();
  const auto odo = biasedOdometry(path);
  const std::size_t lap = path.size() / 2, end = lap + 12;
  SlamOptions options;
  options.back_end.loop_search.loop_search_every = 0;
  options.front_end.min_match_points = 1000000;
  options.tags.use_tags = use_tags;
  SlamREstimator estimator{options};
  for (std::size_t k = 0; k < end; ++k) {
    estimator.addScan(testing::scanFrom(walls, path[k], 0.2 * static_cast<double>(k), odo[k]));
    if (read_tags && (k == 8 || k == lap + 8)) estimator.addTagRead({0.2 * static_cast<double>(k) + 0.1, "AA", false});
  }
  TagLap out{estimator.pose(), path[end - 1], estimator.backEndStats(), estimator.trajectory(), 0};
  for (const PoseGraphEdge& e : estimator.poseGraph().edges()) out.tag_edges_in_graph += e.kind == EdgeKind::kTagReread;
  return out;
}

double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

TEST(SlamREstimatorLoop, KnownTagReadAgainIsAGraphEdgeThatPullsTheDriftBack) {
  const TagLap with = driveWithTag(true, true);
  const TagLap without = driveWithTag(true, false);
  EXPECT_EQ(with.stats.tag_edges, 1);
  EXPECT_EQ(with.tag_edges_in_graph, 1);
  EXPECT_EQ(without.stats.tag_edges, 0);
  const double drift = distance(without.end, without.truth_end), corrected = distance(with.end, with.truth_end);
  ASSERT_GT(drift, 0.3);  // the lap must really drift for the test to mean something
  EXPECT_LT(corrected, 0.1 * drift);
}

TEST(SlamREstimatorLoop, TagsDisabledOrNeverReadLeaveTheRunBitIdentical) {
  const TagLap none = driveWithTag(true, false);
  const TagLap disabled = driveWithTag(false, true);
  EXPECT_EQ(disabled.stats.tag_edges, 0);
  EXPECT_EQ(disabled.tag_edges_in_graph, 0);
  ASSERT_EQ(none.trajectory.size(), disabled.trajectory.size());
  for (std::size_t k = 0; k < none.trajectory.size(); ++k) EXPECT_EQ(none.trajectory[k].second, disabled.trajectory[k].second);
}

}  // namespace
}  // namespace slamr
