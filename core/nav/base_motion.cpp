#include "core/nav/base_motion.h"

#include <algorithm>

#include "core/nav/velocity_ramp.h"

namespace slamr::nav {

BaseMotion::BaseMotion(const BaseLimits& limits) : m_limits(limits) {}

void BaseMotion::sent(const VelocityCommand& command, double time_s) {
  m_velocity = velocityAt(time_s);
  m_command = command;
  m_time_s = time_s;
}

VelocityCommand BaseMotion::velocityAt(double time_s) const {
  if (!m_time_s) return m_velocity;
  const double dt_s = std::max(0.0, time_s - *m_time_s);
  return {rampTowards(m_velocity.linear_mps, m_command.linear_mps, m_limits.linear_accel_mps2,
                      m_limits.linear_decel_mps2, dt_s),
          rampTowards(m_velocity.angular_radps, m_command.angular_radps, m_limits.angular_accel_radps2,
                      m_limits.angular_decel_radps2, dt_s)};
}

}  // namespace slamr::nav
