#pragma once
// Pioneer 3-AT / 3-DX (ARCOS / P2OS) over a serial port: SYNC0-2 handshake (robot name, class and
// subclass), OPEN, CONFIG when the robot offers it, ENABLE, then standard SIPs become OdometryReadings
// in SI units. A PULSE keeps the robot's watchdog quiet when no command was sent for `pulse_period_s`.
// Velocity commands are clamped to the model's limits. Odometry is continuous across reconnects: every
// OPEN restarts the robot's odometry at zero (ARCOS), so a new session is placed where the last one ended.
#include <optional>

#include "core/devices/device_driver.h"
#include "core/devices/protocol/p2os.h"
#include "core/devices/protocol/p2os_config.h"
#include "core/devices/protocol/p2os_health.h"
#include "core/types/measurements.h"

namespace slamr::devices {

struct PioneerLimits {
  double max_linear_mps = 1.2;   // P3-AT
  double max_angular_radps = 300.0 * 3.14159265358979323846 / 180.0;
};

// From the SYNC2 subclass: "p3dx*" gives 2.2 m/s and 500 °/s, anything else the P3-AT's 1.2 m/s, 300 °/s.
PioneerLimits limitsForSubclass(std::string_view subclass);
// The robot's own configured maxima (CONFIG's TRANSVELMAX mm/s, ROTVELMAX deg/s) cap the subclass' limits: the
// firmware would cap a command there anyway, and a controller (teleop, navigation) must plan within them. A zero
// field (not configured) leaves that limit as it was.
PioneerLimits limitsWithConfig(PioneerLimits limits, const p2os::ConfigPacket& config);

struct PioneerOptions {
  LinkOptions link = {QString(), 9600, 0.5, 2.0};
  double pulse_period_s = 0.5;   // device seconds; below the robot's 2 s watchdog
  double reply_timeout_s = 1.0;  // wall seconds per handshake step (ARIA waits 1 s)
  int reply_attempts = 4;
  double config_wait_s = 0.5;    // wall seconds to wait for a CONFIG packet after OPEN
  double wheel_base_m = 0.40;    // for the turn rate when the SIP carries no ROTVEL
  int position_bits = 15;        // XPOS/YPOS wrap (old firmware: 15 bits, as ARIA masks)
};

class PioneerDriver final : public DeviceDriver {
  Q_OBJECT

 public:
  explicit PioneerDriver(PioneerOptions options, QObject* parent = nullptr);

  const p2os::RobotIdentity& identity() const { return m_identity; }
  const std::optional<p2os::ConfigPacket>& config() const { return m_config; }
  PioneerLimits limits() const { return m_limits; }
  // Battery and stall flags from the last SIP (all clear before the first).
  const p2os::BaseHealth& health() const { return m_health; }
  // The last velocity sent (after clamping).
  double commandedLinear_mps() const { return m_cmd_linear_mps; }
  double commandedAngular_radps() const { return m_cmd_angular_radps; }
  // While paused the driver sends nothing, not even PULSE (tests use it to let the watchdog trip).
  void setKeepAlivePaused(bool paused) { m_keepalive_paused = paused; }

 public slots:
  void setVelocity(double linear_mps, double angular_radps);
  void stop();  // both velocities to zero
  void emergencyStop();  // E_STOP: stops at once, without the deceleration ramp

 signals:
  void odometryReceived(const slamr::OdometryReading& reading);
  void identified(const slamr::p2os::RobotIdentity& identity);
  // The battery voltage or a stall flag changed (at most once a SIP).
  void healthChanged(const slamr::p2os::BaseHealth& health);

 protected:
  void onOpened() override;
  void onBytes(const QByteArray& bytes) override;
  void onClosing() override;
  void onClosed() override;
  protocol::CodecCounters codecCounters() const override { return m_decoder.counters(); }
  std::optional<DeviceTimeStats> timeStats() const override { return m_time.filter().stats(); }

 private:
  enum class Step { Idle, Sync0, Sync1, Sync2, Config, Open };

  void send(Step step);
  void resend();
  void onPacket(const p2os::Bytes& payload);
  void onHandshakePacket(p2os::RobotPacketType type, const p2os::Bytes& payload);
  void finishHandshake();
  void onSip(const p2os::Bytes& payload);
  void sendCommand(const p2os::Bytes& packet);
  void onPulseTimer();
  void updateHealth(const p2os::BaseHealth& health);

  PioneerOptions m_options;
  p2os::PacketDecoder m_decoder;
  p2os::RobotIdentity m_identity;
  std::optional<p2os::ConfigPacket> m_config;
  p2os::BaseHealth m_health;
  PioneerLimits m_limits;
  p2os::PositionUnwrapper m_x;
  p2os::PositionUnwrapper m_y;
  std::int64_t m_x_offset_mm = 0;
  std::int64_t m_y_offset_mm = 0;
  bool m_have_sip = false;
  CycleClock m_time;
  std::uint64_t m_damaged_at_last_sip = 0;  // the decoder's damage counters at the previous SIP  // SIPs come one per
                                            // SIP cycle of the robot's clock (device_time_filter.h)
  Pose2D m_session_frame;                 // this session's odometry origin in the continuous frame
  std::optional<Pose2D> m_last_pose;      // the last reading emitted, continuous frame
  Step m_step = Step::Idle;
  int m_attempts = 0;
  QTimer* m_reply_timer;
  QTimer* m_pulse_timer;
  double m_last_sent_s = 0.0;
  bool m_keepalive_paused = false;
  double m_cmd_linear_mps = 0.0;
  double m_cmd_angular_radps = 0.0;
};

}  // namespace slamr::devices
