#pragma once
// Advances robot and sensors in sim time and hands out timestamped outputs: laser scans (raw steps),
// SIP-like odometry, tag reads and the true pose. The pty emulators wrap this; tests drive it directly.
#include <cstdint>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include "core/sim/diff_drive_robot.h"
#include "core/sim/drive_follower.h"
#include "core/sim/id12_model.h"
#include "core/sim/sim_clock.h"
#include "core/sim/urg_model.h"
#include "core/sim/world.h"
#include "core/sim/world_geometry.h"

namespace slamr::sim {

struct SimRunnerOptions {
  DiffDriveOptions robot = pioneer3AtOptions();
  UrgOptions laser;
  Id12Options rfid;
  double physics_dt_s = 0.01;
  double scan_period_s = 0.1;      // URG-04LX at 600 rpm
  double odometry_period_s = 0.1;  // ARCOS SIP cycle
  double rfid_poll_period_s = 0.01;
  bool laser_enabled = true;       // BM / QT
  bool rfid_enabled = true;
  std::uint64_t seed = 1;          // one seed; each model gets its own stream derived from it
};

struct SimScanOutput {
  double time_s = 0.0;
  UrgRawScan raw;
  Pose2D odometry_pose;  // robot odometry when the scan was taken
  Pose2D true_pose;
};

struct SimOdometryOutput {
  double time_s = 0.0;
  Pose2D odometry_pose;
  double linear_mps = 0.0;
  double angular_radps = 0.0;
  SipOdometry sip;
  bool moving = false;
  bool stalled = false;
  bool motors_enabled = true;
  bool watchdog_tripped = false;
  Pose2D true_pose;
};

struct SimTagOutput {
  double time_s = 0.0;
  TagDetection read;
  Pose2D true_pose;
};

using SimOutput = std::variant<SimScanOutput, SimOdometryOutput, SimTagOutput>;

inline double simOutputTime_s(const SimOutput& output) {
  return std::visit([](const auto& o) { return o.time_s; }, output);
}

class SimWorldRunner {
 public:
  SimWorldRunner(World world, const SimRunnerOptions& options);

  // Runs the physics steps that fit in dt_s (a remainder carries over to the next call) and returns
  // what the devices produced, in time order. Never sleeps: the caller sets the pace (1x, or flat out).
  std::vector<SimOutput> advance(double dt_s);

  // Host commands (from the ARCOS emulator or a test); a running autopilot overrides them.
  void setVelocityCommand(double linear_mps, double angular_radps) { m_robot.command(linear_mps, angular_radps); }
  void pulse() { m_robot.pulse(); }
  void setLaserEnabled(bool enabled) { m_options.laser_enabled = enabled; }

  // A script that drives the robot from its true pose; null removes it.
  void setAutopilot(std::unique_ptr<DriveFollower> follower);
  bool autopilotFinished() const { return !m_autopilot || m_autopilot->finished(); }
  // Sim time at which the autopilot's last step completed; nullopt while it runs (or without one).
  std::optional<double> autopilotFinishedAt_s() const { return m_autopilot_finished_s; }

  double time_s() const { return m_clock.now_s(); }
  DiffDriveRobot& robot() { return m_robot; }
  const DiffDriveRobot& robot() const { return m_robot; }
  // The world as it is now: moved objects stand where their last due move put them.
  const World& world() const { return *m_world; }
  const WorldGeometry& geometry() const { return *m_geometry; }
  const SimRunnerOptions& options() const { return m_options; }

 private:
  void stepOnce(std::vector<SimOutput>& out);
  SimOdometryOutput odometryOutput() const;

  SimRunnerOptions m_options;
  void applyDueMoves();

  std::unique_ptr<World> m_world;             // heap: the geometry and robot borrow them; moves change it
  std::unique_ptr<WorldGeometry> m_geometry;  // recompiled in place when an object moves (the robot keeps it)
  std::vector<ObjectMove> m_pending_moves;    // not yet applied, latest first (so the next is at the back)
  SimClock m_clock;
  DiffDriveRobot m_robot;
  UrgModel m_laser;
  Id12Model m_rfid;
  SimPeriod m_scan_period;
  SimPeriod m_odometry_period;
  SimPeriod m_rfid_period;
  std::unique_ptr<DriveFollower> m_autopilot;
  std::optional<double> m_autopilot_finished_s;
  std::int64_t m_pending_us = 0;
};

}  // namespace slamr::sim
