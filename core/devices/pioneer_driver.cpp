#include "core/devices/pioneer_driver.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace slamr::devices {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

QString qs(const std::string& text) { return QString::fromStdString(text); }

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

PioneerLimits limitsWithConfig(PioneerLimits limits, const p2os::ConfigPacket& config) {
  if (config.trans_vel_max > 0) limits.max_linear_mps = std::min(limits.max_linear_mps, config.trans_vel_max * 1e-3);
  if (config.rot_vel_max > 0)
    limits.max_angular_radps = std::min(limits.max_angular_radps, config.rot_vel_max / kRadToDeg);
  return limits;
}

PioneerLimits limitsForSubclass(std::string_view subclass) {
  PioneerLimits limits;  // P3-AT
  if (lower(subclass).starts_with("p3dx")) {
    limits.max_linear_mps = 2.2;
    limits.max_angular_radps = 500.0 / kRadToDeg;
  }
  return limits;
}

PioneerDriver::PioneerDriver(PioneerOptions options, QObject* parent)
    : DeviceDriver(QStringLiteral("base"), options.link, parent),
      m_options(std::move(options)),
      m_x(m_options.position_bits),
      m_y(m_options.position_bits),
      m_reply_timer(new QTimer(this)),
      m_pulse_timer(new QTimer(this)) {
  m_reply_timer->setSingleShot(true);
  connect(m_reply_timer, &QTimer::timeout, this, &PioneerDriver::resend);
  connect(m_pulse_timer, &QTimer::timeout, this, &PioneerDriver::onPulseTimer);
}

void PioneerDriver::onOpened() {
  m_decoder.reset();
  m_have_sip = false;
  m_time.reset();
  m_x.reset();  // a new session: its odometry starts again (at zero after OPEN)
  m_y.reset();
  m_config.reset();
  send(Step::Sync0);
}

void PioneerDriver::onClosing() {
  sendCommand(p2os::encodeCommand(p2os::command::kVel, 0));
  sendCommand(p2os::encodeCommand(p2os::command::kRVel, 0));
  sendCommand(p2os::encodeCommand(p2os::command::kEnable, 0));
  sendCommand(p2os::encodeCommand(p2os::command::kClose));
}

void PioneerDriver::onClosed() {
  m_cmd_linear_mps = m_cmd_angular_radps = 0.0;  // never resume an old command after a reconnect
  m_reply_timer->stop();
  m_pulse_timer->stop();
  m_step = Step::Idle;
  m_decoder.reset();
}

void PioneerDriver::sendCommand(const p2os::Bytes& packet) {
  write(std::span<const std::uint8_t>(packet));
  m_last_sent_s = now_s();
}

void PioneerDriver::send(Step step) {
  if (step != m_step) m_attempts = 0;
  m_step = step;
  ++m_attempts;
  int timeout_ms = static_cast<int>(m_options.reply_timeout_s * 1000.0);
  switch (step) {
    case Step::Sync0: sendCommand(p2os::encodeCommand(p2os::command::kSync0)); break;
    case Step::Sync1: sendCommand(p2os::encodeCommand(p2os::command::kSync1)); break;
    case Step::Sync2: sendCommand(p2os::encodeCommand(p2os::command::kSync2)); break;
    case Step::Config:
      sendCommand(p2os::encodeCommand(p2os::command::kOpen));
      sendCommand(p2os::encodeCommand(p2os::command::kConfig, 1));
      timeout_ms = static_cast<int>(m_options.config_wait_s * 1000.0);
      break;
    case Step::Idle:
    case Step::Open: return;
  }
  m_reply_timer->start(std::max(1, timeout_ms));
}

void PioneerDriver::resend() {
  if (m_step == Step::Config) return finishHandshake();  // no CONFIG offered: go on without it
  if (m_step == Step::Idle || m_step == Step::Open) return;
  if (m_attempts >= m_options.reply_attempts) {
    return fail(tr("no SYNC echo on %1 after %2 attempts").arg(linkOptions().port).arg(m_attempts));
  }
  // Any lost echo restarts the handshake from SYNC0, as ARIA does.
  const int attempts = m_attempts;
  send(Step::Sync0);
  m_attempts = attempts + 1;
}

