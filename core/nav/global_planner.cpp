#include "core/nav/global_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace slamr::nav {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr float kSqrt2 = static_cast<float>(std::numbers::sqrt2);
constexpr float kStepLength[8] = {1.0f, 1.0f, 1.0f, 1.0f, kSqrt2, kSqrt2, kSqrt2, kSqrt2};
constexpr std::uint8_t kNoParent = 255;

// The octile distance: the exact length of the shortest 8-connected path on an empty grid (in cells).
float octile(int dx, int dy) {
  const int ax = std::abs(dx), ay = std::abs(dy);
  return static_cast<float>(std::max(ax, ay) - std::min(ax, ay)) + kSqrt2 * static_cast<float>(std::min(ax, ay));
}

// Min-heap on f; among equal f the deeper node (larger g) first, so open corridors are not flooded.
bool worse(float fa, float ga, float fb, float gb) { return fa > fb || (fa == fb && ga < gb); }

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
  if (m_g.size() != cells) {
    m_g.assign(cells, 0.0f);
    m_visit.assign(cells, 0);
    m_parent.assign(cells, kNoParent);
    m_generation = 0;
  }
  // Generations stamp the arrays instead of clearing them; on wrap-around they are cleared once.
  if (++m_generation >= 0x7fffffffu) {
    std::fill(m_visit.begin(), m_visit.end(), 0u);
    m_generation = 1;
  }
  for (int v = 0; v < 256; ++v)
    m_step_factor[v] =
        static_cast<float>(1.0 + m_options.cost_weight * std::min(v, 253) / static_cast<double>(CostMap::kMaxTraversable));
  m_heap.clear();
  m_expanded = 0;
}

std::expected<NavPath, PlanFailure> GlobalPlanner::plan(const CostMap& map, double start_x_m, double start_y_m,
                                                        double goal_x_m, double goal_y_m) {
  if (auto goal_ok = checkGoal(map, goal_x_m, goal_y_m); !goal_ok) return std::unexpected(goal_ok.error());
  int sc = 0, sr = 0, gc = 0, gr = 0;
  if (!map.worldToCell(start_x_m, start_y_m, sc, sr)) return std::unexpected(PlanFailure::Unreachable);
  if (map.cellClass(sc, sr) == CellClass::Occupied) return std::unexpected(PlanFailure::StartInObstacle);
  map.worldToCell(goal_x_m, goal_y_m, gc, gr);
  prepare(map);
  const auto start = static_cast<std::int32_t>(map.index(sc, sr));
  const auto goal = static_cast<std::int32_t>(map.index(gc, gr));
  if (!search(map, start, goal, !map.traversable(sc, sr))) return std::unexpected(PlanFailure::Unreachable);
  return tracePath(map, goal, start_x_m, start_y_m, goal_x_m, goal_y_m);
}

bool GlobalPlanner::search(const CostMap& map, std::int32_t start, std::int32_t goal, bool start_escapes) {
  const int width = map.width(), height = map.height();
  const std::uint8_t* cost = map.costs().data();
  const std::uint32_t open_stamp = m_generation * 2u, closed_stamp = open_stamp + 1u;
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
  const auto push = [&](float f, float g, std::int32_t index) {
    m_heap.push_back({f, g, index});
    std::push_heap(m_heap.begin(), m_heap.end(),
                   [](const Node& a, const Node& b) { return worse(a.f, a.g, b.f, b.g); });
  };
  m_g[static_cast<std::size_t>(start)] = 0.0f;
  m_visit[static_cast<std::size_t>(start)] = open_stamp;
  m_parent[static_cast<std::size_t>(start)] = kNoParent;
  push(octile(goal_col - start_col, goal_row - start_row), 0.0f, start);
  while (!m_heap.empty()) {
    std::pop_heap(m_heap.begin(), m_heap.end(), [](const Node& a, const Node& b) { return worse(a.f, a.g, b.f, b.g); });
    const Node node = m_heap.back();
    m_heap.pop_back();
    const auto ni = static_cast<std::size_t>(node.index);
    // Stale entries (the cell was reached more cheaply after this one was pushed) are skipped, not decreased.
    if (m_visit[ni] == closed_stamp || node.g > m_g[ni]) continue;
    m_visit[ni] = closed_stamp;
    ++m_expanded;
    if (node.index == goal) return true;
    const int col = node.index % width, row = node.index / width;
    for (int d = 0; d < 8; ++d) {
      const int nc = col + kDx[d], nr = row + kDy[d];
      if (nc < 0 || nr < 0 || nc >= width || nr >= height || !enterable(nc, nr)) continue;
      // No corner cutting: a diagonal step needs both cells it passes between.
      if (d >= 4 && (!enterable(col + kDx[d], row) || !enterable(col, row + kDy[d]))) continue;
      const std::size_t n = static_cast<std::size_t>(nr) * static_cast<std::size_t>(width) + static_cast<std::size_t>(nc);
      if (m_visit[n] == closed_stamp) continue;
      const float g = node.g + kStepLength[d] * m_step_factor[cost[n]];
      if (m_visit[n] == open_stamp && g >= m_g[n]) continue;
      m_g[n] = g;
      m_visit[n] = open_stamp;
      m_parent[n] = static_cast<std::uint8_t>(d);
      push(g + octile(goal_col - nc, goal_row - nr), g, static_cast<std::int32_t>(n));
    }
  }
  return false;
}

NavPath GlobalPlanner::tracePath(const CostMap& map, std::int32_t goal, double start_x_m, double start_y_m,
                                 double goal_x_m, double goal_y_m) const {
  const int width = map.width();
  std::vector<std::int32_t> cells;
  for (std::int32_t i = goal;; ) {
    cells.push_back(i);
    const std::uint8_t d = m_parent[static_cast<std::size_t>(i)];
    if (d == kNoParent) break;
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
