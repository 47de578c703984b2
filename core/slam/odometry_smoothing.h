#pragma once
// Each scan's pose comes from its own match against the map, so consecutive poses carry independent match
// noise (about a centimetre on the SICK logs), while the odometry between two scans 0.2 s apart is far more
// precise than that. A fixed-interval smoother over the positions fuses the two: it minimises
//   sum_i |p_i - m_i|^2 + weight * sum_i rho(|(p_i+1 - p_i) - R(heading_i) u_i|^2)
// with m_i the matched position, u_i the odometry increment in the robot frame and rho a Cauchy kernel, so a
// wheel slip (odometry moving while the robot does not) is outvoted by the matches instead of smeared into them.
// Headings are left as matched: the odometry's gyro-free heading is the weaker of the two.
#include <optional>
#include <utility>
#include <vector>

#include "core/common/pose2d.h"

namespace slamr {

struct OdometrySmoothingOptions {
  double weight = 1.0;            // (sigma_match / sigma_odometry-per-step)^2; 0 = off
  double robust_width_m = 0.01;   // Cauchy width on an increment's disagreement with the odometry
  int iterations = 4;             // reweighting passes for the kernel
  double max_gap_s = 1.0;         // no odometry link across a gap in the data...
  double max_step_m = 0.5;        // ...or across an odometry step no robot makes between two scans
};

// trajectory: (time_s, pose) per scan, in order; odometry: the raw odometry pose at each scan, if any.
// Positions are replaced by the smoothed ones; sizes must match (otherwise nothing changes).
void smoothPositionsWithOdometry(std::vector<std::pair<double, Pose2D>>& trajectory,
                                 const std::vector<std::optional<Pose2D>>& odometry,
                                 const OdometrySmoothingOptions& options);

}  // namespace slamr
