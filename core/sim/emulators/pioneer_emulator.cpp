#include "core/sim/emulators/pioneer_emulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slamr::sim {

namespace cmd = p2os::command;

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Commands that move the robot or switch its motors: an autopilot run ignores them.
bool isMotionCommand(std::uint8_t number) {
  switch (number) {
    case cmd::kEnable: case cmd::kVel: case cmd::kRVel: case cmd::kVel2: case cmd::kEStop:
    case cmd::kSetV: case cmd::kSetRV: case cmd::kSetA: case cmd::kSetRA:
      return true;
    default:
      return false;
  }
}

std::int16_t clampInt16(double value) {
  return static_cast<std::int16_t>(std::clamp(std::lround(value), -32768L, 32767L));
}

}  // namespace

PioneerEmulatorOptions pioneerEmulatorOptions(RobotModel model) {
  PioneerEmulatorOptions options;
  options.identity = robotIdentity(model);
  options.config = robotConfig(model);
  return options;
}

PioneerEmulator::PioneerEmulator(PioneerEmulatorOptions options) : m_options(std::move(options)) {}

void PioneerEmulator::powerUp(DiffDriveRobot& robot) {
  m_decoder.reset();
  m_state = State::WaitSync0;
  if (!m_options.host_drives) return;
  robot.emergencyStop();
  robot.setMotorsEnabled(false);  // the real controller waits for ENABLE 1
}

p2os::Bytes PioneerEmulator::onHostBytes(std::span<const std::uint8_t> bytes, DiffDriveRobot& robot) {
  p2os::Bytes out;
  for (const p2os::Bytes& payload : m_decoder.feed(bytes)) {
    auto command = p2os::decodeClientCommand(payload);
    if (!command) {
      ++m_counters.ignored;
      continue;
    }
    const p2os::Bytes reply = onPacket(*command, robot);
    out.insert(out.end(), reply.begin(), reply.end());
  }
  return out;
}

p2os::Bytes PioneerEmulator::onPacket(const p2os::ClientCommand& command, DiffDriveRobot& robot) {
  if (m_state != State::Open) {
    if (m_state == State::Ready && command.number == cmd::kOpen) {
      m_state = State::Open;
      ++m_counters.sessions;
      ++m_counters.commands;
      if (m_options.host_drives) {
        robot.emergencyStop();
        robot.setMotorsEnabled(false);  // until ENABLE 1
      }
      robot.resetOdometry();  // a fresh session starts its odometry at zero, as ARCOS does
      robot.pulse();
      return {};
    }
    return onHandshake(command);
  }
  robot.pulse();  // any packet from the client keeps the watchdog quiet
  return onOpenCommand(command, robot);
}

p2os::Bytes PioneerEmulator::onHandshake(const p2os::ClientCommand& command) {
  // SYNC0 always (re)starts the handshake; a SYNC out of turn is not answered, so the client times out
  // and starts again from SYNC0.
  const int expected = m_state == State::WaitSync1 ? 1 : m_state == State::WaitSync2 ? 2 : 0;
  if (command.number == cmd::kSync0 && command.arg_type == p2os::ClientCommand::ArgType::None) {
    m_state = State::WaitSync1;
    ++m_counters.commands;
    return p2os::encodeSyncEcho(cmd::kSync0);
  }
  if (command.number != expected || command.number == cmd::kSync0 ||
      command.arg_type != p2os::ClientCommand::ArgType::None) {
    ++m_counters.ignored;
    if (m_state != State::Ready) m_state = State::WaitSync0;
    return {};
  }
  ++m_counters.commands;
  if (command.number == cmd::kSync1) {
    m_state = State::WaitSync2;
    return p2os::encodeSyncEcho(cmd::kSync1);
  }
  m_state = State::Ready;
  return p2os::encodeSync2Echo(m_options.identity);
}