void PioneerDriver::finishHandshake() {
  m_reply_timer->stop();
  m_step = Step::Open;
  sendCommand(p2os::encodeCommand(p2os::command::kEnable, 1));
  m_pulse_timer->start(wallMs(m_options.pulse_period_s * 0.5));
  // A command given during the handshake (or before a reconnect) applies now.
  if (m_cmd_linear_mps != 0.0 || m_cmd_angular_radps != 0.0) setVelocity(m_cmd_linear_mps, m_cmd_angular_radps);
  if (m_have_sip) setState(DeviceState::Streaming);
  emit logMessage(tr("base: connected to %1 (%2 %3)")
                      .arg(qs(m_identity.name), qs(m_identity.robot_class), qs(m_identity.subclass)));
}

void PioneerDriver::onBytes(const QByteArray& bytes) {
  const auto packets = m_decoder.feed(std::span<const std::uint8_t>(
      reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size())));
  for (const auto& payload : packets) {
    if (!isOpen()) return;
    onPacket(payload);
  }
}

void PioneerDriver::onPacket(const p2os::Bytes& payload) {
  const auto type = p2os::classifyRobotPacket(payload);
  if (type == p2os::RobotPacketType::Reset) return fail(tr("the robot controller was reset"));
  if (m_step == Step::Open || m_step == Step::Config) {
    if (type == p2os::RobotPacketType::StandardSip) return onSip(payload);
    if (type == p2os::RobotPacketType::Config && m_step == Step::Config) {
      if (auto config = p2os::decodeConfig(payload)) {
        m_config = *config;
        m_limits = limitsWithConfig(m_limits, *config);
        emit logMessage(tr("base: the robot's speed limits %1 m/s, %2 deg/s")
                            .arg(m_limits.max_linear_mps, 0, 'f', 2)
                            .arg(m_limits.max_angular_radps * kRadToDeg, 0, 'f', 0));
      } else emit logMessage(tr("base: CONFIG: %1").arg(qs(config.error().message)));
      return finishHandshake();
    }
    return;
  }
  onHandshakePacket(type, payload);
}

void PioneerDriver::onHandshakePacket(p2os::RobotPacketType type, const p2os::Bytes& payload) {
  using T = p2os::RobotPacketType;
  if (type == T::StandardSip) {
    // Still open from an earlier client: close it and start the handshake again.
    sendCommand(p2os::encodeCommand(p2os::command::kClose));
    m_step = Step::Sync0;
    m_reply_timer->start(200);
    return;
  }
  const bool echo = (m_step == Step::Sync0 && type == T::Sync0) || (m_step == Step::Sync1 && type == T::Sync1) ||
                    (m_step == Step::Sync2 && type == T::Sync2);
  if (!echo) return;
  kickWatchdog();
  if (m_step == Step::Sync0) return send(Step::Sync1);
  if (m_step == Step::Sync1) return send(Step::Sync2);
  auto identity = p2os::decodeSync2Echo(payload);
  if (!identity) return fail(QStringLiteral("bad SYNC2 echo: %1").arg(qs(identity.error().message)));
  m_identity = *identity;
  m_limits = limitsForSubclass(m_identity.subclass);
  emit identified(m_identity);
  send(Step::Config);
}

