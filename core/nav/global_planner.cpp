#include "core/nav/global_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>
#include <numbers>

namespace slamr::nav {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr float kSqrt2 = static_cast<float>(std::numbers::sqrt2);
constexpr float kStepLength[8] = {1.0f, 1.0f, 1.0f, 1.0f, kSqrt2, kSqrt2, kSqrt2, kSqrt2};
constexpr std::uint32_t kClosedBit = 8u;
constexpr std::uint32_t kDirectionMask = 7u;
constexpr std::uint32_t kMaxGeneration = (1u << 28) - 1u;

// The octile distance: the exact length of the shortest 8-connected path on an empty grid (in cells).
float octile(int dx, int dy) {
  const int ax = std::abs(dx), ay = std::abs(dy);
  return static_cast<float>(std::max(ax, ay) - std::min(ax, ay)) + kSqrt2 * static_cast<float>(std::min(ax, ay));
}


}  // namespace

std::string_view describe(PlanFailure failure) {
  switch (failure) {
    case PlanFailure::GoalInUnknownSpace: return "no path: the goal is in unknown space";
    case PlanFailure::GoalInObstacle: return "no path: the goal is inside an obstacle";
    case PlanFailure::StartInObstacle: return "no path: the robot is inside an obstacle";
    case PlanFailure::Unreachable: return "no path: unreachable";
  }
  return "no path";
}

GlobalPlanner::GlobalPlanner(const PlannerOptions& options) : m_options(options) {}

std::expected<void, PlanFailure> GlobalPlanner::checkGoal(const CostMap& map, double x_m, double y_m) const {
  int col = 0, row = 0;
  if (!map.worldToCell(x_m, y_m, col, row)) return std::unexpected(PlanFailure::GoalInUnknownSpace);
  const CellClass c = map.cellClass(col, row);
  if (c == CellClass::Occupied) return std::unexpected(PlanFailure::GoalInObstacle);
  if (map.traversable(col, row)) return {};
  // Lethal but not occupied: unknown (not exploring) or inside an obstacle's inflation.
  if (c == CellClass::Unknown && map.clearance_m(col, row) >= map.options().robot_radius_m +
                                                                   map.options().inflation_margin_m)
    return std::unexpected(PlanFailure::GoalInUnknownSpace);
  return std::unexpected(PlanFailure::GoalInObstacle);
}

void GlobalPlanner::prepare(const CostMap& map) {
  const std::size_t cells = static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height());
  if (m_cells.size() != cells) {
    m_cells.assign(cells, CellState{0.0f, 0u});
    m_generation = 0;
  }
  // Generations stamp the cells instead of clearing them; on wrap-around they are cleared once.
  if (++m_generation >= kMaxGeneration) {
    std::fill(m_cells.begin(), m_cells.end(), CellState{0.0f, 0u});
    m_generation = 1;
  }
  for (int v = 0; v < 256; ++v)
    m_step_factor[v] =
        static_cast<float>(1.0 + m_options.cost_weight * std::min(v, 253) / static_cast<double>(CostMap::kMaxTraversable));
  m_expanded = 0;
}

std::expected<NavPath, PlanFailure> GlobalPlanner::plan(const CostMap& map, double start_x_m, double start_y_m,
                                                        double goal_x_m, double goal_y_m) {
  if (auto goal_ok = checkGoal(map, goal_x_m, goal_y_m); !goal_ok) return std::unexpected(goal_ok.error());
  int sc = 0, sr = 0, gc = 0, gr = 0;
  if (!map.worldToCell(start_x_m, start_y_m, sc, sr)) return std::unexpected(PlanFailure::Unreachable);
  if (map.cellClass(sc, sr) == CellClass::Occupied) return std::unexpected(PlanFailure::StartInObstacle);
  map.worldToCell(goal_x_m, goal_y_m, gc, gr);
  const auto start = static_cast<std::int32_t>(map.index(sc, sr));
  const auto goal = static_cast<std::int32_t>(map.index(gc, gr));
  const bool start_escapes = !map.traversable(sc, sr);
  if (!searchFrom(map, sc, sr, gc, gr, start_escapes)) {
    // A traversable start boxed in by lethal cells (a saddle between two inflated obstacles, where the free ridge
    // runs only diagonally, or a free speck in unknown space) is left as a lethal start is: when the search found
    // no more than such a speck within the escape radius.
    const double escape_cells = m_options.escape_radius_m / map.resolution_m();
    const bool boxed_in = static_cast<double>(m_expanded) <= std::numbers::pi * escape_cells * escape_cells;
    if (start_escapes || !boxed_in || !searchFrom(map, sc, sr, gc, gr, true))
      return std::unexpected(PlanFailure::Unreachable);
  }
  return tracePath(map, start, goal, start_x_m, start_y_m, goal_x_m, goal_y_m);
}

