#include "core/sim/sim_world_runner.h"

#include <algorithm>

namespace slamr::sim {
namespace {

// splitmix64: independent, reproducible streams per model from the one user seed.
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

SimWorldRunner::SimWorldRunner(World world, const SimRunnerOptions& options)
    : m_options(options),
      m_world(std::make_unique<World>(std::move(world))),
      m_geometry(std::make_unique<WorldGeometry>(*m_world)),
      m_robot(options.robot, m_world->start, streamSeed(options.seed, 0), m_geometry.get()),
      m_laser(options.laser, streamSeed(options.seed, 1)),
      m_rfid(options.rfid, streamSeed(options.seed, 2)),
      m_scan_period(options.scan_period_s, options.scan_period_s),
      m_odometry_period(options.odometry_period_s, options.odometry_period_s),
      m_rfid_period(options.rfid_poll_period_s, options.rfid_poll_period_s) {
  m_pending_moves = m_world->moves;
  // Latest first, equal times in file order reversed, so popping the back applies them in file order.
  std::stable_sort(m_pending_moves.begin(), m_pending_moves.end(),
                   [](const ObjectMove& a, const ObjectMove& b) { return a.at_s < b.at_s; });
  std::reverse(m_pending_moves.begin(), m_pending_moves.end());
  applyDueMoves();  // a move at time 0 is the world's real first state
}

// The object is carried between two physics steps: the laser and reader see it at its new place from the next
// step on. The geometry is recompiled in place, so the robot's pointer to it stays valid.
void SimWorldRunner::applyDueMoves() {
  bool moved = false;
  while (!m_pending_moves.empty() && m_pending_moves.back().at_s <= m_clock.now_s() + 1e-9) {
    moved = applyMove(*m_world, m_pending_moves.back()) || moved;
    m_pending_moves.pop_back();
  }
  if (moved) *m_geometry = WorldGeometry(*m_world);
}

void SimWorldRunner::setAutopilot(std::unique_ptr<DriveFollower> follower) {
  m_autopilot = std::move(follower);
  m_autopilot_finished_s.reset();
}

std::vector<SimOutput> SimWorldRunner::advance(double dt_s) {
  std::vector<SimOutput> out;
  const std::int64_t step_us = std::max<std::int64_t>(1, SimClock::toMicroseconds(m_options.physics_dt_s));
  // Time shorter than a step is kept for the next call, so callers may advance by any amount.
  m_pending_us += std::max<std::int64_t>(0, SimClock::toMicroseconds(dt_s));
  while (m_pending_us >= step_us) {
    m_pending_us -= step_us;
    stepOnce(out);
  }
  return out;
}

void SimWorldRunner::stepOnce(std::vector<SimOutput>& out) {
  const std::int64_t step_us = std::max<std::int64_t>(1, SimClock::toMicroseconds(m_options.physics_dt_s));
  if (m_autopilot && !m_autopilot->finished()) {
    const VelocityCommand cmd = m_autopilot->update(m_robot.truePose(), m_clock.now_s());
    m_robot.command(cmd.linear_mps, cmd.angular_radps);
    if (m_autopilot->finished()) m_autopilot_finished_s = m_clock.now_s();
  }
  m_clock.advance_us(step_us);
  applyDueMoves();
  m_robot.step(static_cast<double>(step_us) * 1e-6);
  const double now = m_clock.now_s();
  if (m_odometry_period.due(m_clock)) out.emplace_back(odometryOutput());
  if (m_scan_period.due(m_clock) && m_options.laser_enabled) {
    out.emplace_back(SimScanOutput{now, m_laser.scan(*m_geometry, m_robot.truePose(), now),
                                   m_robot.odometryPose(), m_robot.truePose()});
  }
  if (m_rfid_period.due(m_clock) && m_options.rfid_enabled) {
    if (auto read = m_rfid.update(*m_geometry, m_robot.truePose(), now))
      out.emplace_back(SimTagOutput{now, *read, m_robot.truePose()});
  }
}

SimOdometryOutput SimWorldRunner::odometryOutput() const {
  SimOdometryOutput o;
  o.time_s = m_clock.now_s();
  o.odometry_pose = m_robot.odometryPose();
  o.linear_mps = m_robot.linear_mps();
  o.angular_radps = m_robot.angular_radps();
  o.sip = m_robot.sipOdometry();
  o.moving = m_robot.moving();
  o.stalled = m_robot.stalled();
  o.motors_enabled = m_robot.motorsEnabled();
  o.watchdog_tripped = m_robot.watchdogTripped();
  o.true_pose = m_robot.truePose();
  return o;
}

}  // namespace slamr::sim
