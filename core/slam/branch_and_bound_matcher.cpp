#include "core/slam/branch_and_bound_matcher.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace slamr {

namespace {

constexpr double kPi = 3.141592653589793;

// Bearing step so that the farthest hit moves by about one cell between rotations.
double angularStep_rad(const std::vector<Point2f>& hits, double resolution_m) {
  double max_range = resolution_m;
  for (const Point2f& p : hits) max_range = std::max(max_range, std::hypot(double(p.x_m), double(p.y_m)));
  const double c = 1.0 - resolution_m * resolution_m / (2.0 * max_range * max_range);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

}  // namespace

BranchAndBoundMatcher::BranchAndBoundMatcher(const LikelihoodField& field, const BranchAndBoundOptions& options,
                                             std::vector<std::vector<float>>* pyramid_storage)
    : m_field(field), m_options(options), m_pyramid(pyramid_storage ? *pyramid_storage : m_own_pyramid) {
  m_window_cells = std::max(1, static_cast<int>(std::ceil(options.window_xy_m / field.resolution_m())));
  // Enough levels that the top one covers the window in a handful of blocks.
  while ((1 << (m_levels - 1)) < m_window_cells && m_levels < 8) ++m_levels;
  m_pad = (1 << (m_levels - 1)) + m_window_cells + 1;
  m_padded_width = field.width() + 2 * m_pad;
  m_padded_height = field.height() + 2 * m_pad;
  const std::size_t size = static_cast<std::size_t>(m_padded_width) * static_cast<std::size_t>(m_padded_height);
  if (m_pyramid.size() < static_cast<std::size_t>(m_levels)) m_pyramid.resize(static_cast<std::size_t>(m_levels));
  m_pyramid[0].assign(size, 0.0f);
  for (int row = 0; row < field.height(); ++row) {
    const float* src = &field.values()[static_cast<std::size_t>(row) * static_cast<std::size_t>(field.width())];
    std::copy(src, src + field.width(),
              &m_pyramid[0][static_cast<std::size_t>(row + m_pad) * m_padded_width + m_pad]);
  }
  for (int h = 1; h < m_levels; ++h) buildLevel(h);
}

// A 2^h block is the union of four 2^(h-1) blocks: one max per cell per level. Every cell is written, so the
// buffer needs no clearing; the edge cells (whose right or upper half lies off the lattice) are split off so the
// main loop has no branches.
void BranchAndBoundMatcher::buildLevel(int level) {
  const std::vector<float>& prev = m_pyramid[static_cast<std::size_t>(level - 1)];
  std::vector<float>& cur = m_pyramid[static_cast<std::size_t>(level)];
  cur.resize(prev.size());
  const int half = 1 << (level - 1);
  const int w = m_padded_width, inner = std::max(0, w - half);
  for (int row = 0; row < m_padded_height; ++row) {
    const float* a = &prev[static_cast<std::size_t>(row) * w];
    float* out = &cur[static_cast<std::size_t>(row) * w];
    if (row + half < m_padded_height) {
      const float* b = a + static_cast<std::size_t>(half) * w;
      for (int col = 0; col < inner; ++col) {
        out[col] = std::max(std::max(a[col], a[col + half]), std::max(b[col], b[col + half]));
      }
      for (int col = inner; col < w; ++col) out[col] = std::max(a[col], b[col]);
    } else {
      for (int col = 0; col < inner; ++col) out[col] = std::max(a[col], a[col + half]);
      for (int col = inner; col < w; ++col) out[col] = a[col];
    }
  }
}

float BranchAndBoundMatcher::levelScore(int level, const RotatedPoints& points, int dx, int dy) const {
  const std::vector<float>& grid = m_pyramid[static_cast<std::size_t>(level)];
  float sum = 0.0f;
  if (points.inside) {
    // Same terms in the same order as below, without the bounds test the padding makes redundant.
    const float* g = grid.data();
    const std::ptrdiff_t shift = static_cast<std::ptrdiff_t>(dy) * m_padded_width + dx;
    for (const int i : points.linear) sum += g[i + shift];
    return sum;
  }
  const std::vector<int>& cells = points.cells;
  for (std::size_t k = 0; k + 1 < cells.size(); k += 2) {
    const int col = cells[k] + dx, row = cells[k + 1] + dy;
    if (col < 0 || row < 0 || col >= m_padded_width || row >= m_padded_height) continue;
    sum += grid[static_cast<std::size_t>(row) * m_padded_width + col];
  }
  return sum;
}

bool BranchAndBoundMatcher::Exclusions::excludes(int rotation, int dx, int dy) const {
  for (int k = 0; k < count; ++k) {
    const Exclusion& e = items[k];
    double turn = std::abs(rotation - e.rotation);
    if (wrap_rotations > 0.0) turn = std::min(turn, std::abs(wrap_rotations - turn));
    if (turn <= e.rotation_cells && std::abs(dx - e.dx) <= e.xy_cells && std::abs(dy - e.dy) <= e.xy_cells) return true;
  }
  return false;
}

void BranchAndBoundMatcher::search(const CellPoints& points, Candidate candidate, int level,
                                   const Exclusions& exclusions, Candidate& best) const {
  if (level == 0) {
    if (candidate.score > best.score && !exclusions.excludes(candidate.rotation, candidate.dx, candidate.dy))
      best = candidate;
    return;
  }
  const int half = 1 << (level - 1);
  Candidate children[4];
  int count = 0;
  for (int oy = 0; oy < 2; ++oy) {
    for (int ox = 0; ox < 2; ++ox) {
      const int dx = candidate.dx + ox * half, dy = candidate.dy + oy * half;
      if (dx > m_window_cells || dy > m_window_cells) continue;
      const RotatedPoints& rotated = points[static_cast<std::size_t>(candidate.rotation)];
      children[count++] = {candidate.rotation, dx, dy, levelScore(level - 1, rotated, dx, dy)};
    }
  }
  // Insertion sort, best first: four elements at most.
  for (int a = 1; a < count; ++a) {
    for (int b = a; b > 0 && children[b].score > children[b - 1].score; --b) std::swap(children[b], children[b - 1]);
  }
  for (int k = 0; k < count; ++k) {
    if (children[k].score <= best.score) break;  // bounds only shrink downwards: the rest cannot win
    search(points, children[k], level - 1, exclusions, best);
  }
}

BranchAndBoundMatcher::Candidate BranchAndBoundMatcher::run(const CellPoints& points, float min_total,
                                                            const Exclusions& exclusions) const {
  const int top = m_levels - 1, step = 1 << top;
  std::vector<Candidate> roots;
  for (int r = 0; r < static_cast<int>(points.size()); ++r) {
    for (int dy = -m_window_cells; dy <= m_window_cells; dy += step) {
      for (int dx = -m_window_cells; dx <= m_window_cells; dx += step) {
        roots.push_back({r, dx, dy, levelScore(top, points[static_cast<std::size_t>(r)], dx, dy)});
      }
    }
  }
  // Stable order keeps ties deterministic.
  std::stable_sort(roots.begin(), roots.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  Candidate best{-1, 0, 0, min_total};
  for (const Candidate& root : roots) {
    if (root.score <= best.score) break;
    search(points, root, top, exclusions, best);
  }
  return best;
}

BranchAndBoundResult BranchAndBoundMatcher::match(const std::vector<Point2f>& hits_robot, const Pose2D& guess,
                                                  double rival_ratio, int max_rivals, double more_rivals_ratio) const {
  BranchAndBoundResult result;
  if (hits_robot.empty()) return result;
  const double res = m_field.resolution_m();
  const double step = angularStep_rad(hits_robot, res);
  const int rotations = std::max(0, static_cast<int>(std::ceil(m_options.window_heading_rad / step)));
  CellPoints points(static_cast<std::size_t>(2 * rotations + 1));
  for (int r = -rotations; r <= rotations; ++r) {
    const Pose2D pose{guess.x_m, guess.y_m, normalizeAngle(guess.heading_rad + r * step)};
    RotatedPoints& rotated = points[static_cast<std::size_t>(r + rotations)];
    rotated.cells.reserve(2 * hits_robot.size());
    rotated.linear.reserve(hits_robot.size());
    for (const Point2f& p : hits_robot) {
      double wx = 0.0, wy = 0.0;
      pose.transformPoint(p.x_m, p.y_m, wx, wy);
      const int col = static_cast<int>(std::floor(m_field.cellX(wx)));
      const int row = static_cast<int>(std::floor(m_field.cellY(wy)));
      rotated.inside = rotated.inside && col >= 0 && row >= 0 && col < m_field.width() && row < m_field.height();
      rotated.cells.push_back(col + m_pad);
      rotated.cells.push_back(row + m_pad);
      rotated.linear.push_back((row + m_pad) * m_padded_width + col + m_pad);
    }
  }
  const double n = static_cast<double>(hits_robot.size());
  Exclusions exclusions;
  // A window of a whole turn or more holds the same heading at both ends: without the wrap a winner near the
  // window's edge is its own rival there, and a whole-map search calls every such place ambiguous.
  if (2.0 * rotations * step >= 2.0 * kPi) exclusions.wrap_rotations = 2.0 * kPi / step;
  const Candidate best = run(points, static_cast<float>(m_options.min_score * n), exclusions);
  if (best.rotation < 0) return result;
  result.found = true;
  result.score = best.score / n;
  const auto poseOf = [&](const Candidate& c) {
    const double heading = guess.heading_rad + (c.rotation - rotations) * step;
    return Pose2D{guess.x_m + c.dx * res, guess.y_m + c.dy * res, normalizeAngle(heading)};
  };
  result.pose = poseOf(best);
  const int rotation_cells = static_cast<int>(std::ceil(m_options.exclusion_heading_rad / step));
  const int xy_cells = static_cast<int>(std::ceil(m_options.exclusion_xy_m / res));
  const auto exclude = [&](const Candidate& c) {
    exclusions.items[exclusions.count++] = {c.rotation, c.dx, c.dy, rotation_cells, xy_cells};
  };
  if (rival_ratio <= 0.0) return result;
  exclude(best);
  const int wanted = std::clamp(max_rivals, 1, kMaxExclusions - 1);
  for (int k = 0; k < wanted; ++k) {
    const double ratio = k == 0 ? rival_ratio : more_rivals_ratio;
    if (ratio <= 0.0) break;
    const Candidate rival = run(points, static_cast<float>(ratio * best.score), exclusions);
    if (rival.rotation < 0) break;
    result.rivals.push_back({poseOf(rival), rival.score / n});
    exclude(rival);
  }
  if (!result.rivals.empty()) result.rival_score = result.rivals.front().score;
  return result;
}

}  // namespace slamr