p2os::Bytes PioneerEmulator::onOpenCommand(const p2os::ClientCommand& c, DiffDriveRobot& robot) {
  ++m_counters.commands;
  ++m_open_commands[c.number];
  if (!m_options.host_drives && isMotionCommand(c.number)) return {};
  const double arg = c.int_arg;
  switch (c.number) {
    case cmd::kPulse:
    case cmd::kOpen:
      return {};
    case cmd::kClose:
      if (m_options.host_drives) {
        robot.emergencyStop();
        robot.setMotorsEnabled(false);
      }
      m_state = State::WaitSync0;  // no more SIPs; a client may handshake again
      return {};
    case cmd::kEnable:
      robot.setMotorsEnabled(c.int_arg != 0);
      return {};
    case cmd::kSetO:
      robot.resetOdometry();
      return {};
    case cmd::kVel:
      robot.command(arg * 0.001, robot.commandedAngular_radps());
      return {};
    case cmd::kRVel:
      robot.command(robot.commandedLinear_mps(), arg * kDegToRad);
      return {};
    case cmd::kVel2: {
      const auto [left, right] = p2os::vel2Wheels(c.int_arg);
      const double left_mps = left * m_options.vel2_unit_mps, right_mps = right * m_options.vel2_unit_mps;
      robot.command((left_mps + right_mps) / 2.0, (right_mps - left_mps) / robot.options().wheel_base_m);
      return {};
    }
    case cmd::kEStop:
      robot.emergencyStop();
      return {};
    case cmd::kSetV:
    case cmd::kSetRV:
    case cmd::kSetA:
    case cmd::kSetRA:
      applyLimit(c, robot);
      return {};
    case cmd::kConfig:
      if (!m_options.answers_config) return {};
      return p2os::encodeConfig(m_options.config);
    default:
      // BATTERYINFO (62) is also the old "simulator exit": like HOSTBAUD, SONAR and the rest it changes
      // nothing here.
      --m_counters.commands;
      ++m_counters.ignored;
      return {};
  }
}

void PioneerEmulator::applyLimit(const p2os::ClientCommand& c, DiffDriveRobot& robot) const {
  MotionLimits limits = robot.options().limits;
  const double trans_top_mps = m_options.config.trans_vel_top * 0.001;
  const double rot_top_radps = m_options.config.rot_vel_top * kDegToRad;
  const double magnitude = std::abs(static_cast<double>(c.int_arg));
  if (magnitude <= 0.0) return;  // zero is no limit a robot could move with: ignore it
  switch (c.number) {
    case cmd::kSetV: limits.max_linear_mps = std::min(magnitude * 0.001, trans_top_mps); break;
    case cmd::kSetRV: limits.max_angular_radps = std::min(magnitude * kDegToRad, rot_top_radps); break;
    case cmd::kSetA:  // negative: deceleration
      (c.int_arg < 0 ? limits.linear_decel_mps2 : limits.linear_accel_mps2) = magnitude * 0.001;
      break;
    case cmd::kSetRA:
      (c.int_arg < 0 ? limits.angular_decel_radps2 : limits.angular_accel_radps2) = magnitude * kDegToRad;
      break;
    default: return;
  }
  robot.setLimits(limits);
}

p2os::Bytes PioneerEmulator::onSipCycle(const SimOdometryOutput& odometry) {
  if (m_state != State::Open) return {};
  ++m_counters.sips;
  return p2os::encodeSip(makeSip(odometry, m_options.battery_dv, m_options.position_bits));
}

p2os::StandardSip makeSip(const SimOdometryOutput& odometry, std::uint8_t battery_dv, int position_bits) {
  const std::uint32_t mask = position_bits >= 16 ? 0xFFFFu : (1u << position_bits) - 1u;
  p2os::StandardSip sip;
  sip.moving = odometry.moving;
  // Two's complement wraps negative positions the way the firmware's counters do.
  sip.x_raw = static_cast<std::uint16_t>(static_cast<std::uint32_t>(odometry.sip.x_mm) & mask);
  sip.y_raw = static_cast<std::uint16_t>(static_cast<std::uint32_t>(odometry.sip.y_mm) & mask);
  const int th = odometry.sip.heading_units & 4095;
  sip.th_raw = static_cast<std::int16_t>(th >= 2048 ? th - 4096 : th);
  sip.left_vel_mm_s = clampInt16(odometry.sip.left_mmps);
  sip.right_vel_mm_s = clampInt16(odometry.sip.right_mmps);
  sip.battery_dv = battery_dv;
  sip.stall_bumpers = odometry.stalled ? 0x0101 : 0;
  sip.control = sip.th_raw;
  sip.flags = odometry.motors_enabled ? 0x01 : 0x00;
  sip.battery_x10 = static_cast<std::uint16_t>(battery_dv);
  sip.rot_vel_ddeg_s = clampInt16(odometry.angular_radps / kDegToRad * 10.0);
  return sip;
}

}  // namespace slamr::sim
