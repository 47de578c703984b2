#pragma once
// Test fakes of the three devices on pseudo-terminals, answering with the device-side codecs (SCIP 2.0
// sensor side, ID-12 frames, ARCOS SIPs). Wall-clock driven and deliberately simple: just enough device
// behaviour to exercise the drivers (handshakes, streaming, watchdog, power-up after a replug).
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include "core/common/pose2d.h"
#include "core/devices/protocol/p2os.h"
#include "core/devices/protocol/p2os_config.h"
#include "core/devices/protocol/scip2_device.h"
#include "core/devices/testing/pty_port.h"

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
  FakeUrg(PtyPort& port, FakeUrgOptions options, QObject* parent = nullptr);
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

  PtyPort& m_port;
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
  explicit FakeId12(PtyPort& port, QObject* parent = nullptr) : QObject(parent), m_port(port) {}
  bool send(const std::string& tag_id);  // true when the frame left intact
  int framesSent() const { return m_sent; }
  int framesIntact() const { return m_intact; }

 private:
  PtyPort& m_port;
  int m_sent = 0;
  int m_intact = 0;
};

struct FakePioneerOptions {
  p2os::RobotIdentity identity{"FakeBot", "Pioneer", "P3AT-SH"};
  int sip_period_ms = 100;
  int watchdog_ms = 2000;
  bool offer_config = true;
  p2os::ConfigPacket config;  // what CONFIG answers (its subtype follows identity)
  Pose2D start;  // odometry at power-up
};

class FakePioneer final : public QObject {
  Q_OBJECT
 public:
  FakePioneer(PtyPort& port, FakePioneerOptions options, QObject* parent = nullptr);
  void powerUp();
  bool open() const { return m_state == State::Open; }
  bool watchdogTripped() const { return m_watchdog_tripped; }
  bool motorsEnabled() const { return m_motors_enabled; }
  double linear_mps() const { return m_v_mps; }
  double angular_radps() const { return m_w_radps; }
  const Pose2D& pose() const { return m_pose; }
  int sipsSent() const { return m_sips_sent; }
  int sipsIntact() const { return m_sips_intact; }
  int eStops() const { return m_estops; }
  int closes() const { return m_closes; }
  int pulses() const { return m_pulses; }
  // What the next SIPs say: BATTERY (0.1 V) and the stall/bumper bits.
  void setBattery(std::uint8_t battery_dv) { m_battery_dv = battery_dv; }
  void setStallBumpers(std::uint16_t bits) { m_stall_bumpers = bits; }

 private:
  enum class State { WaitSync0, WaitSync1, WaitSync2, Ready, Open };
  void onBytes(const QByteArray& bytes);
  void onCommand(const p2os::ClientCommand& command);
  void onSipTimer();
  void send(const p2os::Bytes& packet);

  PtyPort& m_port;
  FakePioneerOptions m_options;
  p2os::PacketDecoder m_decoder;
  QTimer m_timer;
  QElapsedTimer m_since_packet;
  State m_state = State::WaitSync0;
  Pose2D m_pose;
  double m_v_mps = 0.0;
  double m_w_radps = 0.0;
  bool m_motors_enabled = false;
  bool m_watchdog_tripped = false;
  int m_sips_sent = 0;
  int m_sips_intact = 0;
  int m_estops = 0;
  int m_closes = 0;
  int m_pulses = 0;
  std::uint8_t m_battery_dv = 130;
  std::uint16_t m_stall_bumpers = 0;
};

}  // namespace slamr::devices::testing
