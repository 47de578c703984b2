#pragma once
// What the robot does when it is stuck (the laser stops it, or no path is left): turn on the spot so the laser
// sees round the obstacle and the map fills in, then back off a little, then let the navigator replan. Driven
// by the pose and the data's time; a phase that takes too long is cut short.
#include <numbers>

#include "core/common/pose2d.h"
#include "core/nav/velocity_command.h"

namespace slamr::nav {

struct RecoveryOptions {
  double turn_rad = std::numbers::pi / 2.0;
  double turn_radps = 0.5;
  double back_off_m = 0.2;
  double back_off_mps = 0.1;   // slow: the URG does not see behind the robot
  double phase_timeout_s = 5.0;
};

class Recovery {
 public:
  explicit Recovery(const RecoveryOptions& options = {});

  void start(double time_s, const Pose2D& pose, double turn_sign);
  // The command for this instant; finished() once both phases are done.
  VelocityCommand step(double time_s, const Pose2D& pose);
  bool finished() const { return m_phase == Phase::Done; }
  // The caller refuses the back-off (no room behind on the map): done after the turn, instead of waiting out the
  // phase's timeout while the blocked clock runs.
  void skipBackOff() {
    if (m_phase == Phase::BackOff) m_phase = Phase::Done;
  }

 private:
  enum class Phase { Turn, BackOff, Done };
  void enter(Phase phase, double time_s, const Pose2D& pose);

  RecoveryOptions m_options;
  Phase m_phase = Phase::Done;
  double m_phase_start_s = 0.0;
  Pose2D m_phase_start_pose;
  double m_turned_rad = 0.0;
  double m_last_heading_rad = 0.0;
  double m_turn_sign = 1.0;
};

}  // namespace slamr::nav
