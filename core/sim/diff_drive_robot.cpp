#include "core/sim/diff_drive_robot.h"

#include <algorithm>
#include <cmath>

namespace slamr::sim {

DiffDriveOptions pioneer3AtOptions() { return DiffDriveOptions{}; }

DiffDriveOptions pioneer3DxOptions() {
  DiffDriveOptions options;
  options.limits.max_linear_mps = 2.2;
  options.limits.max_angular_radps = 500.0 * std::numbers::pi / 180.0;
  options.body_radius_m = 0.23;  // 455 × 381 mm body
  options.wheel_base_m = 0.33;
  options.odometry.angular_sigma_per_sqrt_rad = 0.005;  // two wheels and a caster slip less than skid steering
  return options;
}

DiffDriveRobot::DiffDriveRobot(const DiffDriveOptions& options, const Pose2D& start, std::uint64_t seed,
                               const WorldGeometry* world)
    : m_options(options), m_world(world), m_rng(seed), m_slip_rng(seed ^ 0x5EEDC0DE5EEDC0DEull), m_true(start) {}

void DiffDriveRobot::command(double linear_mps, double angular_radps) {
  const MotionLimits& l = m_options.limits;
  m_cmd_linear_mps = std::isfinite(linear_mps) ? std::clamp(linear_mps, -l.max_linear_mps, l.max_linear_mps) : 0.0;
  m_cmd_angular_radps =
      std::isfinite(angular_radps) ? std::clamp(angular_radps, -l.max_angular_radps, l.max_angular_radps) : 0.0;
  pulse();
}

void DiffDriveRobot::pulse() {
  m_last_command_s = m_time_s;
  m_watchdog_tripped = false;
}

void DiffDriveRobot::setMotorsEnabled(bool enabled) {
  m_motors_enabled = enabled;
  if (!enabled) m_cmd_linear_mps = m_cmd_angular_radps = 0.0;
}

void DiffDriveRobot::emergencyStop() {
  m_cmd_linear_mps = m_cmd_angular_radps = 0.0;
  m_linear_mps = m_angular_radps = 0.0;
}

void DiffDriveRobot::resetOdometry() { m_odometry = Pose2D{}; }

void DiffDriveRobot::step(double dt_s) {
  if (!(dt_s > 0.0)) return;
  m_time_s += dt_s;
  updateWatchdog();
  rampVelocities(dt_s);
  double distance_m = 0.0, turn_rad = 0.0;
  moveTrue(dt_s, distance_m, turn_rad);
  updateOdometry(distance_m, turn_rad);
}

void DiffDriveRobot::updateWatchdog() {
  if (m_options.watchdog_s <= 0.0 || m_time_s - m_last_command_s <= m_options.watchdog_s) return;
  m_watchdog_tripped = true;
  m_cmd_linear_mps = m_cmd_angular_radps = 0.0;
}

namespace {
// Moves current toward target by at most accel·dt (decel·dt when slowing down).
double ramp(double current, double target, double accel, double decel, double dt_s) {
  const bool slowing = std::abs(target) < std::abs(current) || target * current < 0.0;
  const double max_change = (slowing ? decel : accel) * dt_s;
  return current + std::clamp(target - current, -max_change, max_change);
}
}  // namespace

void DiffDriveRobot::rampVelocities(double dt_s) {
  const MotionLimits& l = m_options.limits;
  const double v = m_motors_enabled ? m_cmd_linear_mps : 0.0;
  const double w = m_motors_enabled ? m_cmd_angular_radps : 0.0;
  m_linear_mps = ramp(m_linear_mps, v, l.linear_accel_mps2, l.linear_decel_mps2, dt_s);
  m_angular_radps = ramp(m_angular_radps, w, l.angular_accel_radps2, l.angular_decel_radps2, dt_s);
}

// Exact arc for constant velocities over the step.
Pose2D DiffDriveRobot::integrate(const Pose2D& pose, double distance_m, double turn_rad) const {
  Pose2D delta{distance_m, 0.0, turn_rad};
  if (std::abs(turn_rad) > 1e-9) {
    const double r = distance_m / turn_rad;
    delta.x_m = r * std::sin(turn_rad);
    delta.y_m = r * (1.0 - std::cos(turn_rad));
  }
  return pose * delta;
}

// A translation that would push the body into a surface is refused (the robot stalls there);
// moving away from a surface it already touches is allowed, so it can never get stuck for good.
void DiffDriveRobot::moveTrue(double dt_s, double& distance_m, double& turn_rad) {
  distance_m = m_linear_mps * dt_s;
  turn_rad = m_angular_radps * dt_s;
  const Pose2D next = integrate(m_true, distance_m, turn_rad);
  m_stalled = false;
  if (m_world && distance_m != 0.0) {
    const double radius = m_options.body_radius_m;
    const double now = m_world->clearance_m({m_true.x_m, m_true.y_m});
    const double then = m_world->clearance_m({next.x_m, next.y_m});
    if (then < radius && then < now) {
      m_stalled = true;
      m_linear_mps = 0.0;
      distance_m = 0.0;
      m_true.heading_rad = normalizeAngle(m_true.heading_rad + turn_rad);  // turning in place is still free
      return;
    }
  }
  m_true = next;
}

// Odometry sees the true wheel motion with a systematic scale and random noise growing with the motion.
void DiffDriveRobot::updateOdometry(double distance_m, double turn_rad) {
  if (distance_m == 0.0 && turn_rad == 0.0) return;
  const OdometryNoise& n = m_options.odometry;
  std::normal_distribution<double> normal(0.0, 1.0);
  const double d_abs = std::abs(distance_m), t_abs = std::abs(turn_rad);
  const double d = distance_m * n.linear_scale + normal(m_rng) * n.linear_sigma_per_sqrt_m * std::sqrt(d_abs);
  const double t = turn_rad * n.angular_scale * (1.0 + turnSlip()) +
                   normal(m_rng) * (n.angular_sigma_per_sqrt_rad * std::sqrt(t_abs) +
                                    n.angular_sigma_per_sqrt_m * std::sqrt(d_abs));
  m_odometry = integrate(m_odometry, d, t);
}

double DiffDriveRobot::turnSlip() {
  const OdometryNoise& n = m_options.odometry;
  if (n.turn_slip_mean == 0.0 && n.turn_slip_sigma == 0.0) return 0.0;
  const bool turning = std::abs(m_angular_radps) >= n.turn_ends_below_radps;
  if (turning && !m_in_turn) {
    std::normal_distribution<double> normal(n.turn_slip_mean, n.turn_slip_sigma);
    m_turn_slip = normal(m_slip_rng);
  }
  m_in_turn = turning;
  return m_turn_slip;
}

SipOdometry DiffDriveRobot::sipOdometry() const {
  return toSipOdometry(m_odometry, m_linear_mps, m_angular_radps, m_options.wheel_base_m);
}

SipOdometry toSipOdometry(const Pose2D& odometry, double linear_mps, double angular_radps, double wheel_base_m) {
  SipOdometry sip;
  sip.x_mm = static_cast<std::int32_t>(std::lround(odometry.x_m * 1000.0));
  sip.y_mm = static_cast<std::int32_t>(std::lround(odometry.y_m * 1000.0));
  const double turns = odometry.heading_rad / (2.0 * std::numbers::pi);
  sip.heading_units = static_cast<std::int32_t>(std::lround(turns * 4096.0)) & 4095;
  const double half = angular_radps * wheel_base_m / 2.0;
  sip.left_mmps = static_cast<std::int32_t>(std::lround((linear_mps - half) * 1000.0));
  sip.right_mmps = static_cast<std::int32_t>(std::lround((linear_mps + half) * 1000.0));
  return sip;
}

}  // namespace slamr::sim
