#pragma once
// The path the base really traces after a command while it brakes to a stand: it leaves its present velocity at
// its deceleration, not at once. The linear speed falls towards the command for the control latency (the next
// command cannot act before) and towards a stop after it; the turn rate moves towards the commanded one at the
// base's angular acceleration throughout. So a turn on the spot commanded at speed is a forward arc that tightens
// as the base slows: the safety layer sweeps this path besides the commanded arc.
#include <vector>

#include "core/common/pose2d.h"
#include "core/nav/velocity_command.h"

namespace slamr::nav {

struct CoastModel {
  double latency_s = 0.1;
  double decel_mps2 = 0.3;
  double angular_accel_radps2 = 1.0;
  double step_s = 0.04;  // one pose per step: at 0.6 m/s 2.4 cm of travel
};

// Poses in the robot's frame now, the origin first, one per step, until the base stands (or turns on the spot).
std::vector<Pose2D> coastPath(const VelocityCommand& current, const VelocityCommand& command, const CoastModel& model);

}  // namespace slamr::nav