bool GlobalPlanner::searchFrom(const CostMap& map, int start_col, int start_row, int goal_col, int goal_row,
                               bool start_escapes) {
  prepare(map);
  if (m_options.coarse_heuristic && !coarseDistances(map, start_col, start_row, goal_col, goal_row, start_escapes))
    return false;
  return search(map, static_cast<std::int32_t>(map.index(start_col, start_row)),
                static_cast<std::int32_t>(map.index(goal_col, goal_row)), start_escapes);
}

bool GlobalPlanner::coarseDistances(const CostMap& map, int start_col, int start_row, int goal_col, int goal_row,
                                    bool start_escapes) {
  const int k = map.coarseCells(), cw = map.coarseWidth(), ch = map.coarseHeight();
  m_coarse_cost = map.coarseCost();
  if (start_escapes) {
    // The blocks the escape may cross are open too, or the relaxation would refuse a start A* accepts.
    const int reach = static_cast<int>(std::ceil(m_options.escape_radius_m / map.resolution_m()));
    for (int row = std::max(0, (start_row - reach) / k); row <= std::min(ch - 1, (start_row + reach) / k); ++row)
      for (int col = std::max(0, (start_col - reach) / k); col <= std::min(cw - 1, (start_col + reach) / k); ++col)
      {
        std::uint8_t& least = m_coarse_cost[static_cast<std::size_t>(row) * static_cast<std::size_t>(cw) + static_cast<std::size_t>(col)];
        least = std::min(least, CostMap::kMaxTraversable);
      }
  }
  constexpr float kUnreached = std::numeric_limits<float>::infinity();
  m_coarse_dist.assign(m_coarse_cost.size(), kUnreached);
  const int start_block = (start_row / k) * cw + start_col / k, goal_block = (goal_row / k) * cw + goal_col / k;
  // Dial's algorithm: buckets a quarter block wide, narrower than any step (at least 1 block), so a block's
  // distance is final when its bucket comes up and no heap is needed.
  constexpr float kBucketsPerBlock = 4.0f;
  m_coarse_dist[static_cast<std::size_t>(goal_block)] = 0.0f;
  for (auto& bucket : m_coarse_buckets) bucket.clear();
  const auto push = [&](float d, int block) {
    const auto bucket = static_cast<std::size_t>(d * kBucketsPerBlock);
    if (bucket >= m_coarse_buckets.size()) m_coarse_buckets.resize(bucket + 256);
    m_coarse_buckets[bucket].push_back(block);
  };
  push(0.0f, goal_block);
  // Once past the start's distance by a quarter again, the rest only bounds nodes A* will rarely touch:
  // they read the cap, a lower bound of their true distance.
  float stop_at = kUnreached;
  for (std::size_t bucket = 0; bucket < m_coarse_buckets.size(); ++bucket) {
    if (static_cast<float>(bucket) / kBucketsPerBlock > stop_at) break;
    for (std::size_t i = 0; i < m_coarse_buckets[bucket].size(); ++i) {
      const int b = m_coarse_buckets[bucket][i];
      const float d = m_coarse_dist[static_cast<std::size_t>(b)];
      if (static_cast<std::size_t>(d * kBucketsPerBlock) != bucket) continue;  // improved since: a stale entry
      if (b == start_block) stop_at = 1.25f * d + 4.0f;
      const int bc = b % cw, br = b / cw;
      for (int dir = 0; dir < 8; ++dir) {
        const int nc = bc + kDx[dir], nr = br + kDy[dir];
        if (nc < 0 || nr < 0 || nc >= cw || nr >= ch) continue;
        const auto n = static_cast<std::size_t>(nr * cw + nc);
        if (m_coarse_cost[n] == CostMap::kLethal) continue;
        const float nd = d + kStepLength[dir] * m_step_factor[m_coarse_cost[n]];
        if (nd < m_coarse_dist[n]) {
          m_coarse_dist[n] = nd;
          push(nd, static_cast<int>(n));
        }
      }
    }
  }
  if (stop_at == kUnreached) return false;  // the whole reachable set was swept without meeting the start
  for (float& d : m_coarse_dist) d = std::min(d, stop_at);
  // In cells, less a block's diagonal: block centres are up to that far from the cells they stand for.
  for (float& d : m_coarse_dist) d = std::max(0.0f, (d - kSqrt2) * static_cast<float>(k));
  return true;
}

