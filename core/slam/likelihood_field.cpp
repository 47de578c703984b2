#include "core/slam/likelihood_field.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace slamr {

LikelihoodField::LikelihoodField(double resolution_m, double min_x_m, double min_y_m, double max_x_m,
                                 double max_y_m, std::vector<float> storage)
    : m_resolution_m(resolution_m), m_origin_x_m(min_x_m), m_origin_y_m(min_y_m), m_values(std::move(storage)) {
  m_width = std::max(1, static_cast<int>(std::ceil((max_x_m - min_x_m) / resolution_m)));
  m_height = std::max(1, static_cast<int>(std::ceil((max_y_m - min_y_m) / resolution_m)));
  m_values.assign(static_cast<std::size_t>(m_width) * static_cast<std::size_t>(m_height), 0.0f);
}

void LikelihoodField::addPoints(const Pose2D& robot_pose, const std::vector<Point2f>& hits_robot, double sigma_m) {
  const double sigma_cells = sigma_m / m_resolution_m;
  const int radius = std::max(1, static_cast<int>(std::ceil(2.5 * sigma_cells)));
  const double inv_two_sigma2 = 1.0 / (2.0 * sigma_cells * sigma_cells);
  std::vector<float> gx(static_cast<std::size_t>(2 * radius + 1)), gy(gx.size());
  for (const Point2f& p : hits_robot) {
    double wx = 0.0, wy = 0.0;
    robot_pose.transformPoint(p.x_m, p.y_m, wx, wy);
    const double cx = cellX(wx), cy = cellY(wy);
    const int ci = static_cast<int>(std::floor(cx)), cj = static_cast<int>(std::floor(cy));
    if (ci + radius < 0 || cj + radius < 0 || ci - radius >= m_width || cj - radius >= m_height) continue;
    // The Gaussian is separable: 2(2r+1) exponentials per hit instead of (2r+1)².
    for (int k = -radius; k <= radius; ++k) {
      const double dx = ci + k + 0.5 - cx, dy = cj + k + 0.5 - cy;
      gx[static_cast<std::size_t>(k + radius)] = static_cast<float>(std::exp(-dx * dx * inv_two_sigma2));
      gy[static_cast<std::size_t>(k + radius)] = static_cast<float>(std::exp(-dy * dy * inv_two_sigma2));
    }
    for (int j = std::max(0, cj - radius); j <= std::min(m_height - 1, cj + radius); ++j) {
      const float wy_k = gy[static_cast<std::size_t>(j - cj + radius)];
      float* row = &m_values[index(0, j)];
      for (int i = std::max(0, ci - radius); i <= std::min(m_width - 1, ci + radius); ++i) {
        row[i] = std::max(row[i], wy_k * gx[static_cast<std::size_t>(i - ci + radius)]);
      }
    }
  }
}

double LikelihoodField::sample(double x_m, double y_m, double& d_dx, double& d_dy) const {
  const double u = cellX(x_m) - 0.5, v = cellY(y_m) - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const int i = static_cast<int>(fu), j = static_cast<int>(fv);
  const double tx = u - fu, ty = v - fv;
  const double v00 = at(i, j), v10 = at(i + 1, j), v01 = at(i, j + 1), v11 = at(i + 1, j + 1);
  const double bottom = v00 + tx * (v10 - v00);
  const double top = v01 + tx * (v11 - v01);
  d_dx = ((1.0 - ty) * (v10 - v00) + ty * (v11 - v01)) / m_resolution_m;
  d_dy = (top - bottom) / m_resolution_m;
  return bottom + ty * (top - bottom);
}

double LikelihoodField::score(const Pose2D& robot_pose, const std::vector<Point2f>& hits_robot) const {
  if (hits_robot.empty()) return 0.0;
  double sum = 0.0, gx = 0.0, gy = 0.0;
  for (const Point2f& p : hits_robot) {
    double wx = 0.0, wy = 0.0;
    robot_pose.transformPoint(p.x_m, p.y_m, wx, wy);
    sum += sample(wx, wy, gx, gy);
  }
  return sum / static_cast<double>(hits_robot.size());
}

Pose2D refineOnField(const LikelihoodField& field, const std::vector<Point2f>& hits_robot, const Pose2D& start,
                     int iterations) {
  Pose2D best = start;
  double best_score = field.score(start, hits_robot);
  for (int iter = 0; iter < iterations; ++iter) {
    const double c = std::cos(best.heading_rad), s = std::sin(best.heading_rad);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const Point2f& q : hits_robot) {
      const double wx = best.x_m + c * q.x_m - s * q.y_m, wy = best.y_m + s * q.x_m + c * q.y_m;
      double gx = 0.0, gy = 0.0;
      const double r = 1.0 - field.sample(wx, wy, gx, gy);
      // d r / d pose = -grad f · d(point)/d(pose)
      const Eigen::Vector3d j(-gx, -gy, -(gx * (-s * q.x_m - c * q.y_m) + gy * (c * q.x_m - s * q.y_m)));
      h.noalias() += j * j.transpose();
      g.noalias() += j * r;
    }
    h.diagonal() += Eigen::Vector3d::Constant(1e-9) + 1e-2 * h.diagonal();
    const Eigen::Vector3d delta = -h.ldlt().solve(g);
    if (!delta.allFinite()) break;
    const Pose2D candidate{best.x_m + delta.x(), best.y_m + delta.y(), normalizeAngle(best.heading_rad + delta.z())};
    const double sc = field.score(candidate, hits_robot);
    if (sc <= best_score) break;
    best = candidate;
    best_score = sc;
  }
  return best;
}

}  // namespace slamr
