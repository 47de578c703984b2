#pragma once
// `slamr navigate --trace`: one line per navigator step, so a contact or a blocked run can be read afterwards:
// where the robot truly was and where it thought it was, what the navigator was doing and commanded, how fast the
// base really went, how close the body truly was to a surface, and what the latest scan showed ahead.
// Qt-free; text, versioned by its first line.
#include <optional>
#include <string>

#include "core/common/pose2d.h"
#include "core/nav/navigator.h"
#include "core/types/measurements.h"

namespace slamr::cli {

inline constexpr const char* kTraceHeader =
    "# slamr navigate trace v1\n"
    "# time_s true_x true_y true_th est_x est_y est_th state cmd_v cmd_w limited real_v real_w clearance_m "
    "scan_ahead_m free_m target_x target_y frontiers\n";

struct TraceStep {
  double time_s = 0.0;
  Pose2D true_pose;  // the world frame
  Pose2D estimate;   // the map frame
  nav::NavOutput out;
  double real_linear_mps = 0.0;  // what the base is doing now, not what it was told
  double real_angular_radps = 0.0;
  double true_clearance_m = 0.0;  // body to the nearest true surface
  std::optional<Pose2D> target;   // the navigator's target (map frame), none before it has one
  int frontiers = 0;              // explore: the frontiers of its last choice
};

// The nearest hit of the scan within ±60° of the heading, in metres from the laser (inf when none).
double scanAhead_m(const LaserScan& scan);

class NavTrace {
 public:
  void add(const TraceStep& step, const LaserScan* scan);
  const std::string& text() const { return m_text; }

 private:
  std::string m_text = kTraceHeader;
};

}  // namespace slamr::cli
