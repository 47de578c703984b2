#include "core/slam/wall_object_footprint.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace slamr {

namespace {

// One obstacle cell around the tag, in the wall frame: u along the wall, v away from the reader (into the wall),
// both from the seed cell's centre.
struct FootprintCell {
  int col;
  int row;
  double u;
  double v;
  bool wall = false;
};

struct WallFrame {
  Eigen::Vector2d origin;
  Eigen::Vector2d along;  // u
  Eigen::Vector2d into;   // v
};

std::vector<Eigen::Vector2d> obstaclePoints(const OccupancyGrid& grid, int seed_col, int seed_row, int half_cells,
                                            double obstacle_below, std::vector<std::pair<int, int>>& cells) {
  std::vector<Eigen::Vector2d> pts;
  const double res = grid.resolution_m();
  for (int row = seed_row - half_cells; row <= seed_row + half_cells; ++row) {
    for (int col = seed_col - half_cells; col <= seed_col + half_cells; ++col) {
      if (!grid.contains(col, row) || grid.at(col, row) >= obstacle_below) continue;
      pts.emplace_back(grid.originX_m() + (col + 0.5) * res, grid.originY_m() + (row + 0.5) * res);
      cells.emplace_back(col, row);
    }
  }
  return pts;
}

// How sharply the cells line up along the two axes of angle a: walls and faces parallel to an axis pile into few
// bins of the projections, so the sum of squared bin counts peaks at the walls' direction.
double alignmentScore(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& centre, double a, double bin_m) {
  const double c = std::cos(a), s = std::sin(a);
  std::vector<int> u_bins, v_bins;
  double max_r = 0.0;
  for (const auto& p : pts) max_r = std::max(max_r, (p - centre).lpNorm<Eigen::Infinity>());
  const int n = 2 * static_cast<int>(std::ceil(1.5 * max_r / bin_m)) + 2;
  u_bins.assign(static_cast<std::size_t>(n), 0);
  v_bins.assign(static_cast<std::size_t>(n), 0);
  for (const auto& p : pts) {
    const Eigen::Vector2d d = p - centre;
    const int iu = static_cast<int>(std::floor((c * d.x() + s * d.y()) / bin_m)) + n / 2;
    const int iv = static_cast<int>(std::floor((-s * d.x() + c * d.y()) / bin_m)) + n / 2;
    if (iu >= 0 && iu < n) ++u_bins[static_cast<std::size_t>(iu)];
    if (iv >= 0 && iv < n) ++v_bins[static_cast<std::size_t>(iv)];
  }
  double score = 0.0;
  for (int k : u_bins) score += static_cast<double>(k) * k;
  for (int k : v_bins) score += static_cast<double>(k) * k;
  return score;
}

// The walls' direction near facing_rad (coarse search within 20 degrees, then a fine one), as the axis that points
// most nearly along facing_rad.
double wallNormal(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& centre, double facing_rad,
                  double bin_m) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  double best = facing_rad, best_score = -1.0;
  for (double a = facing_rad - 20.0 * kDeg; a <= facing_rad + 20.0 * kDeg; a += 0.5 * kDeg) {
    const double score = alignmentScore(pts, centre, a, bin_m);
    if (score > best_score) best_score = score, best = a;
  }
  const double coarse = best;
  for (double a = coarse - 0.5 * kDeg; a <= coarse + 0.5 * kDeg; a += 0.05 * kDeg) {
    const double score = alignmentScore(pts, centre, a, bin_m);
    if (score > best_score) best_score = score, best = a;
  }
  return best;
}

// The strongest line of cells along one axis (value(cell) within [lo, hi]), among cells that pass `use`; nullopt
// when fewer than min_cells line up there.
template <typename Value, typename Use>
std::optional<double> strongestLine(const std::vector<FootprintCell>& cells, Value value, Use use, double lo, double hi,
                                    double bin_m, double band_m, int min_cells) {
  const int n = static_cast<int>(std::ceil((hi - lo) / bin_m)) + 1;
  if (n <= 0) return std::nullopt;
  std::vector<int> bins(static_cast<std::size_t>(n), 0);
  for (const auto& c : cells) {
    const double x = value(c);
    if (!use(c) || x < lo || x > hi) continue;
    ++bins[static_cast<std::size_t>(std::clamp(static_cast<int>((x - lo) / bin_m), 0, n - 1))];
  }
  int best = -1, best_count = 0;
  for (int i = 0; i < n; ++i) {
    const int count = bins[static_cast<std::size_t>(i)] + (i > 0 ? bins[static_cast<std::size_t>(i - 1)] : 0) +
                      (i + 1 < n ? bins[static_cast<std::size_t>(i + 1)] : 0);
    if (count > best_count) best_count = count, best = i;
  }
  if (best < 0 || best_count < min_cells) return std::nullopt;
  // The line's position: the mean of the cells in its band (a wall blurred by range noise is a few cells thick).
  const double peak = lo + (best + 0.5) * bin_m;
  double sum = 0.0;
  int count = 0;
  for (const auto& c : cells) {
    const double x = value(c);
    if (use(c) && std::abs(x - peak) <= band_m) sum += x, ++count;
  }
  return count > 0 ? sum / count : peak;
}

