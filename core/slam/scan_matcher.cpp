#include "core/slam/scan_matcher.h"

#include "core/slam/cell_samples.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace slamr {

double scanDistance(const OccupancyGrid& grid, const std::vector<Point2f>& hits_robot, const Pose2D& robot_pose) {
  return scanDistanceBelow(grid, hits_robot, robot_pose, std::numeric_limits<double>::infinity());
}

double scanDistanceBelow(const OccupancyGrid& grid, const std::vector<Point2f>& hits_robot, const Pose2D& robot_pose,
                         double bound) {
  if (hits_robot.empty()) return OccupancyGrid::kFree;
  // Work in cell units: one multiply per point instead of a world → cell conversion.
  const CellPlacement placement = cellPlacement(grid, robot_pose);
  const std::size_t count = hits_robot.size();
  const double n = static_cast<double>(count);
  // Every sample is >= 0, so the running sum never falls: once sum / n reaches the bound, the full mean cannot
  // end below it. The check is the very division the mean uses, so the verdict is exact, not approximate.
  constexpr std::size_t kCheckEvery = 32;
  double samples[kCheckEvery];
  double sum = 0.0;
  for (std::size_t k = 0; k < count;) {
    const std::size_t block = std::min(count - k, kCheckEvery);
    sampleHits(grid, hits_robot.data() + k, block, placement, samples);
    // One by one and in order: the sum is the same double as the plain loop's.
    for (std::size_t b = 0; b < block; ++b) sum += samples[b];
    k += block;
    if (k < count && sum / n >= bound) break;
  }
  return sum / n;
}

namespace {

// The residual's Jacobian for one hit: the map gradient at its world position (per metre, value over kFree),
// chained through the pose's rotation for the heading column.
Eigen::Vector3d hitJacobian(const OccupancyGrid& grid, const Point2f& q, const Pose2D& p, double c, double s,
                            double& residual) {
  const double inv_res = 1.0 / grid.resolution_m();
  const double scale = 1.0 / OccupancyGrid::kFree;
  const double wx = p.x_m + c * q.x_m - s * q.y_m, wy = p.y_m + s * q.x_m + c * q.y_m;
  double gx = 0.0, gy = 0.0;
  residual = grid.sampleWithGradient(grid.cellX(wx), grid.cellY(wy), gx, gy) * scale;
  gx *= inv_res * scale;
  gy *= inv_res * scale;
  return {gx, gy, gx * (-s * q.x_m - c * q.y_m) + gy * (c * q.x_m - s * q.y_m)};
}

}  // namespace

Eigen::Matrix3d scanCurvature(const OccupancyGrid& grid, const std::vector<Point2f>& hits_robot,
                              const Pose2D& robot_pose) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  if (hits_robot.empty()) return H;
  const double c = std::cos(robot_pose.heading_rad), s = std::sin(robot_pose.heading_rad);
  double residual = 0.0;
  for (const Point2f& q : hits_robot) {
    const Eigen::Vector3d J = hitJacobian(grid, q, robot_pose, c, s, residual);
    H.noalias() += J * J.transpose();
  }
  return H / static_cast<double>(hits_robot.size());
}

Pose2D keepPredictionAlongWeakDirections(const Pose2D& predicted, const Pose2D& matched,
                                         const Eigen::Matrix3d& curvature, double weak_ratio) {
  if (weak_ratio <= 0.0) return matched;
  // Relative to the strongest direction, so the test does not depend on the hit count or the map's contrast.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(curvature.topLeftCorner<2, 2>());
  const double strongest = eigen.eigenvalues().maxCoeff();
  Eigen::Vector2d shift(matched.x_m - predicted.x_m, matched.y_m - predicted.y_m);
  for (int k = 0; k < 2; ++k) {
    if (eigen.eigenvalues()(k) >= weak_ratio * strongest) continue;
    const Eigen::Vector2d axis = eigen.eigenvectors().col(k);
    shift -= axis * axis.dot(shift);
  }
  if (!shift.allFinite()) return matched;
  return {predicted.x_m + shift.x(), predicted.y_m + shift.y(), matched.heading_rad};
}

ScanMatcher::ScanMatcher(const ScanMatchOptions& options, std::uint64_t seed) : m_options(options), m_rng(seed) {}

