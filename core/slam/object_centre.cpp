#include "core/slam/object_centre.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace slamr {

namespace {

struct Cell {
  int col;
  int row;
};

struct Fit {
  double x_m = 0.0, y_m = 0.0, residual_m = std::numeric_limits<double>::infinity();
  double angle_rad = 0.0, extent_u_m = 0.0, extent_v_m = 0.0;  // rectangle fits only
};

bool isObstacle(const OccupancyGrid& grid, int col, int row, double threshold) {
  return grid.contains(col, row) && grid.at(col, row) < threshold;
}

std::optional<Cell> nearestObstacle(const OccupancyGrid& grid, double cx, double cy, int radius_cells,
                                    double threshold) {
  std::optional<Cell> best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int dr = -radius_cells; dr <= radius_cells; ++dr) {
    for (int dc = -radius_cells; dc <= radius_cells; ++dc) {
      const int col = static_cast<int>(cx) + dc, row = static_cast<int>(cy) + dr;
      if (!isObstacle(grid, col, row, threshold)) continue;
      const double d2 = (col + 0.5 - cx) * (col + 0.5 - cx) + (row + 0.5 - cy) * (row + 0.5 - cy);
      if (d2 < best_d2 && d2 <= radius_cells * radius_cells) {
        best_d2 = d2;
        best = Cell{col, row};
      }
    }
  }
  return best;
}

// 8-connected obstacle cells from the seed; empty when the blob leaves the disc (a wall or a large structure).
std::vector<Cell> boundedBlob(const OccupancyGrid& grid, Cell seed, int radius_cells, double threshold) {
  std::vector<Cell> blob, stack{seed};
  std::vector<char> seen(static_cast<std::size_t>((2 * radius_cells + 1) * (2 * radius_cells + 1)), 0);
  auto slot = [&](int col, int row) -> char& {
    return seen[static_cast<std::size_t>((row - seed.row + radius_cells) * (2 * radius_cells + 1) +
                                         (col - seed.col + radius_cells))];
  };
  slot(seed.col, seed.row) = 1;
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    blob.push_back(c);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int col = c.col + dc, row = c.row + dr;
        if (!isObstacle(grid, col, row, threshold)) continue;
        if (std::abs(col - seed.col) >= radius_cells || std::abs(row - seed.row) >= radius_cells) return {};
        char& s = slot(col, row);
        if (s) continue;
        s = 1;
        stack.push_back({col, row});
      }
    }
  }
  return blob;
}

// Algebraic (Kåsa) circle fit: x² + y² + D x + E y + F = 0 in least squares.
Fit circleFit(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::MatrixXd A(pts.size(), 3);
  Eigen::VectorXd b(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    A.row(static_cast<Eigen::Index>(i)) << pts[i].x(), pts[i].y(), 1.0;
    b(static_cast<Eigen::Index>(i)) = -(pts[i].squaredNorm());
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  const Eigen::Vector2d c(-0.5 * s(0), -0.5 * s(1));
  const double r2 = c.squaredNorm() - s(2);
  if (!(r2 > 0.0)) return {};
  const double r = std::sqrt(r2);
  double res = 0.0;
  for (const auto& p : pts) res += std::abs((p - c).norm() - r);
  return {c.x(), c.y(), res / static_cast<double>(pts.size())};
}

// Minimum-area rectangle over orientations; the residual is each cell's distance to the nearest side.
Fit rectangleFit(const std::vector<Eigen::Vector2d>& pts) {
  Fit best;
  double best_area = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 45; ++step) {
    const double a = step * (std::numbers::pi / 2.0) / 45.0, c = std::cos(a), s = std::sin(a);
    double min_u = 1e30, max_u = -1e30, min_v = 1e30, max_v = -1e30;
    for (const auto& p : pts) {
      const double u = c * p.x() + s * p.y(), v = -s * p.x() + c * p.y();
      min_u = std::min(min_u, u), max_u = std::max(max_u, u), min_v = std::min(min_v, v), max_v = std::max(max_v, v);
    }
    const double area = (max_u - min_u) * (max_v - min_v);
    if (area >= best_area) continue;
    best_area = area;
    double res = 0.0;
    for (const auto& p : pts) {
      const double u = c * p.x() + s * p.y(), v = -s * p.x() + c * p.y();
      res += std::min({u - min_u, max_u - u, v - min_v, max_v - v});
    }
    const double mu = 0.5 * (min_u + max_u), mv = 0.5 * (min_v + max_v);
    best = {c * mu - s * mv, s * mu + c * mv, res / static_cast<double>(pts.size()), a, max_u - min_u, max_v - min_v};
  }
  return best;
}