// 8-connected cells from the seed (index 0 of `cells` order is not assumed), skipping wall cells.
std::vector<std::size_t> protrusion(const std::vector<FootprintCell>& cells, std::size_t seed, int seed_col,
                                    int seed_row, int half_cells) {
  const int side = 2 * half_cells + 1;
  std::vector<int> at(static_cast<std::size_t>(side) * side, -1);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].wall) continue;
    at[static_cast<std::size_t>((cells[i].row - seed_row + half_cells) * side + cells[i].col - seed_col + half_cells)] =
        static_cast<int>(i);
  }
  std::vector<std::size_t> out, stack;
  if (cells[seed].wall) return out;
  stack.push_back(seed);
  at[static_cast<std::size_t>(half_cells * side + half_cells)] = -1;
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    out.push_back(i);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int col = cells[i].col + dc - seed_col + half_cells, row = cells[i].row + dr - seed_row + half_cells;
        if (col < 0 || row < 0 || col >= side || row >= side) continue;
        int& slot = at[static_cast<std::size_t>(row * side + col)];
        if (slot < 0) continue;
        stack.push_back(static_cast<std::size_t>(slot));
        slot = -1;
      }
    }
  }
  return out;
}

struct Extent {
  double u0 = 1e30, u1 = -1e30, v0 = 1e30, v1 = -1e30;
};

// Over the cells in front of v_max only: next to the wall line, the wall's own blur (wider than its band where the
// range is long) joins the object's sides and would stretch the object along the wall.
Extent extentOf(const std::vector<FootprintCell>& cells, const std::vector<std::size_t>& part, double v_max) {
  Extent e;
  for (std::size_t i : part) {
    if (cells[i].v > v_max) continue;
    e.u0 = std::min(e.u0, cells[i].u), e.u1 = std::max(e.u1, cells[i].u);
    e.v0 = std::min(e.v0, cells[i].v), e.v1 = std::max(e.v1, cells[i].v);
  }
  return e;
}

}  // namespace

std::optional<WallFootprint> findWallFootprint(const OccupancyGrid& grid, int seed_col, int seed_row, double facing_rad,
                                               double obstacle_below, const WallFootprintOptions& options) {
  const double res = grid.resolution_m(), bin = std::max(res, 0.01);
  const int half = static_cast<int>(std::ceil(options.window_m / res));
  std::vector<std::pair<int, int>> index;
  const auto pts = obstaclePoints(grid, seed_col, seed_row, half, obstacle_below, index);
  if (pts.size() < 3) return std::nullopt;
  const Eigen::Vector2d origin(grid.originX_m() + (seed_col + 0.5) * res, grid.originY_m() + (seed_row + 0.5) * res);
  const double normal = wallNormal(pts, origin, facing_rad, bin);
  const WallFrame frame{origin, {-std::sin(normal), std::cos(normal)}, {std::cos(normal), std::sin(normal)}};
  std::vector<FootprintCell> cells;
  cells.reserve(pts.size());
  std::size_t seed = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d d = pts[i] - frame.origin;
    cells.push_back({index[i].first, index[i].second, d.dot(frame.along), d.dot(frame.into)});
    if (index[i].first == seed_col && index[i].second == seed_row) seed = i;
  }
  auto u_of = [](const FootprintCell& c) { return c.u; };
  auto v_of = [](const FootprintCell& c) { return c.v; };
  // The front face: the cells beside the seed, across the face's blur.
  const auto front = strongestLine(
      cells, v_of, [](const FootprintCell& c) { return std::abs(c.u) < 0.2; }, -0.05, 0.05, bin, 0.03, 3);
  const double v_front = front.value_or(0.0);
  const auto back = strongestLine(
      cells, v_of, [](const FootprintCell&) { return true; }, v_front + options.min_depth_m,
      v_front + options.max_depth_m, bin, options.wall_band_m, options.min_wall_cells);
  if (!back) return std::nullopt;
  for (auto& c : cells) c.wall = std::abs(c.v - *back) <= options.wall_band_m;
  WallFootprint out;
  out.walls = 1;
  // A side wall (a corner) runs on past the front face towards the reader; the object's own sides do not.
  std::vector<double> sides;
  auto part = protrusion(cells, seed, seed_col, seed_row, half);
  for (int k = 0; k < 2 && !part.empty(); ++k) {
    std::vector<char> in_part(cells.size(), 0);
    for (std::size_t i : part) in_part[i] = 1;
    const auto side = strongestLine(
        cells, u_of,
        [&](const FootprintCell& c) {
          return in_part[static_cast<std::size_t>(&c - cells.data())] && c.v < v_front - 0.1;
        },
        -options.window_m, options.window_m, bin, options.wall_band_m, options.min_wall_cells);
    if (!side) break;
    for (auto& c : cells) c.wall = c.wall || std::abs(c.u - *side) <= options.wall_band_m;
    sides.push_back(*side);
    ++out.walls;
    part = protrusion(cells, seed, seed_col, seed_row, half);
  }
  if (part.size() < 3) return std::nullopt;
  Extent e = extentOf(cells, part, *back - 2.0 * options.wall_band_m);
  if (e.u1 < e.u0) return std::nullopt;
  for (double s : sides) {
    if (std::abs(e.u0 - s) <= options.touch_m) e.u0 = s;
    if (std::abs(e.u1 - s) <= options.touch_m) e.u1 = s;
  }
  // The object merged with the wall in one blob, so it stands on the wall line, even where its far side faces
  // were seen short of it (a corner cabinet's free side is seen only at a grazing angle, after the turn).
  const double v_back = *back;
  // The front face's mean line, not its nearest cell: range noise blurs the face towards the reader too.
  const double front_v = v_front;
  if (v_back - front_v < options.min_depth_m - options.wall_band_m || e.u1 - e.u0 < 0.05) return std::nullopt;
  const Eigen::Vector2d centre =
      frame.origin + frame.along * (0.5 * (e.u0 + e.u1)) + frame.into * (0.5 * (front_v + v_back));
  out.x_m = centre.x();
  out.y_m = centre.y();
  out.along_m = e.u1 - e.u0;
  out.depth_m = v_back - front_v;
  out.cells = static_cast<int>(part.size());
  return out;
}

}  // namespace slamr
