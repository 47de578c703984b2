#pragma once
// Scans for navigation tests: a URG-like fan (±120°, 0.35° steps, 5.6 m) ray-cast against line segments given
// in the world frame, from a laser mounted 0.16 m ahead of the robot centre as on the simulated P3-AT.
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/common/pose2d.h"
#include "core/types/measurements.h"

namespace slamr::nav::testing {

struct Segment {
  double x0_m, y0_m, x1_m, y1_m;
};

// Distance along the ray (ox, oy) + t (dx, dy) to the segment, or infinity.
inline double rayHit(double ox, double oy, double dx, double dy, const Segment& s) {
  const double ex = s.x1_m - s.x0_m, ey = s.y1_m - s.y0_m;
  const double denom = dx * ey - dy * ex;
  if (std::abs(denom) < 1e-12) return std::numeric_limits<double>::infinity();
  const double t = ((s.x0_m - ox) * ey - (s.y0_m - oy) * ex) / denom;
  const double u = ((s.x0_m - ox) * dy - (s.y0_m - oy) * dx) / denom;
  return (t > 0.0 && u >= 0.0 && u <= 1.0) ? t : std::numeric_limits<double>::infinity();
}

inline LaserScan fakeScan(const Pose2D& robot, const std::vector<Segment>& world, double time_s) {
  LaserScan scan;
  scan.time_s = time_s;
  scan.laser_offset = {0.16, 0.0, 0.0};
  scan.angle_increment_rad = 2.0 * std::numbers::pi / 1024.0;
  scan.angle_min_rad = -341 * scan.angle_increment_rad;
  scan.range_min_m = 0.02f;
  scan.range_max_m = 5.6f;
  const Pose2D laser = robot * scan.laser_offset;
  for (int i = 0; i <= 682; ++i) {
    const double a = laser.heading_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : world) best = std::min(best, rayHit(laser.x_m, laser.y_m, std::cos(a), std::sin(a), s));
    scan.ranges_m.push_back(best < 5.6 ? static_cast<float>(best) : 0.0f);  // 0: no return, as the URG driver
  }
  return scan;
}

}  // namespace slamr::nav::testing
