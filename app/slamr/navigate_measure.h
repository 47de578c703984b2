#pragma once
// How a navigation run is scored, always against the simulator's true world (never the map the robot built):
// the path the robot really drove, its least clearance, its contacts, and at the end the shortest collision-free
// path on the true grid, the error to the goal and, for explore, the reachable floor its map covers. Qt-free; the
// in-process and the pty runs feed it the same way.
#include <optional>
#include <string>

#include "core/common/pose2d.h"
#include "core/sim/world_geometry.h"
#include "core/types/grid_snapshot.h"

namespace slamr::cli {

struct NavigateMeasures {
  bool reached = false;
  std::string reason;                    // failed: the navigator's reason, or "timeout"
  double time_s = 0.0;                   // simulated seconds from the goal to the end
  double path_m = 0.0;                   // driven, true
  double min_clearance_m = 0.0;          // from the robot's body to the nearest true surface
  int contacts = 0;                      // times the body touched a surface
  std::optional<double> shortest_m;      // the shortest collision-free path from the true start to the true end
  std::optional<double> coverage;        // explore: the share of the reachable floor the map classifies
  std::optional<double> goal_error_m;    // the true end against the navigator's target (mapped into the world)
  std::optional<double> goal_error_deg;  // the same in heading, for goals with a heading (tags)
};

// "result reached|failed REASON time_s T path_m L min_clearance_m C contacts K[ shortest_m S][ coverage V]
// [ goal_error_m E][ goal_error_deg D]": one line, keys and values separated by single spaces.
std::string resultLine(const NavigateMeasures& m);
// result.txt's first line, its version; the result line follows.
inline constexpr const char* kResultHeader = "# slamr navigate result v1";

// Follows the true pose while the goal runs.
class TruthMonitor {
 public:
  // geometry is borrowed and must outlive the monitor.
  TruthMonitor(const sim::WorldGeometry& geometry, double body_radius_m);

  // Each true pose as the simulator reports it (10 Hz or faster); stalled: the simulator refused a step into a
  // surface. A contact is an episode of stalling or of the body within contact_m of a surface.
  void add(const Pose2D& true_pose, bool stalled);

  double path_m() const { return m_path_m; }
  double minClearance_m() const { return m_min_clearance_m; }
  int contacts() const { return m_contacts; }
  std::optional<Pose2D> first() const { return m_first; }
  std::optional<Pose2D> last() const { return m_last; }

  static constexpr double kContact_m = 0.005;  // the simulator's physics step at full speed is 6 mm

 private:
  const sim::WorldGeometry& m_geometry;
  double m_radius_m;
  double m_path_m = 0.0;
  double m_min_clearance_m = 1e9;
  int m_contacts = 0;
  bool m_in_contact = false;
  std::optional<Pose2D> m_first;
  std::optional<Pose2D> m_last;
};

// The end-of-run truth measures: shortest path from first to last true pose, the goal error against target_world
// (heading only when with_heading). Explore's coverage: of the floor reachable from the world's start, what map
// knows; world_from_map takes map points into the world (the robot's true pose where the map began).
void measureEnd(NavigateMeasures& m, const TruthMonitor& monitor, const GridSnapshot& true_grid, double body_radius_m,
                const std::optional<Pose2D>& target_world, bool with_heading);
double exploreCoverage(const GridSnapshot& true_grid, const Pose2D& world_start, const Pose2D& world_from_map,
                       const GridSnapshot& map);

}  // namespace slamr::cli
