#pragma once
// The Pioneer 3 controller (ARCOS/P2OS), robot side, as a pure state machine: client packets go in and
// act on a DiffDriveRobot, SIP cycles (every 100 ms of sim time) come in as odometry snapshots, and the
// bytes the controller would send come out. Handshake SYNC0 → SYNC1 → SYNC2 (name, class, subclass),
// OPEN starts the SIPs, CONFIG (18) answers the CONFIG packet ARIA waits for, CLOSE returns to the
// handshake. Every packet feeds the robot's watchdog; when the client goes quiet the robot stops.
#include <array>
#include <cstdint>
#include <span>

#include "core/devices/protocol/p2os.h"
#include "core/devices/protocol/p2os_config.h"
#include "core/sim/diff_drive_robot.h"
#include "core/sim/emulators/robot_model.h"
#include "core/sim/sim_world_runner.h"

namespace slamr::sim {

struct PioneerEmulatorOptions {
  p2os::RobotIdentity identity = robotIdentity(RobotModel::P3AT);
  p2os::ConfigPacket config = robotConfig(RobotModel::P3AT);
  std::uint8_t battery_dv = 130;  // 13.0 V
  int position_bits = 15;         // XPOS/YPOS wrap as on the old firmware ARIA expects
  double vel2_unit_mps = 0.02;    // VEL2 wheel units on a P3: 20 mm/s
  // False when an autopilot drives the robot: sessions then never stop it or switch its motors off, so
  // a client connecting or leaving does not disturb the scripted run.
  bool host_drives = true;
  bool answers_config = true;  // false: old firmware without CONFIG (18), so the client goes on without it
};

PioneerEmulatorOptions pioneerEmulatorOptions(RobotModel model);

class PioneerEmulator {
 public:
  // An autopilot's run has ended and the host takes the robot over (motion commands count from now on).
  enum class State { WaitSync0, WaitSync1, WaitSync2, Ready, Open };

  struct Counters {
    std::uint64_t commands = 0;  // client packets acted on
    std::uint64_t ignored = 0;   // packets with nothing to do in the current state, or unknown ones
    std::uint64_t sips = 0;
    std::uint64_t sessions = 0;  // OPENs
  };

  explicit PioneerEmulator(PioneerEmulatorOptions options = {});

  // Client bytes (fragments, garbage and ARIA's "WMS2\r" welcome); commands act on `robot` at once.
  p2os::Bytes onHostBytes(std::span<const std::uint8_t> bytes, DiffDriveRobot& robot);
  // The SIP for this cycle while a session is open, else nothing.
  p2os::Bytes onSipCycle(const SimOdometryOutput& odometry);
  // Back to the handshake (power-up, client gone): the robot is stopped and its motors disabled.
  void powerUp(DiffDriveRobot& robot);
  // The autopilot's script has ended: from now on the client drives (host_drives), so an operator can take the
  // robot on from where the script left it (teleop, navigation).
  void handOverToHost() { m_options.host_drives = true; }
  bool hostDrives() const { return m_options.host_drives; }

  State state() const { return m_state; }
  bool open() const { return m_state == State::Open; }
  const Counters& counters() const { return m_counters; }
  // Client packets with this command number received in open sessions (PULSE, CLOSE, E_STOP, ...).
  std::uint64_t openCommands(std::uint8_t number) const { return m_open_commands[number]; }
  const protocol::CodecCounters& decoderCounters() const { return m_decoder.counters(); }

 private:
  p2os::Bytes onPacket(const p2os::ClientCommand& command, DiffDriveRobot& robot);
  p2os::Bytes onHandshake(const p2os::ClientCommand& command);
  p2os::Bytes onOpenCommand(const p2os::ClientCommand& command, DiffDriveRobot& robot);
  void applyLimit(const p2os::ClientCommand& command, DiffDriveRobot& robot) const;

  PioneerEmulatorOptions m_options;
  p2os::PacketDecoder m_decoder;
  State m_state = State::WaitSync0;
  Counters m_counters;
  std::array<std::uint64_t, 256> m_open_commands{};
};

// The standard SIP for an odometry snapshot, wrapped to `position_bits`.
p2os::StandardSip makeSip(const SimOdometryOutput& odometry, std::uint8_t battery_dv, int position_bits);

}  // namespace slamr::sim
