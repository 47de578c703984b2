#include "core/devices/testing/fake_devices.h"

#include <cmath>
#include <span>

#include "core/devices/protocol/id12.h"
#include "core/devices/protocol/p2os_config.h"

namespace slamr::devices::testing {

namespace {

QByteArray bytesOf(const std::string& s) { return QByteArray(s.data(), static_cast<qsizetype>(s.size())); }
QByteArray bytesOf(const p2os::Bytes& b) {
  return QByteArray(reinterpret_cast<const char*>(b.data()), static_cast<qsizetype>(b.size()));
}

}  // namespace

// ---- URG
FakeUrg::FakeUrg(FakeDevicePort& port, FakeUrgOptions options, QObject* parent)
    : QObject(parent), m_port(port), m_options(std::move(options)), m_parser(m_options.params) {
  connect(&m_port, &FakeDevicePort::received, this, &FakeUrg::onBytes);
  connect(&m_timer, &QTimer::timeout, this, &FakeUrg::sendScan);
  powerUp();
}

void FakeUrg::powerUp() {
  m_parser = scip2::DeviceParser(m_options.params);
  m_scip11 = m_options.starts_in_scip11;
  m_laser_on = false;
  m_streaming = false;
  m_clock.start();
  m_timer.start(m_options.scan_period_ms);
}

std::uint32_t FakeUrg::clockMs() const {
  return static_cast<std::uint32_t>((m_options.clock_start_ms + m_clock.elapsed()) & 0xFFFFFF);
}

std::uint32_t FakeUrg::rangeOf(std::size_t i) { return i % 50 == 7 ? 1u : static_cast<std::uint32_t>(500 + i * 5); }

void FakeUrg::onBytes(const QByteArray& bytes) {
  for (const auto& command : m_parser.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())))) {
    ++m_commands;
    answer(command);
  }
}

void FakeUrg::answer(const scip2::Command& c) {
  using T = scip2::CommandType;
  if (m_scip11) {  // SCIP 1.1 firmware understands only the switch; everything else gets "E"
    if (c.type == T::Scip20) m_scip11 = false;
    m_port.writeFrame(bytesOf(scip2::replyStatus(c.echo, c.type == T::Scip20 ? "0" : "E")));
    return;
  }
  if (!c.ok()) {
    m_port.writeFrame(bytesOf(scip2::replyStatus(c.echo, c.error)));
    return;
  }
  switch (c.type) {
    case T::Scip20: m_port.writeFrame(bytesOf(scip2::replyStatus(c.echo, "0E"))); return;
    case T::Version:
      m_port.writeFrame(bytesOf(scip2::replyVersion(c.echo, {"Hokuyo", "URG-04LX", "3.3.00", "SCIP 2.0", "H000001"})));
      return;
    case T::Parameters: m_port.writeFrame(bytesOf(scip2::replyParameters(c.echo, m_options.params))); return;
    case T::Status:
      m_port.writeFrame(bytesOf(scip2::replyStatusInfo(
          c.echo, {m_options.params.model, m_laser_on ? "ON" : "OFF", "Initial(600[rpm])", "Normal", "115200",
                   scip2::encodeValue(clockMs(), 4), "Stable 000 no error."})));
      return;
    case T::LaserOn:
      m_port.writeFrame(bytesOf(scip2::replyStatus(c.echo, m_laser_on ? "02" : "00")));
      m_laser_on = true;
      return;
    case T::LaserOff:
      m_laser_on = false;
      m_streaming = false;
      m_port.writeFrame(bytesOf(scip2::replyStatus(c.echo, "00")));
      return;
    case T::Scan:
      if (!scip2::isStreaming(c.scan.command)) break;
      m_stream = c;
      m_streaming = true;
      m_laser_on = true;
      m_port.writeFrame(bytesOf(scip2::replyStatus(c.echo, "00")));
      return;
    default: break;
  }
  m_port.writeFrame(bytesOf(scip2::replyStatus(c.echo, "0E")));
}

