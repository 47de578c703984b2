#pragma once
// The frontiers explore has given up on. A frontier's goal is the in-sight cell nearest its centroid, and it moves
// about as the map fills in: the same unexplorable frontier (a free band seen through a doorway, say) came back
// with a goal just over the match radius from the one given up, and explore toured it until its timeout
// (gen_mixed_2, 3, 7 and 9 of BENCHMARKS §11). So a frontier is matched by its goal or by its centroid.
#include <optional>
#include <utility>
#include <vector>

#include "core/nav/frontiers.h"

namespace slamr::nav {

class FrontierMemory {
 public:
  explicit FrontierMemory(double match_radius_m = 0.5) : m_match_radius_m(match_radius_m) {}

  // A goal given up on, and the centroid of the frontier it was for (none for a goal without one).
  void giveUp(double goal_x_m, double goal_y_m, std::optional<std::pair<double, double>> centroid);
  bool givenUp(const Frontier& frontier) const;
  void clear();

 private:
  bool near(const std::vector<std::pair<double, double>>& places, double x_m, double y_m) const;

  double m_match_radius_m;
  std::vector<std::pair<double, double>> m_goals;
  std::vector<std::pair<double, double>> m_centroids;
};

}  // namespace slamr::nav
