#pragma once
// A differential-drive robot (Pioneer 3-AT / 3-DX): commanded vs actual velocities with acceleration
// limits, a watchdog, collisions that stop it, and noisy wheel odometry kept apart from the true pose.
#include <cstdint>
#include <numbers>
#include <random>

#include "core/common/pose2d.h"
#include "core/sim/world_geometry.h"

namespace slamr::sim {

struct MotionLimits {
  double max_linear_mps = 1.2;
  double max_angular_radps = 300.0 * std::numbers::pi / 180.0;
  double linear_accel_mps2 = 0.3;   // ARCOS TransAccel default, 300 mm/s²
  double linear_decel_mps2 = 0.3;
  double angular_accel_radps2 = 100.0 * std::numbers::pi / 180.0;  // RotAccel default, 100 °/s²
  double angular_decel_radps2 = 100.0 * std::numbers::pi / 180.0;
};

struct OdometryNoise {
  double linear_scale = 1.0;            // systematic: wheel diameter error
  double angular_scale = 1.0;           // systematic: skid-steer slip on turns (P3-AT turns less than it counts)
  double linear_sigma_per_sqrt_m = 0.005;   // random error per sqrt(metre) travelled
  double angular_sigma_per_sqrt_rad = 0.01; // random heading error per sqrt(radian) turned
  double angular_sigma_per_sqrt_m = 0.002;  // random heading drift per sqrt(metre) travelled
  // Skid-steer slip per turn (realistic profile; 0 = off, as before): the wheels skid sideways while the body
  // turns, so the encoders count more rotation than the body made — a fraction drawn afresh for every turn.
  double turn_slip_mean = 0.0;
  double turn_slip_sigma = 0.0;
  double turn_ends_below_radps = 0.05;  // a turn ends when the rotation rate falls below this
};

struct DiffDriveOptions {
  MotionLimits limits;
  OdometryNoise odometry;
  double watchdog_s = 2.0;   // stop when no command or pulse for this long; <= 0 disables
  double body_radius_m = 0.26;  // collision circle
  double wheel_base_m = 0.40;   // track width, for wheel speeds
};

DiffDriveOptions pioneer3AtOptions();
DiffDriveOptions pioneer3DxOptions();

// Odometry in the units of an ARCOS SIP: mm, 4096 angle units per turn, wheel speeds in mm/s.
struct SipOdometry {
  std::int32_t x_mm = 0;
  std::int32_t y_mm = 0;
  std::int32_t heading_units = 0;  // 0..4095
  std::int32_t left_mmps = 0;
  std::int32_t right_mmps = 0;
};

// The SIP units of an odometry pose and the wheel speeds of a body velocity (track width wheel_base_m).
SipOdometry toSipOdometry(const Pose2D& odometry, double linear_mps, double angular_radps, double wheel_base_m);

class DiffDriveRobot {
 public:
  // world is borrowed and may be null (no collisions); it must outlive the robot.
  DiffDriveRobot(const DiffDriveOptions& options, const Pose2D& start, std::uint64_t seed,
                 const WorldGeometry* world = nullptr);

  // Velocity command (clamped to the limits); it also feeds the watchdog.
  void command(double linear_mps, double angular_radps);
  void pulse();  // keeps the watchdog quiet without changing the command
  void setMotorsEnabled(bool enabled);
  void emergencyStop();  // stops at once, no deceleration ramp
  void resetOdometry();
  void setLimits(const MotionLimits& limits) { m_options.limits = limits; }

  void step(double dt_s);

  double time_s() const { return m_time_s; }
  const Pose2D& truePose() const { return m_true; }
  const Pose2D& odometryPose() const { return m_odometry; }
  double linear_mps() const { return m_linear_mps; }
  double angular_radps() const { return m_angular_radps; }
  double commandedLinear_mps() const { return m_cmd_linear_mps; }
  double commandedAngular_radps() const { return m_cmd_angular_radps; }
  bool stalled() const { return m_stalled; }
  bool watchdogTripped() const { return m_watchdog_tripped; }
  bool motorsEnabled() const { return m_motors_enabled; }
  bool moving() const { return m_linear_mps != 0.0 || m_angular_radps != 0.0; }
  const DiffDriveOptions& options() const { return m_options; }

  SipOdometry sipOdometry() const;

 private:
  void updateWatchdog();
  void rampVelocities(double dt_s);
  Pose2D integrate(const Pose2D& pose, double distance_m, double turn_rad) const;
  void moveTrue(double dt_s, double& distance_m, double& turn_rad);
  void updateOdometry(double distance_m, double turn_rad);
  double turnSlip();  // this turn's slip fraction; draws a new one when a turn begins

  DiffDriveOptions m_options;
  const WorldGeometry* m_world;
  std::mt19937_64 m_rng;
  std::mt19937_64 m_slip_rng;  // its own stream: with slip off every other draw stays as it was
  bool m_in_turn = false;
  double m_turn_slip = 0.0;
  double m_time_s = 0.0;
  double m_last_command_s = 0.0;
  double m_cmd_linear_mps = 0.0;
  double m_cmd_angular_radps = 0.0;
  double m_linear_mps = 0.0;
  double m_angular_radps = 0.0;
  bool m_motors_enabled = true;
  bool m_stalled = false;
  bool m_watchdog_tripped = false;
  Pose2D m_true;
  Pose2D m_odometry;
};

}  // namespace slamr::sim
