#include "core/nav/recovery.h"

#include <cmath>

namespace slamr::nav {

Recovery::Recovery(const RecoveryOptions& options) : m_options(options) {}

void Recovery::start(double time_s, const Pose2D& pose, double turn_sign) {
  m_turn_sign = turn_sign >= 0.0 ? 1.0 : -1.0;
  enter(Phase::Turn, time_s, pose);
}

void Recovery::enter(Phase phase, double time_s, const Pose2D& pose) {
  m_phase = phase;
  m_phase_start_s = time_s;
  m_phase_start_pose = pose;
  m_turned_rad = 0.0;
  m_last_heading_rad = pose.heading_rad;
}

VelocityCommand Recovery::step(double time_s, const Pose2D& pose) {
  const bool timed_out = time_s - m_phase_start_s >= m_options.phase_timeout_s;
  if (m_phase == Phase::Turn) {
    // Accumulated turn, so a wrap through ±π does not end it early.
    m_turned_rad += std::abs(normalizeAngle(pose.heading_rad - m_last_heading_rad));
    m_last_heading_rad = pose.heading_rad;
    if (m_turned_rad < m_options.turn_rad && !timed_out) return {0.0, m_turn_sign * m_options.turn_radps};
    enter(Phase::BackOff, time_s, pose);
  }
  if (m_phase == Phase::BackOff) {
    const double moved_m = std::hypot(pose.x_m - m_phase_start_pose.x_m, pose.y_m - m_phase_start_pose.y_m);
    if (moved_m < m_options.back_off_m && !(time_s - m_phase_start_s >= m_options.phase_timeout_s))
      return {-m_options.back_off_mps, 0.0};
    m_phase = Phase::Done;
  }
  return {};
}

}  // namespace slamr::nav
