#pragma once
// A* on the cost map's 8-connected cells: no corner cutting, step cost = length × (1 + weight × cell cost).
// The heuristic is the octile distance, raised by the distance to the goal through the cost map's coarse blocks
// (a Dijkstra on blocks of 8 x 8 cells, run first): on an office floor the octile distance ignores the walls
// and A* floods every room, while the coarse distance follows the corridors and keeps the search near the path.
// The coarse distance can exceed the true one by up to a block's diagonal, so paths are near-shortest (the tests
// bound the excess), not exactly shortest; coarse_heuristic = false gives plain, optimal A*. The search state
// lives in flat arrays reused between plans (stamped, never cleared), so a plan touches only what it expands.
#include <cstdint>
#include <expected>
#include <string_view>
#include <vector>

#include "core/nav/cost_map.h"
#include "core/nav/nav_path.h"

namespace slamr::nav {

enum class PlanFailure {
  GoalInUnknownSpace,  // "no path: the goal is in unknown space"
  GoalInObstacle,      // "no path: the goal is inside an obstacle"
  StartInObstacle,     // "no path: the robot is inside an obstacle"
  Unreachable,         // "no path: unreachable"
};

// The message the operator reads.
std::string_view describe(PlanFailure failure);

struct PlannerOptions {
  double cost_weight = 2.0;      // a cell at the inflation edge costs 1 + weight times a cell in the open
  double escape_radius_m = 0.5;  // a start in an inflated or unknown cell may cross such cells this far to get out
  bool coarse_heuristic = true;
  // Weighted A* (f = g + w·h): the path costs at most w times the optimum. On a corridor lattice every staircase
  // is equally short and plain A* (w = 1) must sweep them all; a little weight commits to one of them.
  double heuristic_weight = 1.2;
};

class GlobalPlanner {
 public:
  explicit GlobalPlanner(const PlannerOptions& options = {});

  std::expected<NavPath, PlanFailure> plan(const CostMap& map, double start_x_m, double start_y_m, double goal_x_m,
                                           double goal_y_m);

  std::size_t expandedCells() const { return m_expanded; }  // of the last plan

 private:
  std::expected<void, PlanFailure> checkGoal(const CostMap& map, double x_m, double y_m) const;
  void prepare(const CostMap& map);
  // prepare, the coarse distances and A*; false when the goal cannot be reached.
  bool searchFrom(const CostMap& map, int start_col, int start_row, int goal_col, int goal_row, bool start_escapes);
  // false when the coarse blocks already show the start cannot reach the goal.
  bool coarseDistances(const CostMap& map, int start_col, int start_row, int goal_col, int goal_row, bool start_escapes);
  bool search(const CostMap& map, std::int32_t start, std::int32_t goal, bool start_escapes);
  NavPath tracePath(const CostMap& map, std::int32_t start, std::int32_t goal, double start_x_m, double start_y_m, double goal_x_m,
                    double goal_y_m) const;

  PlannerOptions m_options;
  // Per cell, together so a neighbour costs one cache miss: the cost so far, and a tag packing the plan's
  // generation (bits 4..31), the closed bit (3) and the direction of the step that reached the cell (0..2).
  struct CellState {
    float g;
    std::uint32_t tag;
  };
  std::vector<CellState> m_cells;
  // The open list: a binary min-heap on f of 8-byte entries. A cell reached again more cheaply is pushed again
  // (no decrease-key); the stale entry pops later and is skipped because the cell is closed by then.
  struct OpenEntry {
    float f;
    std::int32_t index;
  };
  std::vector<OpenEntry> m_open;
  std::vector<float> m_coarse_dist;   // per block: a near-lower bound of the distance to the goal, in cells
  std::vector<std::uint8_t> m_coarse_cost;
  std::vector<std::vector<int>> m_coarse_buckets;  // Dial's buckets, capacity kept between plans
  float m_step_factor[256] = {};      // 1 + weight × cost / 253, per cost value
  std::uint32_t m_generation = 0;
  std::size_t m_expanded = 0;
};

}  // namespace slamr::nav