void FakeUrg::sendScan() {
  if (!m_streaming || !m_port.plugged()) return;
  std::vector<std::uint32_t> ranges(static_cast<std::size_t>(m_stream.scan.valueCount()));
  for (std::size_t i = 0; i < ranges.size(); ++i) ranges[i] = rangeOf(i);
  const std::string reply =
      scip2::replyScan(scip2::streamEcho(m_stream, 0), "99", m_stream.scan.command, clockMs(), ranges);
  ++m_scans_sent;
  if (m_port.writeFrame(bytesOf(reply))) ++m_scans_intact;
}

// ---- ID-12
bool FakeId12::send(const std::string& tag_id) {
  auto frame = id12::encodeFrame(tag_id);
  if (!frame) return false;
  ++m_sent;
  const bool intact = m_port.writeFrame(bytesOf(*frame));
  if (intact) ++m_intact;
  return intact;
}

// ---- Pioneer
namespace {

// An ideal robot: what the driver commands is what it does, at once and without noise.
sim::DiffDriveOptions idealRobot(int watchdog_ms) {
  constexpr double kUnbounded = 1e9;
  sim::DiffDriveOptions options;
  options.limits = {kUnbounded, kUnbounded, kUnbounded, kUnbounded, kUnbounded, kUnbounded};
  options.odometry.linear_sigma_per_sqrt_m = 0.0;
  options.odometry.angular_sigma_per_sqrt_rad = 0.0;
  options.odometry.angular_sigma_per_sqrt_m = 0.0;
  options.watchdog_s = watchdog_ms * 1e-3;
  return options;
}

sim::PioneerEmulatorOptions emulatorOptions(const FakePioneerOptions& fake) {
  sim::PioneerEmulatorOptions options;
  options.identity = fake.identity;
  options.config = fake.config;
  options.config.subtype = fake.identity.subclass;
  options.answers_config = fake.offer_config;
  return options;
}

}  // namespace

FakePioneer::FakePioneer(FakeDevicePort& port, FakePioneerOptions options, QObject* parent)
    : QObject(parent),
      m_port(port),
      m_options(std::move(options)),
      m_robot(idealRobot(m_options.watchdog_ms), Pose2D{}, 1),
      m_emulator(emulatorOptions(m_options)) {
  connect(&m_port, &FakeDevicePort::received, this, &FakePioneer::onBytes);
  connect(&m_timer, &QTimer::timeout, this, &FakePioneer::onSipTimer);
  m_timer.start(m_options.sip_period_ms);
  powerUp();
}

void FakePioneer::powerUp() {
  m_emulator.powerUp(m_robot);
  m_since_step.start();
}

void FakePioneer::send(const p2os::Bytes& packet) {
  if (!packet.empty()) m_port.writeFrame(bytesOf(packet));
}

void FakePioneer::onBytes(const QByteArray& bytes) {
  send(m_emulator.onHostBytes(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                                            static_cast<std::size_t>(bytes.size())),
                              m_robot));
}

// One SIP cycle: the robot moves by the wall time since the last one (its watchdog counts that time too), and
// the SIP is the emulator's, with the test's battery and stall bits.
void FakePioneer::onSipTimer() {
  const double dt_s = static_cast<double>(m_since_step.restart()) * 1e-3;
  if (!m_emulator.open() || !m_port.plugged()) return;
  m_robot.step(dt_s);
  sim::SimOdometryOutput odometry;
  odometry.sip =
      sim::toSipOdometry(pose(), m_robot.linear_mps(), m_robot.angular_radps(), m_robot.options().wheel_base_m);
  odometry.linear_mps = m_robot.linear_mps();
  odometry.angular_radps = m_robot.angular_radps();
  odometry.moving = m_robot.moving();
  odometry.motors_enabled = m_robot.motorsEnabled();
  p2os::StandardSip sip = sim::makeSip(odometry, m_battery_dv, sim::PioneerEmulatorOptions{}.position_bits);
  sip.stall_bumpers = m_stall_bumpers;
  ++m_sips_sent;
  if (m_port.writeFrame(bytesOf(p2os::encodeSip(sip)))) ++m_sips_intact;
}

}  // namespace slamr::devices::testing