MatchResult ScanMatcher::match(const OccupancyGrid& grid, const std::vector<Point2f>& hits_robot,
                               const Pose2D& prediction) {
  Pose2D start = prediction;
  int evaluations = 0;
  if (m_options.refine_first && m_options.refine_iterations > 0) {
    const MatchResult seeded = refine(grid, hits_robot, {prediction, scanDistance(grid, hits_robot, prediction), 1});
    start = seeded.pose;
    evaluations = seeded.evaluations;
  }
  MatchResult result = randomSearch(grid, hits_robot, start);
  result.evaluations += evaluations;
  if (m_options.refine_iterations > 0) result = refine(grid, hits_robot, result);
  return result;
}

MatchResult ScanMatcher::matchCoarseToFine(const OccupancyGrid& coarse, const OccupancyGrid& fine,
                                           const std::vector<Point2f>& hits_robot, const Pose2D& prediction) {
  const MatchResult on_coarse = match(coarse, hits_robot, prediction);
  if (m_options.refine_iterations <= 0) return on_coarse;
  MatchResult result = refine(fine, hits_robot, {on_coarse.pose, scanDistance(fine, hits_robot, on_coarse.pose), 1});
  result.evaluations += on_coarse.evaluations;
  return result;
}

MatchResult ScanMatcher::randomSearch(const OccupancyGrid& grid, const std::vector<Point2f>& hits,
                                      const Pose2D& start) {
  MatchResult best{start, scanDistance(grid, hits, start), 1};
  std::normal_distribution<double> gauss(0.0, 1.0);
  double sigma_xy = m_options.sigma_xy_m, sigma_th = m_options.sigma_heading_rad;
  int failures = 0, failures_since_halving = 0, halvings = 0;
  // Below a few halvings the steps are finer than the map's cells: Gauss-Newton does that part better, and
  // without this stop tiny steps keep "succeeding" on the interpolated surface for thousands of trials.
  while (failures < m_options.max_failures && halvings <= m_options.max_halvings) {
    const Pose2D candidate{best.pose.x_m + sigma_xy * gauss(m_rng), best.pose.y_m + sigma_xy * gauss(m_rng),
                           normalizeAngle(best.pose.heading_rad + sigma_th * gauss(m_rng))};
    const double d = scanDistanceBelow(grid, hits, candidate, best.distance);
    ++best.evaluations;
    if (d < best.distance) {
      best.pose = candidate;
      best.distance = d;
      failures = 0;
      failures_since_halving = 0;
      continue;
    }
    ++failures;
    if (++failures_since_halving >= m_options.halve_after) {
      sigma_xy *= 0.5;
      sigma_th *= 0.5;
      failures_since_halving = 0;
      ++halvings;
    }
  }
  return best;
}

// Gauss-Newton on r_i = M(T(p_i)) / kFree: the bilinear map gives the gradient tinySLAM's nearest-cell lookup lacks.
MatchResult ScanMatcher::refine(const OccupancyGrid& grid, const std::vector<Point2f>& hits,
                                const MatchResult& start) const {
  MatchResult best = start;
  for (int iter = 0; iter < m_options.refine_iterations; ++iter) {
    const Pose2D& p = best.pose;
    const double c = std::cos(p.heading_rad), s = std::sin(p.heading_rad);
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const Point2f& q : hits) {
      double r = 0.0;
      const Eigen::Vector3d J = hitJacobian(grid, q, p, c, s, r);
      H.noalias() += J * J.transpose();
      g.noalias() += J * r;
    }
    H.diagonal() += Eigen::Vector3d::Constant(1e-9) + 1e-3 * H.diagonal();  // Levenberg damping keeps it stable
    const Eigen::Vector3d delta = -H.ldlt().solve(g);
    if (!delta.allFinite()) break;
    const Pose2D candidate{p.x_m + delta.x(), p.y_m + delta.y(), normalizeAngle(p.heading_rad + delta.z())};
    const double d = scanDistanceBelow(grid, hits, candidate, best.distance);
    ++best.evaluations;
    if (d >= best.distance) break;
    best.pose = candidate;
    best.distance = d;
    if (std::abs(delta.x()) + std::abs(delta.y()) < 1e-4 && std::abs(delta.z()) < 1e-4) break;
  }
  return best;
}

}  // namespace slamr