bool GlobalPlanner::search(const CostMap& map, std::int32_t start, std::int32_t goal, bool start_escapes) {
  const int width = map.width(), height = map.height();
  const std::uint8_t* cost = map.costs().data();
  const std::uint32_t generation = m_generation << 4;
  const auto current = [generation](std::uint32_t tag) { return (tag & ~(kClosedBit | kDirectionMask)) == generation; };
  const auto closed = [generation](std::uint32_t tag) { return (tag & ~kDirectionMask) == (generation | kClosedBit); };
  const int goal_col = goal % width, goal_row = goal / width;
  const int start_col = start % width, start_row = start / width;
  const double escape_cells = m_options.escape_radius_m / map.resolution_m();
  const auto escape_r2 = static_cast<long>(escape_cells * escape_cells);
  // Whether a cell may be entered: traversable, or (leaving a bad start) not occupied and near the start.
  const auto enterable = [&](int col, int row) {
    const std::size_t i = static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col);
    if (cost[i] != CostMap::kLethal) return true;
    if (!start_escapes || map.cellClass(col, row) == CellClass::Occupied) return false;
    const long dx = col - start_col, dy = row - start_row;
    return dx * dx + dy * dy <= escape_r2;
  };
  const auto later = [](const OpenEntry& a, const OpenEntry& b) { return a.f > b.f; };
  const auto push = [&](float f, std::int32_t index) {
    m_open.push_back({f, index});
    std::push_heap(m_open.begin(), m_open.end(), later);
  };
  m_open.clear();
  m_cells[static_cast<std::size_t>(start)] = {0.0f, generation};
  const int k = map.coarseCells(), cw = map.coarseWidth();
  const bool coarse = m_options.coarse_heuristic;
  const auto weight = static_cast<float>(std::max(m_options.heuristic_weight, 1.0));
  const auto heuristic = [&](int col, int row) {
    const float h = octile(goal_col - col, goal_row - row);
    if (!coarse) return weight * h;
    return weight * std::max(h, m_coarse_dist[static_cast<std::size_t>((row / k) * cw + col / k)]);
  };
  push(heuristic(start_col, start_row), start);
  bool found = false;
  while (!m_open.empty()) {
    std::pop_heap(m_open.begin(), m_open.end(), later);
    const std::int32_t index = m_open.back().index;
    m_open.pop_back();
    const auto ni = static_cast<std::size_t>(index);
    // A cell pushed again at a lower f was expanded from that entry: the later, stale one is skipped.
    CellState& here = m_cells[ni];
    if (closed(here.tag)) continue;
    here.tag |= kClosedBit;
    ++m_expanded;
    if (index == goal) {
      found = true;
      break;
    }
    const float g_here = here.g;
    const int col = index % width, row = index / width;
    for (int d = 0; d < 8; ++d) {
      const int nc = col + kDx[d], nr = row + kDy[d];
      if (nc < 0 || nr < 0 || nc >= width || nr >= height || !enterable(nc, nr)) continue;
      // No corner cutting: a diagonal step needs both cells it passes between.
      if (d >= 4 && (!enterable(col + kDx[d], row) || !enterable(col, row + kDy[d]))) continue;
      const std::size_t n = static_cast<std::size_t>(nr) * static_cast<std::size_t>(width) + static_cast<std::size_t>(nc);
      CellState& next = m_cells[n];
      const bool seen = current(next.tag);
      if (seen && (next.tag & kClosedBit)) continue;
      const float g = g_here + kStepLength[d] * m_step_factor[cost[n]];
      if (seen && g >= next.g) continue;
      next = {g, generation | static_cast<std::uint32_t>(d)};
      push(g + heuristic(nc, nr), static_cast<std::int32_t>(n));
    }
  }
  return found;
}

NavPath GlobalPlanner::tracePath(const CostMap& map, std::int32_t start, std::int32_t goal, double start_x_m, double start_y_m,
                                 double goal_x_m, double goal_y_m) const {
  const int width = map.width();
  std::vector<std::int32_t> cells;
  for (std::int32_t i = goal; ; ) {
    cells.push_back(i);
    if (i == start) break;
    const std::uint32_t d = m_cells[static_cast<std::size_t>(i)].tag & kDirectionMask;
    i -= kDx[d] + kDy[d] * width;
  }
  std::reverse(cells.begin(), cells.end());
  NavPath path;
  path.points.reserve(cells.size() + 1);
  path.points.push_back({start_x_m, start_y_m});
  for (std::size_t k = 1; k + 1 < cells.size(); ++k) {
    PathPoint p;
    map.cellCentre(cells[k] % width, cells[k] / width, p.x_m, p.y_m);
    path.points.push_back(p);
  }
  path.points.push_back({goal_x_m, goal_y_m});
  return path;
}

}  // namespace slamr::nav