// When only one face of a box was ever seen, its depth is unknown: assume a square footprint and move the centre
// behind the face, away from the tag side the reader was on.
Fit behindSingleFace(Fit f, double side_x_m, double side_y_m, const ObjectCentreOptions& options) {
  const double thin = std::min(f.extent_u_m, f.extent_v_m), wide = std::max(f.extent_u_m, f.extent_v_m);
  if (thin > options.single_face_thickness_m) return f;
  // The face's normal is the rectangle's thin axis.
  const double a = f.extent_u_m < f.extent_v_m ? f.angle_rad : f.angle_rad + std::numbers::pi / 2.0;
  double nx = std::cos(a), ny = std::sin(a);
  if (nx * (side_x_m - f.x_m) + ny * (side_y_m - f.y_m) > 0.0) nx = -nx, ny = -ny;
  const double shift = 0.5 * (wide - thin);
  f.x_m += shift * nx;
  f.y_m += shift * ny;
  return f;
}

// The blob reaches past any object's size: an object merged with the wall it stands against, or a wall alone.
std::optional<ObjectCentre> againstWall(const OccupancyGrid& grid, Cell seed, double tag_x_m, double tag_y_m,
                                        double threshold, const ObjectCentreOptions& options,
                                        const std::optional<Pose2D>& reader) {
  const double res = grid.resolution_m();
  const double seed_x = grid.originX_m() + (seed.col + 0.5) * res, seed_y = grid.originY_m() + (seed.row + 0.5) * res;
  // The reader faces the face it reads; without it, the face lies from the tag towards the nearest obstacle.
  const double facing_rad = reader ? reader->heading_rad : std::atan2(seed_y - tag_y_m, seed_x - tag_x_m);
  const auto f = findWallFootprint(grid, seed.col, seed.row, facing_rad, threshold, options.wall);
  if (!f) return std::nullopt;
  return ObjectCentre{f->x_m, f->y_m, false, f->cells};
}

}  // namespace

std::optional<ObjectCentre> findObjectCentre(const OccupancyGrid& grid, double tag_x_m, double tag_y_m,
                                             const ObjectCentreOptions& options, const std::optional<Pose2D>& reader) {
  const double threshold = options.occupied_fraction * OccupancyGrid::kFree;
  const double res = grid.resolution_m();
  const auto seed = nearestObstacle(grid, grid.cellX(tag_x_m), grid.cellY(tag_y_m),
                                    static_cast<int>(std::ceil(options.seed_search_m / res)), threshold);
  if (!seed) return std::nullopt;
  const auto blob = boundedBlob(grid, *seed, static_cast<int>(std::ceil(2.0 * options.max_object_radius_m / res)),
                                threshold);
  if (blob.empty()) return againstWall(grid, *seed, tag_x_m, tag_y_m, threshold, options, reader);
  if (blob.size() < 3) return std::nullopt;
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(blob.size());
  for (const Cell& c : blob) {
    pts.emplace_back(grid.originX_m() + (c.col + 0.5) * res, grid.originY_m() + (c.row + 0.5) * res);
  }
  const Fit circle = circleFit(pts), rect = rectangleFit(pts);
  const bool round = circle.residual_m < rect.residual_m &&
                     std::hypot(circle.x_m - tag_x_m, circle.y_m - tag_y_m) <= options.max_object_radius_m + 0.2;
  Fit f = round ? circle : rect;
  if (!round) f = behindSingleFace(f, reader ? reader->x_m : tag_x_m, reader ? reader->y_m : tag_y_m, options);
  return ObjectCentre{f.x_m, f.y_m, round, static_cast<int>(blob.size())};
}

}  // namespace slamr
