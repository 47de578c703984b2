#pragma once
// A small analytic world for estimator tests: a rectangular room with two pillars, scanned by an ideal laser.
// Header-only so Qt-free tests can use it without the simulator.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/common/pose2d.h"
#include "core/types/measurements.h"

namespace slamr::testing {

struct Segment {
  double x1, y1, x2, y2;
};

// An axis-aligned box of half sizes half_w × half_h, its four sides counter-clockwise.
inline void addBox(std::vector<Segment>& walls, double cx, double cy, double half_w, double half_h) {
  walls.push_back({cx - half_w, cy - half_h, cx + half_w, cy - half_h});
  walls.push_back({cx + half_w, cy - half_h, cx + half_w, cy + half_h});
  walls.push_back({cx + half_w, cy + half_h, cx - half_w, cy + half_h});
  walls.push_back({cx - half_w, cy + half_h, cx - half_w, cy - half_h});
}

inline std::vector<Segment> syntheticRoom() {
  std::vector<Segment> walls = {{-3, -2, 4, -2}, {4, -2, 4, 3}, {4, 3, -3, 3}, {-3, 3, -3, -2}};
  // Two pillars break the room's symmetry so the matcher has a unique answer.
  addBox(walls, 1.5, 1.0, 0.3, 0.2);
  addBox(walls, -1.5, -0.8, 0.2, 0.4);
  return walls;
}

// A 2.5 m wide ring corridor round a 6 × 3 m central block (outer walls 12 × 8 m); callers add boxes so that
// each stretch is recognisable.
inline std::vector<Segment> ringCorridor() {
  return {{-6, -4, 6, -4},     {6, -4, 6, 4},     {6, 4, -6, 4},     {-6, 4, -6, -4},
          {-3, -1.5, 3, -1.5}, {3, -1.5, 3, 1.5}, {3, 1.5, -3, 1.5}, {-3, 1.5, -3, -1.5}};
}

inline double castRay(const std::vector<Segment>& walls, double ox, double oy, double angle_rad) {
  const double dx = std::cos(angle_rad), dy = std::sin(angle_rad);
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& w : walls) {
    const double ex = w.x2 - w.x1, ey = w.y2 - w.y1;
    const double denom = dx * ey - dy * ex;
    if (std::abs(denom) < 1e-12) continue;
    const double t = ((w.x1 - ox) * ey - (w.y1 - oy) * ex) / denom;
    const double u = ((w.x1 - ox) * dy - (w.y1 - oy) * dx) / denom;
    if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best;
}

// A 360-beam, 1° scan from robot_pose (laser at the robot centre), ranges beyond 80 m reported as no-return.
inline LaserScan scanFrom(const std::vector<Segment>& walls, const Pose2D& robot_pose, double time_s,
                          const Pose2D& odometry_pose) {
  LaserScan scan;
  scan.time_s = time_s;
  scan.angle_min_rad = -std::numbers::pi;
  scan.angle_increment_rad = std::numbers::pi / 180.0;
  scan.range_min_m = 0.05f;
  scan.range_max_m = 80.0f;
  scan.has_odometry = true;
  scan.odometry_pose = odometry_pose;
  for (int i = 0; i < 360; ++i) {
    const double r = castRay(walls, robot_pose.x_m, robot_pose.y_m, robot_pose.heading_rad + scan.bearing_rad(i));
    scan.ranges_m.push_back(std::isfinite(r) ? static_cast<float>(r) : 81.0f);
  }
  return scan;
}

}  // namespace slamr::testing
