#include "core/eval/trajectory_error.h"

#include <algorithm>
#include <cmath>

namespace slamr {

Pose2D alignSe2(const std::vector<Pose2D>& estimate, const std::vector<Pose2D>& truth) {
  const std::size_t n = std::min(estimate.size(), truth.size());
  if (n == 0) return {};
  double ex = 0, ey = 0, tx = 0, ty = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ex += estimate[i].x_m, ey += estimate[i].y_m, tx += truth[i].x_m, ty += truth[i].y_m;
  }
  ex /= n, ey /= n, tx /= n, ty /= n;
  // In 2D the optimal rotation has a closed form: atan2 of the summed cross and dot products.
  double dot = 0, cross = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = estimate[i].x_m - ex, ay = estimate[i].y_m - ey;
    const double bx = truth[i].x_m - tx, by = truth[i].y_m - ty;
    dot += ax * bx + ay * by;
    cross += ax * by - ay * bx;
  }
  const double theta = (dot == 0.0 && cross == 0.0) ? 0.0 : std::atan2(cross, dot);
  const double c = std::cos(theta), s = std::sin(theta);
  return {tx - (c * ex - s * ey), ty - (s * ex + c * ey), theta};
}

AbsoluteTrajectoryError absoluteTrajectoryError(const std::vector<Pose2D>& estimate,
                                                const std::vector<Pose2D>& truth) {
  AbsoluteTrajectoryError out;
  out.poses = std::min(estimate.size(), truth.size());
  if (out.poses == 0) return out;
  out.alignment = alignSe2(estimate, truth);
  double sum = 0, sum2 = 0, heading2 = 0;
  for (std::size_t i = 0; i < out.poses; ++i) {
    const Pose2D a = out.alignment * estimate[i];
    const double e = std::hypot(a.x_m - truth[i].x_m, a.y_m - truth[i].y_m);
    const double h = std::abs(normalizeAngle(a.heading_rad - truth[i].heading_rad));
    sum += e;
    sum2 += e * e;
    heading2 += h * h;
    out.max_m = std::max(out.max_m, e);
    out.heading_max_rad = std::max(out.heading_max_rad, h);
    out.final_error_m = e;
    out.final_heading_error_rad = h;
  }
  out.mean_m = sum / out.poses;
  out.rms_m = std::sqrt(sum2 / out.poses);
  out.heading_rms_rad = std::sqrt(heading2 / out.poses);
  return out;
}

}  // namespace slamr
