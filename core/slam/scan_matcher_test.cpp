#include "core/slam/scan_matcher.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/slam/map_update.h"
#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

// A map built from several views of the synthetic room, then a scan from a known pose matched from a wrong guess.
class MatcherOnSyntheticRoom : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto walls = testing::syntheticRoom();
    const MapUpdateOptions update{0.30, 100, 25};
    for (const Pose2D& p : {Pose2D{0, 0, 0}, Pose2D{0.5, 0.2, 0.3}, Pose2D{-0.5, 0.5, -0.4}, Pose2D{1, -1, 1.5}}) {
      for (int k = 0; k < 4; ++k) {
        integrateScan(grid, p, makeScanPoints(testing::scanFrom(walls, p, 0, p), {}), update);
      }
    }
  }
  OccupancyGrid grid{0.05, 12.0, 0.5, 0.5};
};

TEST_F(MatcherOnSyntheticRoom, RecoversAKnownDisplacement) {
  const Pose2D truth{0.30, 0.10, 0.12};
  const auto scan = makeScanPoints(testing::scanFrom(testing::syntheticRoom(), truth, 0, truth), {});
  const Pose2D guess{0.22, 0.18, 0.05};  // 11 cm and 4° off
  ScanMatcher matcher(ScanMatchOptions{}, 7);
  const MatchResult result = matcher.match(grid, scan.hits_robot, guess);
  // Bilinear interpolation puts the minima of a wall's valley at cell centres: allow 0.6 of a 5 cm cell.
  EXPECT_NEAR(result.pose.x_m, truth.x_m, 0.03);
  EXPECT_NEAR(result.pose.y_m, truth.y_m, 0.03);
  EXPECT_NEAR(result.pose.heading_rad, truth.heading_rad, 0.01);
  EXPECT_LT(result.distance, scanDistance(grid, scan.hits_robot, guess));
}

// The search on the 5 cm map, the polish on a 2.5 cm one built from the same views: the answer is scored on the
// fine map and is never worse there than the coarse map's own answer.
TEST_F(MatcherOnSyntheticRoom, CoarseToFineScoresOnTheFineMapAndRecoversTheDisplacement) {
  OccupancyGrid fine{0.025, 12.0, 0.5, 0.5};
  const auto walls = testing::syntheticRoom();
  const MapUpdateOptions update{0.30, 100, 25};
  for (const Pose2D& p : {Pose2D{0, 0, 0}, Pose2D{0.5, 0.2, 0.3}, Pose2D{-0.5, 0.5, -0.4}, Pose2D{1, -1, 1.5}}) {
    for (int k = 0; k < 4; ++k) integrateScan(fine, p, makeScanPoints(testing::scanFrom(walls, p, 0, p), {}), update);
  }
  const Pose2D truth{0.30, 0.10, 0.12};
  const auto scan = makeScanPoints(testing::scanFrom(walls, truth, 0, truth), {});
  const Pose2D guess{0.22, 0.18, 0.05};
  ScanMatcher coarse_only(ScanMatchOptions{}, 7);
  const MatchResult on_coarse = coarse_only.match(grid, scan.hits_robot, guess);
  ScanMatcher matcher(ScanMatchOptions{}, 7);
  const MatchResult result = matcher.matchCoarseToFine(grid, fine, scan.hits_robot, guess);
  EXPECT_EQ(result.distance, scanDistance(fine, scan.hits_robot, result.pose));
  EXPECT_LE(result.distance, scanDistance(fine, scan.hits_robot, on_coarse.pose));
  EXPECT_GT(result.evaluations, on_coarse.evaluations);  // the polish came on top of the same coarse search
  EXPECT_NEAR(result.pose.x_m, truth.x_m, 0.02);
  EXPECT_NEAR(result.pose.y_m, truth.y_m, 0.02);
  EXPECT_NEAR(result.pose.heading_rad, truth.heading_rad, 0.01);
}

TEST_F(MatcherOnSyntheticRoom, DistanceIsLowestAtTheTruePose) {
  const Pose2D truth{-0.2, 0.4, -0.2};
  const auto scan = makeScanPoints(testing::scanFrom(testing::syntheticRoom(), truth, 0, truth), {});
  const double at_truth = scanDistance(grid, scan.hits_robot, truth);
  EXPECT_LT(at_truth, scanDistance(grid, scan.hits_robot, Pose2D{-0.1, 0.4, -0.2}));
  EXPECT_LT(at_truth, scanDistance(grid, scan.hits_robot, Pose2D{-0.2, 0.4, -0.15}));
}

// The plain mean, summed in the same order: what scanDistanceBelow must reproduce whenever it reports a value
// below its bound.
double straightforwardDistance(const OccupancyGrid& grid, const std::vector<Point2f>& hits, const Pose2D& pose) {
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  const double inv_res = 1.0 / grid.resolution_m();
  const double ox = grid.cellX(pose.x_m), oy = grid.cellY(pose.y_m), cr = c * inv_res, sr = s * inv_res;
  double sum = 0.0;
  for (const Point2f& p : hits) sum += grid.sample(ox + cr * p.x_m - sr * p.y_m, oy + sr * p.x_m + cr * p.y_m);
  return sum / static_cast<double>(hits.size());
}

