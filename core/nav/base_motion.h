#pragma once
// The velocity the base is executing, from the commands it was sent: the Pioneer's firmware (and the simulator)
// ramps to each new command at its accelerations, so after a sudden stop the base still coasts for a while. The
// navigator hands this to the safety layer, which judges the path the base will really trace from it.
#include <optional>

#include "core/nav/base_limits.h"
#include "core/nav/velocity_command.h"

namespace slamr::nav {

class BaseMotion {
 public:
  explicit BaseMotion(const BaseLimits& limits = {});

  // The base executes command from time_s on.
  void sent(const VelocityCommand& command, double time_s);
  // Its velocity at time_s (not before the last command's time): ramped from then towards that command.
  VelocityCommand velocityAt(double time_s) const;

 private:
  BaseLimits m_limits;
  VelocityCommand m_velocity;  // at m_time_s
  VelocityCommand m_command;
  std::optional<double> m_time_s;
};

}  // namespace slamr::nav
