#include "core/slam/slam_r_estimator.h"

#include <gtest/gtest.h>

#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

// The robot drives a short arc in the synthetic room; odometry carries a steady heading bias.
std::vector<Pose2D> arcPath() {
  std::vector<Pose2D> path;
  for (int k = 0; k <= 40; ++k) path.push_back({-1.0 + 0.05 * k, 0.8 * std::sin(0.05 * k), 0.04 * k});
  return path;
}

Pose2D biasedOdometry(const std::vector<Pose2D>& path, std::size_t k) {
  // Every step's rotation reads 10% high and its translation 5% long: a typical wheel-odometry error.
  Pose2D odo = path[0];
  for (std::size_t i = 1; i <= k; ++i) {
    Pose2D d = relativePose(path[i - 1], path[i]);
    d.x_m *= 1.05;
    d.y_m *= 1.05;
    d.heading_rad *= 1.10;
    odo = odo * d;
  }
  return odo;
}

TEST(SlamREstimator, CorrectsOdometryDriftOnASyntheticRoom) {
  const auto walls = testing::syntheticRoom();
  const auto path = arcPath();
  const SlamOptions options;
  SlamREstimator estimator{options};
  Pose2D final_odometry;
  for (std::size_t k = 0; k < path.size(); ++k) {
    final_odometry = biasedOdometry(path, k);
    estimator.addScan(testing::scanFrom(walls, path[k], 0.1 * k, final_odometry));
  }
  const Pose2D truth = path.back();
  const Pose2D est = estimator.pose();
  const double odo_error = std::hypot(final_odometry.x_m - truth.x_m, final_odometry.y_m - truth.y_m);
  const double est_error = std::hypot(est.x_m - truth.x_m, est.y_m - truth.y_m);
  EXPECT_GT(odo_error, 0.08);  // the test means something only if odometry is really off
  // Within one cell (diagonal) of the truth: the matcher's precision is bounded by the grid, not by odometry.
  EXPECT_LT(est_error, 0.75 * options.front_end.map.resolution_m);
  EXPECT_NEAR(est.heading_rad, truth.heading_rad, 0.02);
}

// The robot drives straight at 15 cm a scan; for eight scans the odometry logs the same steps backwards (fr079 has
// such a stretch): 30 cm of error a scan, beyond where a search from the odometry prediction goes.
double errorAfterBackwardOdometry(bool search_from_last_motion) {
  const auto walls = testing::syntheticRoom();
  SlamOptions options;
  options.front_end.matcher.search_from_last_motion = search_from_last_motion;
  SlamREstimator estimator{options};
  Pose2D truth{-2.0, 0.0, 0.0}, odometry = truth;
  for (int k = 0; k < 30; ++k) {
    estimator.addScan(testing::scanFrom(walls, truth, 0.2 * k, odometry));
    const bool backwards = k >= 12 && k < 20;
    truth = truth * Pose2D{0.15, 0.0, 0.0};
    odometry = odometry * Pose2D{backwards ? -0.15 : 0.15, 0.0, 0.0};
  }
  const Pose2D last = truth * Pose2D{-0.15, 0.0, 0.0};  // the pose of the last scan fed
  return std::hypot(estimator.pose().x_m - last.x_m, estimator.pose().y_m - last.y_m);
}

TEST(SlamREstimator, ASecondSearchFromTheLastMotionOutlivesBackwardOdometry) {
  EXPECT_LT(errorAfterBackwardOdometry(true), 0.04);
}

TEST(SlamREstimator, FromTheOdometryPredictionAloneTheSameStretchIsLost) {
  // The counterpart of the test above: the data does defeat a search that starts at the odometry prediction only.
  EXPECT_GT(errorAfterBackwardOdometry(false), 0.2);
}

TEST(SlamREstimator, ScanWithNoHitsKeepsOdometryAndDoesNotCorruptTheMap) {
  SlamREstimator estimator{SlamOptions{}};
  const auto walls = testing::syntheticRoom();
  estimator.addScan(testing::scanFrom(walls, Pose2D{}, 0.0, Pose2D{}));
  const GridSnapshot before = estimator.mapSnapshot();
  LaserScan empty = testing::scanFrom(walls, Pose2D{}, 0.1, Pose2D{0.02, 0.0, 0.0});
  std::fill(empty.ranges_m.begin(), empty.ranges_m.end(), std::numeric_limits<float>::quiet_NaN());
  const ScanUpdate u = estimator.addScan(empty);
  EXPECT_FALSE(u.matched);
  EXPECT_NEAR(u.pose.x_m, 0.02, 1e-9);
  EXPECT_EQ(estimator.mapSnapshot().cells, before.cells);
}

TEST(SlamREstimator, AbsurdOdometryJumpIsIgnored) {
  SlamREstimator estimator{SlamOptions{}};
  const auto walls = testing::syntheticRoom();
  estimator.addScan(testing::scanFrom(walls, Pose2D{}, 0.0, Pose2D{}));
  const ScanUpdate u = estimator.addScan(testing::scanFrom(walls, Pose2D{}, 0.1, Pose2D{5000.0, 0.0, 0.0}));
  EXPECT_LT(std::hypot(u.pose.x_m, u.pose.y_m), 0.05);
}

TEST(SlamREstimator, DeterministicForAFixedSeed) {
  const auto walls = testing::syntheticRoom();
  const auto path = arcPath();
  SlamREstimator a{SlamOptions{}}, b{SlamOptions{}};
  for (std::size_t k = 0; k < path.size(); ++k) {
    const auto scan = testing::scanFrom(walls, path[k], 0.1 * k, biasedOdometry(path, k));
    EXPECT_EQ(a.addScan(scan).pose, b.addScan(scan).pose);
  }
  EXPECT_EQ(a.mapSnapshot().cells, b.mapSnapshot().cells);
}

}  // namespace
}  // namespace slamr

namespace slamr {
namespace {

// Tags switched off must leave the estimate exactly as a run that never saw a tag; tags on must not change a run
// in which no tag is read twice (a first read only places a landmark).
TEST(SlamREstimator, TagsOffOrFirstReadsOnlyLeaveThePathUnchanged) {
  const auto walls = testing::syntheticRoom();
  const auto path = arcPath();
  SlamOptions off;
  off.tags.use_tags = false;
  SlamREstimator plain{SlamOptions{}}, disabled{off}, first_reads{SlamOptions{}};
  for (std::size_t k = 0; k < path.size(); ++k) {
    const auto scan = testing::scanFrom(walls, path[k], 0.1 * k, biasedOdometry(path, k));
    const Pose2D a = plain.addScan(scan).pose;
    const TagRead read{0.1 * k + 0.05, k % 7 == 0 ? "AA" : "BB" + std::to_string(k), false};
    disabled.addTagRead(read);
    if (k % 7 != 0) first_reads.addTagRead(read);
    EXPECT_EQ(disabled.addScan(scan).pose, a);
    EXPECT_EQ(first_reads.addScan(scan).pose, a);
  }
  EXPECT_TRUE(plain.landmarks().empty());
  EXPECT_FALSE(disabled.landmarks().empty());  // placed and labelled all the same
}

}  // namespace
}  // namespace slamr
