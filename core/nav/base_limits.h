#pragma once
// The speed and acceleration a navigating Pioneer 3-AT is allowed: well inside what its firmware accepts
// (core/devices/protocol/p2os_config.h: TransVelMax 1200 mm/s, RotVelMax 300 °/s, TransAccel/Decel 300 mm/s²;
// the simulator's RotAccel is 100 °/s²), so commands are executed as given and the laser can stop the robot
// within its range.

namespace slamr::nav {

struct BaseLimits {
  double max_linear_mps = 0.6;
  double max_angular_radps = 0.75;
  double linear_accel_mps2 = 0.3;
  double linear_decel_mps2 = 0.3;
  double angular_accel_radps2 = 1.0;
  double angular_decel_radps2 = 1.0;
};

}  // namespace slamr::nav
