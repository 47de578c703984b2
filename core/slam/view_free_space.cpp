#include "core/slam/view_free_space.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slamr {

namespace {

// The median bearing step between neighbouring hits (in scan order), leaving out gaps where beams returned nothing.
double medianBeamStep_rad(const std::vector<double>& bearings_rad) {
  std::vector<double> steps;
  for (std::size_t k = 1; k < bearings_rad.size(); ++k) {
    const double d = std::abs(bearings_rad[k] - bearings_rad[k - 1]);
    if (d > 0.0 && d < 5.0 * std::numbers::pi / 180.0) steps.push_back(d);
  }
  if (steps.empty()) return 0.0;
  auto middle = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
  std::nth_element(steps.begin(), middle, steps.end());
  return *middle;
}

}  // namespace

ViewFreeSpace::ViewFreeSpace(const std::vector<Point2f>& hits_robot, const Pose2D& laser_offset,
                             const ViewFreeSpaceOptions& options)
    : m_options(options), m_laser_inverse(laser_offset.inverse()) {
  std::vector<double> bearings_rad, ranges_m;
  bearings_rad.reserve(hits_robot.size());
  ranges_m.reserve(hits_robot.size());
  for (const Point2f& p : hits_robot) {
    double x = 0.0, y = 0.0;
    m_laser_inverse.transformPoint(p.x_m, p.y_m, x, y);
    bearings_rad.push_back(std::atan2(y, x));
    ranges_m.push_back(std::hypot(x, y));
  }
  m_bin_rad = std::max(options.min_bin_rad, options.bins_per_beam * medianBeamStep_rad(bearings_rad));
  m_nearest_m.assign(static_cast<std::size_t>(std::ceil(2.0 * std::numbers::pi / m_bin_rad)), 0.0f);
  for (std::size_t k = 0; k < bearings_rad.size(); ++k) {
    float& nearest = m_nearest_m[static_cast<std::size_t>(binOf(bearings_rad[k]))];
    const auto r = static_cast<float>(ranges_m[k]);
    nearest = nearest == 0.0f ? r : std::min(nearest, r);
  }
}

int ViewFreeSpace::binOf(double bearing_rad) const {
  const int n = static_cast<int>(m_nearest_m.size());
  const int k = static_cast<int>(std::floor((bearing_rad + std::numbers::pi) / m_bin_rad));
  return ((k % n) + n) % n;
}

bool ViewFreeSpace::sawThrough(double x_m, double y_m) const {
  double x = 0.0, y = 0.0;
  m_laser_inverse.transformPoint(x_m, y_m, x, y);
  const double r = std::hypot(x, y);
  if (r < m_options.min_range_m) return false;
  const int n = static_cast<int>(m_nearest_m.size());
  const int k = binOf(std::atan2(y, x));
  for (const int d : {-1, 0, 1}) {
    const float nearest = m_nearest_m[static_cast<std::size_t>((k + d + n) % n)];
    if (nearest == 0.0f || r > nearest - m_options.margin_m) return false;
  }
  return true;
}

}  // namespace slamr
