#include "core/nav/frontier_memory.h"

#include <cmath>

namespace slamr::nav {

void FrontierMemory::giveUp(double goal_x_m, double goal_y_m, std::optional<std::pair<double, double>> centroid) {
  m_goals.emplace_back(goal_x_m, goal_y_m);
  if (centroid) m_centroids.push_back(*centroid);
}

bool FrontierMemory::givenUp(const Frontier& frontier) const {
  return near(m_goals, frontier.goal_x_m, frontier.goal_y_m) ||
         near(m_centroids, frontier.centroid_x_m, frontier.centroid_y_m);
}

void FrontierMemory::clear() {
  m_goals.clear();
  m_centroids.clear();
}

bool FrontierMemory::near(const std::vector<std::pair<double, double>>& places, double x_m, double y_m) const {
  for (const auto& [x, y] : places)
    if (std::hypot(x_m - x, y_m - y) < m_match_radius_m) return true;
  return false;
}

}  // namespace slamr::nav
