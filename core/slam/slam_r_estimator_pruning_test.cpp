// History pruning inside the estimator: laps of a ring corridor keep adding keyframes, but the scans it retains
// stop growing once the ring is covered, and the map rebuilt from them still matches the live map.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/slam/slam_r_estimator.h"
#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

using testing::Segment;

// A 2.5 m ring corridor round a central block, with a few boxes so each stretch is recognisable.
std::vector<Segment> ringWorld() {
  std::vector<Segment> w = testing::ringCorridor();
  testing::addBox(w, -1.0, -3.6, 0.25, 0.25);
  testing::addBox(w, 5.5, -0.5, 0.3, 0.3);
  testing::addBox(w, 1.5, 3.7, 0.2, 0.2);
  testing::addBox(w, -5.6, 1.0, 0.35, 0.35);
  return w;
}

// One counter-clockwise lap along the corridor's centre line, turning in place at the corners.
void appendLap(std::vector<Pose2D>& path) {
  const double corners[4][2] = {{-4.5, -2.75}, {4.5, -2.75}, {4.5, 2.75}, {-4.5, 2.75}};
  for (int c = 0; c < 4; ++c) {
    const double heading = normalizeAngle(c * std::numbers::pi / 2.0);
    const double x0 = corners[c][0], y0 = corners[c][1];
    const double x1 = corners[(c + 1) % 4][0], y1 = corners[(c + 1) % 4][1];
    const int steps = static_cast<int>(std::hypot(x1 - x0, y1 - y0) / 0.1);
    for (int k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      path.push_back({x0 + t * (x1 - x0), y0 + t * (y1 - y0), heading});
    }
    for (int k = 1; k <= 10; ++k) path.push_back({x1, y1, normalizeAngle(heading + k * std::numbers::pi / 20.0)});
  }
}

// Odometry that over-counts distance by 2 % and turning by 2 %: enough drift for closures and rebuilds.
Pose2D biasedStep(const Pose2D& from, const Pose2D& to) {
  Pose2D d = relativePose(from, to);
  d.x_m *= 1.02;
  d.y_m *= 1.02;
  d.heading_rad *= 1.02;
  return d;
}

struct Retained {
  int keyframes = 0;          // keyframes that still hold their scan
  std::size_t hits = 0;       // hits allocated for them (memory, not just count)
  std::size_t scans = 0;      // integrated scans kept for rebuilds
  std::size_t rays = 0;       // rays allocated for those
};

Retained retained(const SlamREstimator& estimator) {
  Retained r;
  for (const Keyframe& kf : estimator.keyframes()) {
    r.keyframes += kf.hits_robot.empty() ? 0 : 1;
    r.hits += kf.hits_robot.capacity();
  }
  r.scans = estimator.history().integratedCount();
  r.rays = estimator.history().storedRays();
  return r;
}

class RingLaps {
 public:
  explicit RingLaps(const SlamOptions& options) : m_estimator(options) {}

  void drive(int laps) {
    for (int lap = 0; lap < laps; ++lap) {
      std::vector<Pose2D> path;
      appendLap(path);
      for (const Pose2D& pose : path) {
        m_odometry = m_truth.empty() ? pose : m_odometry * biasedStep(m_truth.back(), pose);
        m_truth.push_back(pose);
        m_estimator.addScan(testing::scanFrom(m_walls, pose, 0.2 * static_cast<double>(m_truth.size()), m_odometry));
      }
    }
  }
  const SlamREstimator& estimator() const { return m_estimator; }
  const std::vector<Pose2D>& truth() const { return m_truth; }

 private:
  std::vector<Segment> m_walls = ringWorld();
  SlamREstimator m_estimator;
  std::vector<Pose2D> m_truth;
  Pose2D m_odometry;
};

