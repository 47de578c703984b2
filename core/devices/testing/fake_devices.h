#pragma once
// Test fakes of the three devices on pseudo-terminals, answering with the device-side codecs (SCIP 2.0
// sensor side, ID-12 frames) and, for the base, the simulator's Pioneer emulator. Wall-clock driven: just
// enough device behaviour to exercise the drivers (handshakes, streaming, watchdog, power-up after a replug).
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include "core/common/pose2d.h"
#include "core/devices/protocol/p2os.h"
#include "core/devices/protocol/p2os_config.h"
#include "core/devices/protocol/scip2_device.h"
#include "core/devices/testing/fake_device_port.h"
#include "core/sim/diff_drive_robot.h"
#include "core/sim/emulators/pioneer_emulator.h"

namespace slamr::devices::testing {

struct FakeUrgOptions {
  scip2::SensorParameters params = scip2::urg04lxParameters();
  int scan_period_ms = 100;         // 600 rpm
  std::uint32_t clock_start_ms = 0; // the sensor clock at power-up (near 2^24 to test the wrap)
  bool starts_in_scip11 = false;    // old firmware: QT answers "E" until SCIP2.0
};

class FakeUrg final : public QObject {
  Q_OBJECT
 public:
  FakeUrg(FakeDevicePort& port, FakeUrgOptions options, QObject* parent = nullptr);
  void powerUp();  // after a replug
  int scansSent() const { return m_scans_sent; }
  int scansIntact() const { return m_scans_intact; }
  bool streaming() const { return m_streaming; }
  int commandsSeen() const { return m_commands; }
  // The range of value i in every scan (a few are error codes).
  static std::uint32_t rangeOf(std::size_t i);

 private:
  void onBytes(const QByteArray& bytes);
  void answer(const scip2::Command& command);
  void sendScan();
  std::uint32_t clockMs() const;

  FakeDevicePort& m_port;
  FakeUrgOptions m_options;
  scip2::DeviceParser m_parser;
  QTimer m_timer;
  QElapsedTimer m_clock;
  scip2::Command m_stream;
  bool m_scip11 = false;
  bool m_laser_on = false;
  bool m_streaming = false;
  int m_scans_sent = 0;
  int m_scans_intact = 0;
  int m_commands = 0;
};

class FakeId12 final : public QObject {
  Q_OBJECT
 public:
  explicit FakeId12(FakeDevicePort& port, QObject* parent = nullptr) : QObject(parent), m_port(port) {}
  bool send(const std::string& tag_id);  // true when the frame left intact
  int framesSent() const { return m_sent; }
  int framesIntact() const { return m_intact; }

 private:
  FakeDevicePort& m_port;
  int m_sent = 0;
  int m_intact = 0;
};

struct FakePioneerOptions {
  p2os::RobotIdentity identity{"FakeBot", "Pioneer", "P3AT-SH"};
  int sip_period_ms = 100;
  int watchdog_ms = 2000;
  bool offer_config = true;
  p2os::ConfigPacket config;  // what CONFIG answers (its subtype follows identity)
  Pose2D start;  // what the odometry reads when a session opens (ARCOS zeroes it at OPEN; this adds an offset)
};

// The simulator's Pioneer (sim::PioneerEmulator: the SYNC handshake, the commands, CONFIG and the SIP's fields)
// on a fake port, stepped by the wall clock. It is not `slamr sim`'s base because the driver tests look at what
// the driver commanded, not at a physical robot: the robot is ideal (velocities taken at once, no speed clamp,
// no odometry noise), its odometry may start at any pose (the 15-bit wrap), and the test sets the battery and
// the stall bits each SIP carries.
class FakePioneer final : public QObject {
  Q_OBJECT
 public:
  FakePioneer(FakeDevicePort& port, FakePioneerOptions options, QObject* parent = nullptr);
  void powerUp();
  bool open() const { return m_emulator.open(); }
  bool watchdogTripped() const { return m_robot.watchdogTripped(); }
  bool motorsEnabled() const { return m_robot.motorsEnabled(); }
  double linear_mps() const { return m_robot.commandedLinear_mps(); }
  double angular_radps() const { return m_robot.commandedAngular_radps(); }
  Pose2D pose() const { return m_options.start * m_robot.odometryPose(); }
  int sipsSent() const { return m_sips_sent; }
  int sipsIntact() const { return m_sips_intact; }
  int eStops() const { return openCommands(p2os::command::kEStop); }
  int closes() const { return openCommands(p2os::command::kClose); }
  int pulses() const { return openCommands(p2os::command::kPulse); }
  // What the next SIPs say: BATTERY (0.1 V) and the stall/bumper bits.
  void setBattery(std::uint8_t battery_dv) { m_battery_dv = battery_dv; }
  void setStallBumpers(std::uint16_t bits) { m_stall_bumpers = bits; }

 private:
  void onBytes(const QByteArray& bytes);
  void onSipTimer();
  void send(const p2os::Bytes& packet);
  int openCommands(std::uint8_t number) const { return static_cast<int>(m_emulator.openCommands(number)); }

  FakeDevicePort& m_port;
  FakePioneerOptions m_options;
  sim::DiffDriveRobot m_robot;
  sim::PioneerEmulator m_emulator;
  QTimer m_timer;
  QElapsedTimer m_since_step;
  int m_sips_sent = 0;
  int m_sips_intact = 0;
  std::uint8_t m_battery_dv = 130;
  std::uint16_t m_stall_bumpers = 0;
};

}  // namespace slamr::devices::testing
