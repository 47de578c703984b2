#pragma once
// Hokuyo URG (SCIP 2.0) over a serial port: LF + QT to stop whatever was running (and detect SCIP 1.1,
// then SCIP2.0), VV / PP / II for identity and parameters, BM laser on, MD streaming; every streamed
// scan becomes a slamr::LaserScan stamped with its host arrival time and the sensor's own clock.
#include <optional>

#include "core/devices/device_driver.h"
#include "core/devices/protocol/scip2_host.h"
#include "core/devices/timestamp_unwrapper.h"
#include "core/types/measurements.h"

namespace slamr::devices {

struct HokuyoOptions {
  LinkOptions link;
  double reply_timeout_s = 0.5;  // wall seconds per handshake reply before the command is sent again
  int reply_attempts = 4;        // then the link is failed and reopened
  int cluster = 1;               // MD cluster count (steps merged into one value)
  Pose2D laser_offset;           // the mount in the robot frame, copied into each scan
};

// Converts one streamed scan with the sensor's parameters. Ranges < 20 mm (error codes) become NaN,
// DMAX is the scan's range_max. Public for tests.
LaserScan toLaserScan(const scip2::Scan& scan, const scip2::SensorParameters& params, double time_s,
                      double sensor_time_s, const Pose2D& laser_offset);

class HokuyoDriver final : public DeviceDriver {
  Q_OBJECT

 public:
  explicit HokuyoDriver(HokuyoOptions options, QObject* parent = nullptr);

  // Valid once streaming (the PP reply; URG-04LX defaults before).
  const scip2::SensorParameters& parameters() const { return m_params; }
  const scip2::VersionInfo& version() const { return m_version; }
  const scip2::StatusInfo& status() const { return m_status; }

 signals:
  void scanReceived(const slamr::LaserScan& scan);
  void parametersRead(const slamr::scip2::SensorParameters& parameters);

 protected:
  void onOpened() override;
  void onBytes(const QByteArray& bytes) override;
  void onClosing() override;
  void onClosed() override;
  std::optional<DeviceTimeStats> timeStats() const override { return m_time.stats(); }
  protocol::CodecCounters codecCounters() const override { return m_parser.counters(); }

 private:
  enum class Step { Idle, StopStream, Scip20, Version, Parameters, Status, LaserOn, StartStream, Streaming };

  void send(Step step);
  void resend();
  void onReply(const scip2::Reply& reply);
  void onHandshakeReply(const scip2::Reply& reply);
  void onScan(const scip2::Reply& reply);
  bool expects(const scip2::Reply& reply) const;
  scip2::ScanRequest streamRequest() const;

  HokuyoOptions m_options;
  scip2::HostParser m_parser;
  scip2::SensorParameters m_params = scip2::urg04lxParameters();
  scip2::VersionInfo m_version;
  scip2::StatusInfo m_status;
  TimestampUnwrapper m_sensor_clock;
  DeviceTimeFilter m_time;  // the sensor's millisecond clock mapped to the host (device_time_filter.h)
  Step m_step = Step::Idle;
  int m_attempts = 0;
  QTimer* m_reply_timer;
};

}  // namespace slamr::devices
