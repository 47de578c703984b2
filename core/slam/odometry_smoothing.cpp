#include "core/slam/odometry_smoothing.h"

#include <cmath>

namespace slamr {

namespace {

// The odometry links between scans i and i+1 (n - 1 of them): the increment in world axes, and whether it may
// be used at all (an unusable link keeps weight 0).
struct Links {
  std::vector<double> dx_m, dy_m;
  std::vector<bool> valid;
};

Links odometryLinks(const std::vector<std::pair<double, Pose2D>>& trajectory,
                    const std::vector<std::optional<Pose2D>>& odometry, const OdometrySmoothingOptions& options) {
  const std::size_t count = trajectory.size() - 1;
  Links links{std::vector<double>(count, 0.0), std::vector<double>(count, 0.0), std::vector<bool>(count, false)};
  for (std::size_t i = 0; i < count; ++i) {
    const double gap_s = trajectory[i + 1].first - trajectory[i].first;
    if (!odometry[i] || !odometry[i + 1] || !(gap_s > 0.0 && gap_s <= options.max_gap_s)) continue;
    const Pose2D step = relativePose(*odometry[i], *odometry[i + 1]);
    if (!(step.translationNorm_m() <= options.max_step_m)) continue;
    // The robot-frame step turned into the world by the scan's own (matched) heading, not the odometry's.
    const Pose2D turned = Pose2D{0.0, 0.0, trajectory[i].second.heading_rad} * step;
    links.dx_m[i] = turned.x_m;
    links.dy_m[i] = turned.y_m;
    links.valid[i] = true;
  }
  return links;
}

// Minimises sum (p_i - m_i)^2 + sum w_i (p_i+1 - p_i - d_i)^2 for one axis: a tridiagonal system (Thomas).
std::vector<double> solveAxis(const std::vector<double>& measured, const std::vector<double>& increment,
                              const std::vector<double>& weight) {
  const std::size_t n = measured.size();
  std::vector<double> lower(n, 0.0), diag(n, 1.0), upper(n, 0.0), rhs = measured;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double w = weight[i];
    if (w <= 0.0) continue;
    diag[i] += w;
    diag[i + 1] += w;
    upper[i] -= w;
    lower[i + 1] -= w;
    rhs[i] -= w * increment[i];
    rhs[i + 1] += w * increment[i];
  }
  // Diagonally dominant (1 + sum of weights against their sum), so elimination without pivoting is stable.
  for (std::size_t i = 1; i < n; ++i) {
    const double f = lower[i] / diag[i - 1];
    diag[i] -= f * upper[i - 1];
    rhs[i] -= f * rhs[i - 1];
  }
  std::vector<double> out(n);
  out[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) out[i] = (rhs[i] - upper[i] * out[i + 1]) / diag[i];
  return out;
}

}  // namespace

void smoothPositionsWithOdometry(std::vector<std::pair<double, Pose2D>>& trajectory,
                                 const std::vector<std::optional<Pose2D>>& odometry,
                                 const OdometrySmoothingOptions& options) {
  const std::size_t n = trajectory.size();
  if (n < 2 || odometry.size() != n || !(options.weight > 0.0)) return;
  const Links links = odometryLinks(trajectory, odometry, options);
  const std::vector<double>& dx = links.dx_m;
  const std::vector<double>& dy = links.dy_m;
  std::vector<double> mx(n), my(n), w(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    mx[i] = trajectory[i].second.x_m;
    my[i] = trajectory[i].second.y_m;
  }
  for (std::size_t i = 0; i + 1 < n; ++i) w[i] = links.valid[i] ? options.weight : 0.0;
  std::vector<double> x = solveAxis(mx, dx, w), y = solveAxis(my, dy, w);
  const double c2 = options.robust_width_m * options.robust_width_m;
  for (int pass = 0; pass < options.iterations && c2 > 0.0; ++pass) {
    // Iteratively reweighted least squares: a link the smoothed path disagrees with by much counts for little.
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (!links.valid[i]) continue;
      const double ex = x[i + 1] - x[i] - dx[i], ey = y[i + 1] - y[i] - dy[i];
      w[i] = options.weight / (1.0 + (ex * ex + ey * ey) / c2);
    }
    x = solveAxis(mx, dx, w);
    y = solveAxis(my, dy, w);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;  // keep the matched pose rather than a NaN
    trajectory[i].second.x_m = x[i];
    trajectory[i].second.y_m = y[i];
  }
}

}  // namespace slamr
