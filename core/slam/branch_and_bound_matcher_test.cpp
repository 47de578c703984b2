#include "core/slam/branch_and_bound_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/slam/scan_points.h"
#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

std::vector<Point2f> hitsFrom(const Pose2D& truth) {
  const LaserScan scan = testing::scanFrom(testing::syntheticRoom(), truth, 0.0, truth);
  return makeScanPoints(scan, ScanPointOptions{}).hits_robot;
}

LikelihoodField roomField(double min_x_m, double min_y_m, double max_x_m, double max_y_m) {
  LikelihoodField field(0.05, min_x_m, min_y_m, max_x_m, max_y_m);
  for (const Pose2D& p : {Pose2D{-1.0, 0.5, 0.0}, Pose2D{1.0, -0.6, 0.5}}) field.addPoints(p, hitsFrom(p), 0.05);
  return field;
}

void expectSame(const BranchAndBoundResult& a, const BranchAndBoundResult& b) {
  EXPECT_EQ(a.found, b.found);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.rival_score, b.rival_score);
  EXPECT_EQ(a.pose.x_m, b.pose.x_m);
  EXPECT_EQ(a.pose.y_m, b.pose.y_m);
  EXPECT_EQ(a.pose.heading_rad, b.pose.heading_rad);
}

TEST(BranchAndBound, FindsTheTruePoseWithinACell) {
  const LikelihoodField field = roomField(-4.0, -3.0, 5.0, 4.0);
  const Pose2D truth{0.3, 0.1, -0.4};
  const BranchAndBoundMatcher matcher(field, BranchAndBoundOptions{});
  const BranchAndBoundResult r = matcher.match(hitsFrom(truth), truth * Pose2D{0.4, -0.3, 0.1}, 0.9);
  ASSERT_TRUE(r.found);
  EXPECT_GT(r.score, 0.8);
  EXPECT_NEAR(r.pose.x_m, truth.x_m, 0.06);
  EXPECT_NEAR(r.pose.y_m, truth.y_m, 0.06);
  EXPECT_NEAR(r.pose.heading_rad, truth.heading_rad, 0.02);
}

// Levels left in the storage by a larger field with other values must not leak into the next match.
TEST(BranchAndBound, ReusedPyramidStorageGivesTheFreshResult) {
  std::vector<std::vector<float>> storage;
  const LikelihoodField big = roomField(-6.0, -5.0, 7.0, 6.0);
  const Pose2D truth{0.3, 0.1, -0.4};
  const std::vector<Point2f> hits = hitsFrom(truth);
  const BranchAndBoundResult first =
      BranchAndBoundMatcher(big, BranchAndBoundOptions{}, &storage).match(hits, truth, 0.9);
  const LikelihoodField small = roomField(-3.5, -2.5, 4.5, 3.5);
  BranchAndBoundOptions narrow;
  narrow.window_xy_m = 0.3;
  const Pose2D guess = truth * Pose2D{0.1, 0.05, 0.02};
  const BranchAndBoundResult reused = BranchAndBoundMatcher(small, narrow, &storage).match(hits, guess, 0.9);
  expectSame(reused, BranchAndBoundMatcher(small, narrow).match(hits, guess, 0.9));
  EXPECT_TRUE(reused.found);
  expectSame(BranchAndBoundMatcher(big, BranchAndBoundOptions{}, &storage).match(hits, truth, 0.9), first);
}