TEST_F(MatcherOnSyntheticRoom, BoundedDistanceIsExactBelowTheBoundAndAtLeastTheBoundAbove) {
  const Pose2D truth{-0.2, 0.4, -0.2};
  const auto hits = makeScanPoints(testing::scanFrom(testing::syntheticRoom(), truth, 0, truth), {}).hits_robot;
  ASSERT_GT(hits.size(), 100u);  // several 32-hit chunks, so the early exit can happen
  for (const Pose2D& pose : {truth, Pose2D{-0.1, 0.4, -0.2}, Pose2D{-0.2, 0.5, -0.1}, Pose2D{3.0, 2.0, 1.0},
                             Pose2D{-9.0, 8.0, 0.0}}) {  // the last one mostly off the grid (unknown)
    const double exact = straightforwardDistance(grid, hits, pose);
    EXPECT_EQ(scanDistance(grid, hits, pose), exact);
    EXPECT_EQ(scanDistanceBelow(grid, hits, pose, exact * 1.0001 + 1e-9), exact);
    EXPECT_EQ(scanDistanceBelow(grid, hits, pose, std::nextafter(exact, 1e300)), exact);
    EXPECT_GE(scanDistanceBelow(grid, hits, pose, exact), exact);  // not below: any value >= the bound
    for (const double bound : {0.0, 0.3 * exact, 0.9 * exact}) {
      EXPECT_GE(scanDistanceBelow(grid, hits, pose, bound), bound);
    }
  }
  EXPECT_LT(scanDistanceBelow(grid, hits, truth, 0.5 * straightforwardDistance(grid, hits, Pose2D{3.0, 2.0, 1.0})),
            straightforwardDistance(grid, hits, Pose2D{3.0, 2.0, 1.0}));
}

TEST_F(MatcherOnSyntheticRoom, SameSeedSameAnswer) {
  const Pose2D truth{0.1, -0.3, 0.5};
  const auto scan = makeScanPoints(testing::scanFrom(testing::syntheticRoom(), truth, 0, truth), {});
  ScanMatcher a(ScanMatchOptions{}, 99), b(ScanMatchOptions{}, 99);
  const Pose2D guess{0.15, -0.25, 0.45};
  EXPECT_EQ(a.match(grid, scan.hits_robot, guess).pose, b.match(grid, scan.hits_robot, guess).pose);
}

// The smaller translational curvature over the larger one: ~0 when one direction is not pinned down.
double weakOverStrong(const Eigen::Matrix3d& curvature) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(curvature.topLeftCorner<2, 2>());
  return eigen.eigenvalues()(0) / eigen.eigenvalues()(1);
}

TEST_F(MatcherOnSyntheticRoom, CurvatureIsStrongInBothDirectionsInARoom) {
  const Pose2D truth{0.2, -0.1, 0.3};
  const auto scan = makeScanPoints(testing::scanFrom(testing::syntheticRoom(), truth, 0, truth), {});
  const Eigen::Matrix3d curvature = scanCurvature(grid, scan.hits_robot, truth);
  EXPECT_GT(curvature(0, 0), 0.0);
  EXPECT_GT(weakOverStrong(curvature), 0.3);
  EXPECT_GT(curvature(2, 2), 0.0);
}

Eigen::Matrix3d curvatureOf(const Eigen::Matrix2d& translational) {
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  c.topLeftCorner<2, 2>() = translational;
  c(2, 2) = 50.0;
  return c;
}

TEST(KeepPredictionAlongWeakDirections, KeepsThePredictionAlongACorridorAndTheMatchAcrossIt) {
  const Pose2D predicted{1.0, 2.0, 0.1};
  // A corridor along x: 100 times less curvature along it than across.
  const Pose2D kept = keepPredictionAlongWeakDirections(predicted, {0.9, 2.05, 0.12},
                                                        curvatureOf(Eigen::Vector2d(0.1, 10.0).asDiagonal()), 0.2);
  EXPECT_NEAR(kept.x_m, 1.0, 1e-12);   // along: the prediction
  EXPECT_NEAR(kept.y_m, 2.05, 1e-12);  // across: the match
  EXPECT_NEAR(kept.heading_rad, 0.12, 1e-12);
}

TEST(KeepPredictionAlongWeakDirections, FollowsADiagonalCorridor) {
  const Eigen::Vector2d along(std::sqrt(0.5), std::sqrt(0.5)), across(-std::sqrt(0.5), std::sqrt(0.5));
  const Eigen::Matrix2d curvature = 0.1 * along * along.transpose() + 10.0 * across * across.transpose();
  const Pose2D predicted{0.0, 0.0, 0.0};
  const Eigen::Vector2d shift = 0.3 * along + 0.04 * across;
  const Pose2D kept =
      keepPredictionAlongWeakDirections(predicted, {shift.x(), shift.y(), 0.0}, curvatureOf(curvature), 0.2);
  const Eigen::Vector2d got(kept.x_m, kept.y_m);
  EXPECT_NEAR(got.dot(along), 0.0, 1e-12);
  EXPECT_NEAR(got.dot(across), 0.04, 1e-12);
}

TEST(KeepPredictionAlongWeakDirections, TakesTheMatchWhenBothDirectionsArePinnedOrWhenOff) {
  const Pose2D predicted{0.0, 0.0, 0.0}, matched{0.05, -0.03, 0.01};
  const Eigen::Matrix3d room = curvatureOf(Eigen::Vector2d(6.0, 10.0).asDiagonal());
  EXPECT_EQ(keepPredictionAlongWeakDirections(predicted, matched, room, 0.2), matched);
  const Eigen::Matrix3d corridor = curvatureOf(Eigen::Vector2d(0.1, 10.0).asDiagonal());
  EXPECT_EQ(keepPredictionAlongWeakDirections(predicted, matched, corridor, 0.0), matched);
  EXPECT_EQ(keepPredictionAlongWeakDirections(predicted, matched, Eigen::Matrix3d::Zero(), 0.2), matched);
}

}  // namespace
}  // namespace slamr
