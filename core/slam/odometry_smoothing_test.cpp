#include "core/slam/odometry_smoothing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace slamr {
namespace {

using Trajectory = std::vector<std::pair<double, Pose2D>>;

// A robot driving a gentle arc at 0.4 m/s, one scan every 0.2 s: the true poses and exact odometry, the latter in
// a frame rotated and shifted from the map's (as a real odometry frame is).
struct Drive {
  Trajectory truth;
  std::vector<std::optional<Pose2D>> odometry;
};

Drive arc(int scans) {
  Drive d;
  const Pose2D odometry_frame{3.0, -1.0, 0.7};
  Pose2D pose;
  for (int i = 0; i < scans; ++i) {
    d.truth.emplace_back(0.2 * i, pose);
    d.odometry.emplace_back(odometry_frame * pose);
    pose = pose * Pose2D{0.08, 0.0, 0.01};
  }
  return d;
}

Trajectory withMatchNoise(const Trajectory& truth, double sigma_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  Trajectory out = truth;
  for (auto& [t, p] : out) {
    p.x_m += noise(rng);
    p.y_m += noise(rng);
  }
  return out;
}

double rmsPositionError(const Trajectory& a, const Trajectory& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sum += std::pow(a[i].second.x_m - b[i].second.x_m, 2) + std::pow(a[i].second.y_m - b[i].second.y_m, 2);
  }
  return std::sqrt(sum / static_cast<double>(a.size()));
}

double maxPositionError(const Trajectory& a, const Trajectory& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::hypot(a[i].second.x_m - b[i].second.x_m, a[i].second.y_m - b[i].second.y_m));
  }
  return worst;
}

TEST(OdometrySmoothing, ExactOdometryRemovesMostOfTheMatchJitter) {
  const Drive d = arc(300);
  Trajectory matched = withMatchNoise(d.truth, 0.01, 7);
  const double before = rmsPositionError(matched, d.truth);
  OdometrySmoothingOptions options;
  options.robust_width_m = 0.0;  // plain least squares: the odometry here has no slip
  smoothPositionsWithOdometry(matched, d.odometry, options);
  const double after = rmsPositionError(matched, d.truth);
  EXPECT_NEAR(before, 0.014, 0.002);
  // Weight 1 averages each pose with its neighbours' odometry-carried estimates: about half the error goes.
  EXPECT_LT(after, 0.6 * before);
}

TEST(OdometrySmoothing, HeadingsAndTimesAreLeftAsMatched) {
  const Drive d = arc(50);
  Trajectory matched = withMatchNoise(d.truth, 0.01, 3);
  for (auto& [t, p] : matched) p.heading_rad += 0.02;
  const Trajectory before = matched;
  smoothPositionsWithOdometry(matched, d.odometry, {});
  for (std::size_t i = 0; i < matched.size(); ++i) {
    EXPECT_EQ(matched[i].first, before[i].first);
    EXPECT_EQ(matched[i].second.heading_rad, before[i].second.heading_rad);
  }
  EXPECT_GT(rmsPositionError(matched, before), 1e-4);  // the positions did move
}

TEST(OdometrySmoothing, AWheelSlipIsOutvotedByTheMatches) {
  // The robot stands still for ten scans while the wheels keep turning: odometry claims 8 cm a scan.
  Drive d = arc(40);
  for (int i = 21; i < 40; ++i) d.truth[i].second = d.truth[20].second * Pose2D{0.08 * (i - 30 > 0 ? i - 30 : 0), 0, 0};
  Trajectory matched = d.truth;  // exact matches
  const Trajectory truth = matched;
  smoothPositionsWithOdometry(matched, d.odometry, {});
  for (std::size_t i = 0; i < matched.size(); ++i) {
    EXPECT_NEAR(matched[i].second.x_m, truth[i].second.x_m, 0.01) << "scan " << i;
    EXPECT_NEAR(matched[i].second.y_m, truth[i].second.y_m, 0.01) << "scan " << i;
  }
}

TEST(OdometrySmoothing, WithoutTheKernelTheSameSlipWouldDragThePath) {
  // The counterpart of the test above: it shows that the kernel, not the data, keeps the path in place.
  Drive d = arc(40);
  for (int i = 21; i < 40; ++i) d.truth[i].second = d.truth[20].second * Pose2D{0.08 * (i - 30 > 0 ? i - 30 : 0), 0, 0};
  Trajectory matched = d.truth;
  const Trajectory truth = matched;
  OdometrySmoothingOptions options;
  options.robust_width_m = 0.0;
  smoothPositionsWithOdometry(matched, d.odometry, options);
  EXPECT_GT(maxPositionError(matched, truth), 0.03);
}

TEST(OdometrySmoothing, NoLinkAcrossAGapAMissingReadingOrAnImpossibleStep) {
  Drive d = arc(30);
  d.truth[10].first += 5.0;  // time jumps: 5 s between scans 9 and 10, and goes back between 10 and 11
  d.odometry[20] = std::nullopt;
  d.odometry[25] = *d.odometry[25] * Pose2D{2.0, 0.0, 0.0};  // a 2 m jump no robot makes in 0.2 s
  const Trajectory exact = d.truth;
  Trajectory matched = exact;
  for (std::size_t i = 0; i < matched.size(); ++i) matched[i].second.x_m += (i % 2 ? 0.01 : -0.01);
  const Trajectory before = matched;
  OdometrySmoothingOptions options;
  options.robust_width_m = 0.0;  // links are either there or not: no reweighting
  smoothPositionsWithOdometry(matched, d.odometry, options);
  // A scan with no link left keeps its own match; a linked one inside a run loses most of the jitter.
  for (std::size_t i : {10u, 20u, 25u}) EXPECT_DOUBLE_EQ(matched[i].second.x_m, before[i].second.x_m) << "scan " << i;
  for (std::size_t i : {5u, 15u}) EXPECT_LT(std::abs(matched[i].second.x_m - exact[i].second.x_m), 0.003) << i;
  for (const auto& [t, p] : matched) EXPECT_TRUE(std::isfinite(p.x_m) && std::isfinite(p.y_m));
}

TEST(OdometrySmoothing, OffOrMismatchedInputsChangeNothing) {
  const Drive d = arc(20);
  const Trajectory matched = withMatchNoise(d.truth, 0.01, 5);
  Trajectory off = matched;
  OdometrySmoothingOptions options;
  options.weight = 0.0;
  smoothPositionsWithOdometry(off, d.odometry, options);
  EXPECT_EQ(rmsPositionError(off, matched), 0.0);
  Trajectory short_odometry = matched;
  std::vector<std::optional<Pose2D>> fewer(d.odometry.begin(), d.odometry.end() - 1);
  smoothPositionsWithOdometry(short_odometry, fewer, {});
  EXPECT_EQ(rmsPositionError(short_odometry, matched), 0.0);
  Trajectory one(matched.begin(), matched.begin() + 1);
  smoothPositionsWithOdometry(one, {d.odometry.front()}, {});
  EXPECT_EQ(one.front().second.x_m, matched.front().second.x_m);
  Trajectory none;
  smoothPositionsWithOdometry(none, {}, {});
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace slamr