void PioneerDriver::onSip(const p2os::Bytes& payload) {
  auto sip = p2os::decodeSip(payload);
  if (!sip) {
    countBadFrame();
    return;
  }
  const std::int64_t half = std::int64_t{1} << (m_options.position_bits - 1);
  const std::int64_t x = m_x.update(sip->x_raw);
  const std::int64_t y = m_y.update(sip->y_raw);
  if (!m_have_sip) {
    // The first reading is read as signed, so a robot just behind its origin is not 32 m ahead.
    m_x_offset_mm = x >= half ? -2 * half : 0;
    m_y_offset_mm = y >= half ? -2 * half : 0;
  }
  const Pose2D session_pose{p2os::mmToM(static_cast<double>(x + m_x_offset_mm)),
                            p2os::mmToM(static_cast<double>(y + m_y_offset_mm)),
                            normalizeAngle(p2os::headingToRad(sip->th_raw))};
  if (!m_have_sip) {
    m_have_sip = true;
    // After a reconnect the robot's odometry restarted; without this the pose would jump back to where the
    // first session began and SLAM would take the jump for motion. The robot is stopped while its client is
    // gone (its watchdog), so continuing from the last reading loses only the coasting in between.
    m_session_frame = m_last_pose ? *m_last_pose * session_pose.inverse() : Pose2D{};
    if (m_last_pose) emit logMessage(tr("base: reconnected, odometry continues from the last reading"));
  }
  if (m_step == Step::Open) setState(DeviceState::Streaming);
  OdometryReading reading;
  // Bytes skipped or refused since the last SIP: a SIP may be lost, so its cycle is read off the arrival.
  const protocol::CodecCounters c = m_decoder.counters();
  const std::uint64_t damaged = c.skipped_bytes + c.bad_checksum + c.malformed + c.overflows;
  reading.time_s = m_time.update(now_s(), damaged != m_damaged_at_last_sip);
  m_damaged_at_last_sip = damaged;
  reading.pose = m_session_frame * session_pose;
  reading.pose.heading_rad = normalizeAngle(reading.pose.heading_rad);
  m_last_pose = reading.pose;
  reading.linear_velocity_mps = p2os::forwardSpeed_mps(*sip);
  reading.angular_velocity_radps =
      sip->rot_vel_ddeg_s != 0 ? sip->rot_vel_ddeg_s * 0.1 / kRadToDeg
                               : p2os::mmToM(sip->right_vel_mm_s - sip->left_vel_mm_s) / m_options.wheel_base_m;
  countMeasurement();
  kickWatchdog();
  emit odometryReceived(reading);
  updateHealth(p2os::baseHealth(*sip));
}

// Only changes go out: the SIP repeats the same voltage and flags ten times a second.
void PioneerDriver::updateHealth(const p2os::BaseHealth& health) {
  if (m_health == health) return;
  m_health = health;
  emit healthChanged(health);
}

void PioneerDriver::setVelocity(double linear_mps, double angular_radps) {
  if (!std::isfinite(linear_mps) || !std::isfinite(angular_radps)) return;
  m_cmd_linear_mps = std::clamp(linear_mps, -m_limits.max_linear_mps, m_limits.max_linear_mps);
  m_cmd_angular_radps = std::clamp(angular_radps, -m_limits.max_angular_radps, m_limits.max_angular_radps);
  if (m_step != Step::Open || m_keepalive_paused) return;
  sendCommand(p2os::encodeCommand(p2os::command::kVel, static_cast<int>(std::lround(m_cmd_linear_mps * 1000.0))));
  sendCommand(p2os::encodeCommand(p2os::command::kRVel, static_cast<int>(std::lround(m_cmd_angular_radps * kRadToDeg))));
}

void PioneerDriver::stop() { setVelocity(0.0, 0.0); }

void PioneerDriver::emergencyStop() {
  m_cmd_linear_mps = 0.0;
  m_cmd_angular_radps = 0.0;
  if (m_step == Step::Open) sendCommand(p2os::encodeCommand(p2os::command::kEStop));
}

void PioneerDriver::onPulseTimer() {
  if (m_step != Step::Open || m_keepalive_paused) return;
  if (now_s() - m_last_sent_s >= m_options.pulse_period_s * 0.5) sendCommand(p2os::encodeCommand(p2os::command::kPulse));
}

}  // namespace slamr::devices
