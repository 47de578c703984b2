#pragma once
// A velocity command for a differential-drive base: what the follower, the safety layer and the navigator
// hand on, and what the Pioneer driver (or the simulator) executes.
namespace slamr::nav {

struct VelocityCommand {
  double linear_mps = 0.0;     // forward, negative backs off
  double angular_radps = 0.0;  // counter-clockwise

  bool isStop() const { return linear_mps == 0.0 && angular_radps == 0.0; }
};

}  // namespace slamr::nav
