#pragma once
// A base that executes velocity commands exactly (no slip, no lag): enough to test controllers' geometry.
#include <cmath>

#include "core/common/pose2d.h"
#include "core/nav/velocity_command.h"

namespace slamr::nav::testing {

inline Pose2D integrate(const Pose2D& pose, const VelocityCommand& command, double dt_s) {
  const double heading = pose.heading_rad + 0.5 * command.angular_radps * dt_s;  // midpoint heading
  return {pose.x_m + command.linear_mps * dt_s * std::cos(heading), pose.y_m + command.linear_mps * dt_s * std::sin(heading),
          normalizeAngle(pose.heading_rad + command.angular_radps * dt_s)};
}

}  // namespace slamr::nav::testing
