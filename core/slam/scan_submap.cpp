#include "core/slam/scan_submap.h"

#include <cmath>

namespace slamr {

std::int64_t ScanSubmap::cellKey(double x_m, double y_m) const {
  const auto col = static_cast<std::int64_t>(std::floor(x_m / m_cell_m));
  const auto row = static_cast<std::int64_t>(std::floor(y_m / m_cell_m));
  return (col << 32) ^ (row & 0xffffffff);
}

void ScanSubmap::addScan(const Pose2D& pose, const std::vector<Point2f>& hits_robot) {
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  for (const Point2f& p : hits_robot) {
    const double x = pose.x_m + c * p.x_m - s * p.y_m;
    const double y = pose.y_m + s * p.x_m + c * p.y_m;
    if (m_cells.insert(cellKey(x, y)).second) m_points.push_back({static_cast<float>(x), static_cast<float>(y)});
  }
}

std::vector<Point2f> ScanSubmap::pointsFrom(const Pose2D& pose) const {
  const Pose2D to_robot = pose.inverse();
  const double c = std::cos(to_robot.heading_rad), s = std::sin(to_robot.heading_rad);
  std::vector<Point2f> out;
  out.reserve(m_points.size());
  for (const Point2f& p : m_points) {
    out.push_back({static_cast<float>(to_robot.x_m + c * p.x_m - s * p.y_m),
                   static_cast<float>(to_robot.y_m + s * p.x_m + c * p.y_m)});
  }
  return out;
}

}  // namespace slamr
