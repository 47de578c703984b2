#pragma once
// Frontier cells the laser has looked at from close by without mapping what lies beyond: retired, so explore
// does not drive to them. A frontier cell whose unknown neighbour was in plain sight (no occupied cell between),
// within a metre and a half and inside the laser's field of view, for some seconds of scans, and is still
// unknown, cannot be mapped from the floor: a shiny pot's rim that gives no echo, glass, the far side of a
// wall's fuzz. Explore used to visit such cells one frontier at a time: a long frontier's centroid and goal move
// as pieces of it fill in, so remembering given-up goals did not stop it, and office_loop and gen_mixed_1, 3
// and 6 toured their leftovers until the timeout with the map complete (BENCHMARKS §11).
// Cells are keyed by their world position, so the watch survives a map that grows or moves its origin.
#include <cstdint>
#include <unordered_map>

#include "core/common/pose2d.h"
#include "core/nav/cost_map.h"

namespace slamr::nav {

struct FrontierWatchOptions {
  double radius_m = 1.5;        // the laser maps what it sees this close (the URG reaches 4 m)
  double half_fov_rad = 2.0;    // the URG covers ±120°; its edge beams do not count
  double retire_after_s = 3.0;  // in view this long (some 30 scans) and still unknown: it cannot be mapped
  double max_look_s = 1.5;      // a longer gap between two looks counts this much
};

class FrontierWatch {
 public:
  explicit FrontierWatch(const FrontierWatchOptions& options = {}) : m_options(options) {}

  // The robot at pose has had the map in view for dt_s: each frontier cell within the radius and the field of
  // view with an unknown neighbour in sight adds dt_s (at most max_look_s) to its time watched.
  void look(const CostMap& map, const Pose2D& robot, double dt_s);
  bool retired(const CostMap& map, int col, int row) const;
  double watched_s(const CostMap& map, int col, int row) const;
  void clear() { m_watched_s.clear(); }

 private:
  bool unknownNeighbourInSight(const CostMap& map, int robot_col, int robot_row, int col, int row) const;
  static std::int64_t key(const CostMap& map, int col, int row);

  FrontierWatchOptions m_options;
  std::unordered_map<std::int64_t, double> m_watched_s;
};

}  // namespace slamr::nav