// A field smaller than the room: the hits on the outer walls fall off it, so those rotations take the
// bounds-checked scoring path (the others the unchecked one). The reported score must still be what the field
// holds under the query at the winning pose, with off-field points scoring nothing.
TEST(BranchAndBound, PointsOffTheFieldScoreNothing) {
  const LikelihoodField field = roomField(-2.0, -1.5, 3.5, 2.5);
  const Pose2D truth{0.3, 0.1, -0.4};
  const std::vector<Point2f> hits = hitsFrom(truth);
  BranchAndBoundOptions options;
  options.min_score = 0.1;
  const Pose2D guess = truth * Pose2D{0.2, -0.1, 0.05};
  const BranchAndBoundResult r = BranchAndBoundMatcher(field, options).match(hits, guess, 0.0);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.pose.x_m, truth.x_m, 0.06);
  EXPECT_NEAR(r.pose.y_m, truth.y_m, 0.06);
  double sum = 0.0;
  int off_field = 0;
  for (const Point2f& p : hits) {
    double wx = 0.0, wy = 0.0;
    r.pose.transformPoint(p.x_m, p.y_m, wx, wy);
    const int col = static_cast<int>(std::floor(field.cellX(wx)));
    const int row = static_cast<int>(std::floor(field.cellY(wy)));
    if (col < 0 || row < 0 || col >= field.width() || row >= field.height()) ++off_field;
    sum += field.at(col, row);
  }
  EXPECT_GT(off_field, 20);
  // A point right on a cell edge may round to the neighbour cell: allow about one cell's worth.
  EXPECT_NEAR(r.score * static_cast<double>(hits.size()), sum, 1.0);
}

// A whole-turn window (relocalisation's) holds the same heading at both of its ends: a winner near the window's
// edge must not find itself again as its rival there, or every such place would look ambiguous.
TEST(BranchAndBound, AWholeTurnWindowDoesNotFindTheWinnerAgainAcrossTheWrap) {
  const LikelihoodField field = roomField(-4.0, -3.0, 5.0, 4.0);
  const Pose2D truth{0.3, 0.1, 3.1};  // heading 3.1 from a guess of 0: at the window's +pi end
  BranchAndBoundOptions options;
  options.window_xy_m = 0.5;
  options.window_heading_rad = 3.14159265358979;
  options.exclusion_xy_m = 0.5;
  options.exclusion_heading_rad = 0.35;
  const BranchAndBoundResult r =
      BranchAndBoundMatcher(field, options).match(hitsFrom(truth), {truth.x_m, truth.y_m, 0.0}, 0.5);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(std::abs(normalizeAngle(r.pose.heading_rad - truth.heading_rad)), 0.0, 0.03);
  EXPECT_LT(r.rival_score, 0.9 * r.score);
  for (const ScoredPose& rival : r.rivals) {
    const Pose2D apart = relativePose(r.pose, rival.pose);
    EXPECT_TRUE(apart.translationNorm_m() > 0.5 || std::abs(apart.heading_rad) > 0.35);
  }
}

// Asked for several rivals, each lies apart from the winner and from every rival found before it, best first.
TEST(BranchAndBound, SeveralRivalsAreDistinctPlacesBestFirst) {
  const LikelihoodField field = roomField(-4.0, -3.0, 5.0, 4.0);
  const Pose2D truth{0.3, 0.1, -0.4};
  BranchAndBoundOptions options;
  options.window_xy_m = 1.5;
  options.window_heading_rad = 1.0;
  const std::vector<Point2f> hits = hitsFrom(truth);
  const BranchAndBoundResult one = BranchAndBoundMatcher(field, options).match(hits, truth, 0.3);
  const BranchAndBoundResult r = BranchAndBoundMatcher(field, options).match(hits, truth, 0.3, 4, 0.3);
  ASSERT_TRUE(r.found);
  ASSERT_EQ(r.rivals.size(), 4u);
  EXPECT_EQ(r.rival_score, one.rival_score);  // the first rival is the one a single-rival search finds
  std::vector<Pose2D> places{r.pose};
  for (std::size_t k = 0; k < r.rivals.size(); ++k) {
    if (k > 0) {
      EXPECT_LE(r.rivals[k].score, r.rivals[k - 1].score);
    }
    for (const Pose2D& earlier : places) {
      const Pose2D d = relativePose(earlier, r.rivals[k].pose);
      EXPECT_TRUE(d.translationNorm_m() > options.exclusion_xy_m ||
                  std::abs(d.heading_rad) > options.exclusion_heading_rad);
    }
    places.push_back(r.rivals[k].pose);
  }
}

}  // namespace
}  // namespace slamr
