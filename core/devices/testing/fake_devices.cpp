#include "core/devices/testing/fake_devices.h"

#include <cmath>
#include <numbers>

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
FakeUrg::FakeUrg(PtyPort& port, FakeUrgOptions options, QObject* parent)
    : QObject(parent), m_port(port), m_options(std::move(options)), m_parser(m_options.params) {
  connect(&m_port, &PtyPort::received, this, &FakeUrg::onBytes);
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
FakePioneer::FakePioneer(PtyPort& port, FakePioneerOptions options, QObject* parent)
    : QObject(parent), m_port(port), m_options(std::move(options)) {
  connect(&m_port, &PtyPort::received, this, &FakePioneer::onBytes);
  connect(&m_timer, &QTimer::timeout, this, &FakePioneer::onSipTimer);
  m_timer.start(m_options.sip_period_ms);
  m_pose = m_options.start;
  powerUp();
}

void FakePioneer::powerUp() {
  m_decoder.reset();
  m_state = State::WaitSync0;
  m_v_mps = m_w_radps = 0.0;
  m_motors_enabled = false;
  m_since_packet.start();
}

void FakePioneer::send(const p2os::Bytes& packet) { m_port.writeFrame(bytesOf(packet)); }

void FakePioneer::onBytes(const QByteArray& bytes) {
  const auto payloads = m_decoder.feed(std::span<const std::uint8_t>(
      reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size())));
  for (const auto& payload : payloads) {
    if (auto command = p2os::decodeClientCommand(payload)) onCommand(*command);
  }
}

void FakePioneer::onCommand(const p2os::ClientCommand& c) {
  namespace cmd = p2os::command;
  m_since_packet.restart();
  m_watchdog_tripped = false;
  switch (m_state) {
    case State::WaitSync0:
      if (c.number == cmd::kSync0) send(p2os::encodeSyncEcho(0)), m_state = State::WaitSync1;
      return;
    case State::WaitSync1:
      if (c.number == cmd::kSync1) send(p2os::encodeSyncEcho(1)), m_state = State::WaitSync2;
      else m_state = State::WaitSync0;
      return;
    case State::WaitSync2:
      if (c.number == cmd::kSync2) send(p2os::encodeSync2Echo(m_options.identity)), m_state = State::Ready;
      else m_state = State::WaitSync0;
      return;
    case State::Ready:
      if (c.number == cmd::kOpen) m_state = State::Open;
      return;
    case State::Open: break;
  }
  switch (c.number) {
    case cmd::kPulse: ++m_pulses; return;
    case cmd::kClose: ++m_closes; powerUp(); return;
    case cmd::kEnable: m_motors_enabled = c.int_arg != 0; return;
    case cmd::kVel: m_v_mps = c.int_arg * 1e-3; return;
    case cmd::kRVel: m_w_radps = c.int_arg * std::numbers::pi / 180.0; return;
    case cmd::kEStop: ++m_estops; m_v_mps = m_w_radps = 0.0; return;
    case cmd::kConfig:
      if (m_options.offer_config) {
        p2os::ConfigPacket config = m_options.config;
        config.subtype = m_options.identity.subclass;
        send(p2os::encodeConfig(config));
      }
      return;
    default: return;
  }
}

void FakePioneer::onSipTimer() {
  if (m_state != State::Open || !m_port.plugged()) return;
  if (m_since_packet.elapsed() > m_options.watchdog_ms) {
    m_v_mps = m_w_radps = 0.0;
    m_watchdog_tripped = true;
  }
  const double dt = m_options.sip_period_ms * 1e-3;
  const double v = m_motors_enabled ? m_v_mps : 0.0, w = m_motors_enabled ? m_w_radps : 0.0;
  m_pose = m_pose * Pose2D{v * dt, 0.0, w * dt};
  p2os::StandardSip sip;
  sip.moving = v != 0.0 || w != 0.0;
  sip.x_raw = static_cast<std::uint16_t>(std::lround(m_pose.x_m * 1000.0) & 0x7FFF);
  sip.y_raw = static_cast<std::uint16_t>(std::lround(m_pose.y_m * 1000.0) & 0x7FFF);
  sip.th_raw = p2os::headingFromRad(m_pose.heading_rad);
  sip.left_vel_mm_s = static_cast<std::int16_t>(std::lround((v - w * 0.2) * 1000.0));
  sip.right_vel_mm_s = static_cast<std::int16_t>(std::lround((v + w * 0.2) * 1000.0));
  sip.rot_vel_ddeg_s = static_cast<std::int16_t>(std::lround(w * 1800.0 / std::numbers::pi));
  sip.flags = m_motors_enabled ? 1 : 0;
  sip.battery_dv = m_battery_dv;
  sip.stall_bumpers = m_stall_bumpers;
  ++m_sips_sent;
  if (m_port.writeFrame(bytesOf(p2os::encodeSip(sip)))) ++m_sips_intact;
}

}  // namespace slamr::devices::testing