// Fraction of the live map's known cells (clearly free or clearly occupied) that the other map classifies alike.
double agreementOnKnownCells(const OccupancyGrid& live, const OccupancyGrid& other) {
  int known = 0, same = 0;
  for (int row = 0; row < live.height(); ++row) {
    for (int col = 0; col < live.width(); ++col) {
      const int v = live.at(col, row);
      if (std::abs(v - GridSnapshot::kUnknown) < 12000) continue;
      ++known;
      const double x = live.originX_m() + (col + 0.5) * live.resolution_m();
      const double y = live.originY_m() + (row + 0.5) * live.resolution_m();
      const int oc = static_cast<int>(std::floor(other.cellX(x))), orow = static_cast<int>(std::floor(other.cellY(y)));
      if (!other.contains(oc, orow)) continue;
      same += ((v > GridSnapshot::kUnknown) == (other.at(oc, orow) > GridSnapshot::kUnknown)) ? 1 : 0;
    }
  }
  return known == 0 ? 0.0 : static_cast<double>(same) / known;
}

// Two passes kept per place (the default keeps four) so that a few laps show the bound.
SlamOptions twoPasses() {
  SlamOptions options;
  options.back_end.pruning.prune_max_covering = 2;
  return options;
}

TEST(SlamREstimatorPruning, RetainedScansStayBoundedWhileLapsIncrease) {
  RingLaps run{twoPasses()};
  run.drive(3);
  const Retained after_three = retained(run.estimator());
  const int keyframes_three = run.estimator().backEndStats().keyframes;
  run.drive(3);
  const Retained after_six = retained(run.estimator());
  const BackEndStats& stats = run.estimator().backEndStats();
  ASSERT_GT(stats.loops_accepted, 0);
  EXPECT_GT(stats.keyframes, keyframes_three + keyframes_three / 2);  // laps 4-6 did add graph nodes...
  EXPECT_GT(stats.keyframes_pruned, keyframes_three / 2);            // ...whose scans were dropped
  // ...so what is retained barely moves: a few keyframes where a lap's pose differs (corners), not a lap's worth.
  EXPECT_LE(after_six.keyframes, after_three.keyframes + keyframes_three / 15);
  EXPECT_LE(after_six.scans, after_three.scans + static_cast<std::size_t>(keyframes_three / 15));
  // The memory goes with them: a pruned keyframe's or scan's storage is released, not just emptied.
  EXPECT_LE(after_six.hits, after_three.hits + after_three.hits / 10);
  EXPECT_LE(after_six.rays, after_three.rays + after_three.rays / 10);
  // One pose per scan is still reported.
  EXPECT_EQ(run.estimator().trajectory().size(), run.truth().size());
}

TEST(SlamREstimatorPruning, TheMapRebuiltFromRetainedScansMatchesTheLiveMap) {
  RingLaps run{twoPasses()};
  run.drive(5);
  const SlamREstimator& estimator = run.estimator();
  ASSERT_GT(estimator.backEndStats().scans_pruned, 100);
  const SlamOptions& o = estimator.options();
  const OccupancyGrid rebuilt =
      estimator.history().rebuild(estimator.poseGraph(), o.front_end.map.resolution_m, o.front_end.map.initial_size_m,
                                  run.truth()[0].x_m, run.truth()[0].y_m,
                                  {o.front_end.map.hole_width_m, o.front_end.map.hit_quality,
                                   o.front_end.map.no_return_quality});
  EXPECT_GT(agreementOnKnownCells(estimator.grid(), rebuilt), 0.97);
  // And the estimate itself stays on the ground truth through the laps.
  const auto trajectory = estimator.trajectory();
  double worst_m = 0.0;
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const Pose2D& p = trajectory[k].second;
    worst_m = std::max(worst_m, std::hypot(p.x_m - run.truth()[k].x_m, p.y_m - run.truth()[k].y_m));
  }
  EXPECT_LT(worst_m, 0.15);
}

TEST(SlamREstimatorPruning, OffKeepsEveryScan) {
  SlamOptions options = twoPasses();
  options.back_end.pruning.prune_history = false;
  RingLaps run{options};
  run.drive(3);
  const BackEndStats& stats = run.estimator().backEndStats();
  EXPECT_EQ(stats.keyframes_pruned, 0);
  EXPECT_EQ(retained(run.estimator()).keyframes, stats.keyframes);
}

}  // namespace
}  // namespace slamr
