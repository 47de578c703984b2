#pragma once
// A planned path in the map frame, metres: the plain data the planner produces and the follower consumes.
#include <cmath>
#include <vector>

namespace slamr::nav {

struct PathPoint {
  double x_m = 0.0;
  double y_m = 0.0;
};

struct NavPath {
  std::vector<PathPoint> points;  // start first, goal last

  bool empty() const { return points.empty(); }
  double length_m() const {
    double total = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
      total += std::hypot(points[i].x_m - points[i - 1].x_m, points[i].y_m - points[i - 1].y_m);
    return total;
  }
};

}  // namespace slamr::nav
