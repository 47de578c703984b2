#pragma once
// A* on the cost map's 8-connected cells: octile heuristic, no corner cutting, step cost = length × (1 + weight ×
// cell cost). The search state lives in flat arrays reused between plans (stamped, never cleared), so a plan on a
// 4000 x 4000 map touches only the cells it expands.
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
};

class GlobalPlanner {
 public:
  explicit GlobalPlanner(const PlannerOptions& options = {});

  std::expected<NavPath, PlanFailure> plan(const CostMap& map, double start_x_m, double start_y_m, double goal_x_m,
                                           double goal_y_m);

  std::size_t expandedCells() const { return m_expanded; }  // of the last plan

 private:
  struct Node {
    float f;
    float g;
    std::int32_t index;
  };
  std::expected<void, PlanFailure> checkGoal(const CostMap& map, double x_m, double y_m) const;
  void prepare(const CostMap& map);
  bool search(const CostMap& map, std::int32_t start, std::int32_t goal, bool start_escapes);
  NavPath tracePath(const CostMap& map, std::int32_t goal, double start_x_m, double start_y_m, double goal_x_m,
                    double goal_y_m) const;

  PlannerOptions m_options;
  std::vector<float> m_g;             // cost so far, valid where m_visit's generation is current
  std::vector<std::uint32_t> m_visit; // generation * 2 + closed bit
  std::vector<std::uint8_t> m_parent; // direction index of the step that reached the cell
  std::vector<Node> m_heap;
  float m_step_factor[256] = {};      // 1 + weight × cost / 253, per cost value
  std::uint32_t m_generation = 0;
  std::size_t m_expanded = 0;
};

}  // namespace slamr::nav
