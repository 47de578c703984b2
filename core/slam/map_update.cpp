#include "core/slam/map_update.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>
#include <vector>

namespace slamr {

namespace {

std::uint16_t blend(std::uint16_t cell, int target, int alpha) {
  return static_cast<std::uint16_t>(((256 - alpha) * static_cast<int>(cell) + alpha * target) >> 8);
}

// Target value at distance t_m along a ray whose hit lies at d_m.
int profile(double t_m, double d_m, double half_hole_m) {
  const double off = std::abs(t_m - d_m);
  if (off >= half_hole_m) return OccupancyGrid::kFree;
  return static_cast<int>(OccupancyGrid::kFree * (off / half_hole_m));
}

// integrateRay with the ray's direction (cos, sin of its world bearing) already known.
void drawRay(OccupancyGrid& grid, double from_x_m, double from_y_m, double c, double s, double range_m, bool hit,
             const MapUpdateOptions& options) {
  const double half_hole = 0.5 * options.hole_width_m;
  const double length = hit ? range_m + half_hole : range_m;
  const int x0 = static_cast<int>(std::floor(grid.cellX(from_x_m)));
  const int y0 = static_cast<int>(std::floor(grid.cellY(from_y_m)));
  const int x1 = static_cast<int>(std::floor(grid.cellX(from_x_m + c * length)));
  const int y1 = static_cast<int>(std::floor(grid.cellY(from_y_m + s * length)));
  const int alpha = hit ? options.hit_quality : options.no_return_quality;

  // Bresenham over cells; the distance along the ray follows the major axis.
  const int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
  const int sx = x1 > x0 ? 1 : -1, sy = y1 > y0 ? 1 : -1;
  const int steps = std::max(dx, dy);
  // Distance along the ray of each cell's centre, projected exactly: counting Bresenham steps instead would shift
  // every wall by up to half a cell depending on where the laser sits inside its cell.
  const double res = grid.resolution_m();
  const double ox = grid.cellX(from_x_m) - 0.5, oy = grid.cellY(from_y_m) - 0.5;
  int x = x0, y = y0, err = dx - dy;
  for (int k = 0; k <= steps; ++k) {
    if (grid.contains(x, y)) {
      const double t_m = ((x - ox) * c + (y - oy) * s) * res;
      const int target = hit ? profile(t_m, range_m, half_hole) : OccupancyGrid::kFree;
      grid.at(x, y) = blend(grid.at(x, y), target, alpha);
    }
    const int e2 = 2 * err;
    if (e2 > -dy) {
      err -= dy;
      x += sx;
    }
    if (e2 < dx) {
      err += dx;
      y += sy;
    }
  }
}

}  // namespace

void integrateRay(OccupancyGrid& grid, double from_x_m, double from_y_m, double bearing_rad, double range_m, bool hit,
                  const MapUpdateOptions& options) {
  drawRay(grid, from_x_m, from_y_m, std::cos(bearing_rad), std::sin(bearing_rad), range_m, hit, options);
}

void integrateScan(OccupancyGrid& grid, const Pose2D& robot_pose, const ScanPoints& scan,
                   const MapUpdateOptions& options) {
  const Pose2D laser = robot_pose * scan.laser_offset;
  const double half_hole = 0.5 * options.hole_width_m;
  double min_x = laser.x_m, max_x = laser.x_m, min_y = laser.y_m, max_y = laser.y_m;
  // Each ray's direction is needed twice (the bounding box, then the drawing): one sincos instead of two.
  std::vector<std::pair<double, double>> directions;
  directions.reserve(scan.rays.size());
  for (const ScanRay& ray : scan.rays) {
    const double reach = ray.range_m + (ray.hit ? half_hole : 0.0);
    const double a = laser.heading_rad + ray.bearing_rad;
    directions.emplace_back(std::cos(a), std::sin(a));
    const double ex = laser.x_m + reach * directions.back().first, ey = laser.y_m + reach * directions.back().second;
    min_x = std::min(min_x, ex);
    max_x = std::max(max_x, ex);
    min_y = std::min(min_y, ey);
    max_y = std::max(max_y, ey);
  }
  grid.ensureContains(min_x, min_y, max_x, max_y);
  // No-return rays first, so a hit along the same line is not washed out by the free sweep.
  for (const bool hits : {false, true}) {
    for (std::size_t k = 0; k < scan.rays.size(); ++k) {
      const ScanRay& ray = scan.rays[k];
      if (ray.hit != hits) continue;
      drawRay(grid, laser.x_m, laser.y_m, directions[k].first, directions[k].second, ray.range_m, hits, options);
    }
  }
}

}  // namespace slamr
