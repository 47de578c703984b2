#include "core/devices/hokuyo_driver.h"

#include <cmath>
#include <numbers>

namespace slamr::devices {

namespace {

QString qs(std::string_view text) { return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size())); }

}  // namespace

LaserScan toLaserScan(const scip2::Scan& scan, const scip2::SensorParameters& params, double time_s,
                      double sensor_time_s, const Pose2D& laser_offset) {
  const int cluster = std::max(1, scan.request.cluster);
  LaserScan out;
  out.time_s = time_s;
  out.sensor_time_s = sensor_time_s;
  // A merged value looks along the middle of the steps it covers.
  out.angle_min_rad = params.stepAngle_rad(scan.request.start_step + (cluster - 1) * 0.5);
  out.angle_increment_rad = cluster * 2.0 * std::numbers::pi / std::max(1, params.ares);
  out.range_min_m = static_cast<float>(params.dmin_mm * 1e-3);
  out.range_max_m = static_cast<float>(params.dmax_mm * 1e-3);
  out.laser_offset = laser_offset;
  out.ranges_m.reserve(scan.ranges_mm.size());
  for (const std::uint32_t mm : scan.ranges_mm) out.ranges_m.push_back(scip2::rangeToMeters(mm));
  return out;
}

HokuyoDriver::HokuyoDriver(HokuyoOptions options, QObject* parent)
    : DeviceDriver(QStringLiteral("laser"), options.link, parent),
      m_options(std::move(options)),
      m_reply_timer(new QTimer(this)) {
  m_reply_timer->setSingleShot(true);
  connect(m_reply_timer, &QTimer::timeout, this, &HokuyoDriver::resend);
}

void HokuyoDriver::onOpened() {
  m_parser.reset();
  m_sensor_clock.reset();
  m_time.reset();  // a power-cycled sensor restarts its clock
  write(std::string_view("\n"));  // ends whatever half line the sensor holds; an empty line is ignored
  send(Step::StopStream);
}

void HokuyoDriver::onClosing() { write(scip2::commandLaserOff()); }

void HokuyoDriver::onClosed() {
  m_reply_timer->stop();
  m_step = Step::Idle;
  m_parser.reset();
}

scip2::ScanRequest HokuyoDriver::streamRequest() const {
  scip2::ScanRequest request;
  request.command = scip2::ScanCommand::MD;
  request.start_step = m_params.amin;
  request.end_step = m_params.amax;
  request.cluster = std::max(1, m_options.cluster);
  request.interval = 0;
  request.count = 0;  // forever
  return request;
}

void HokuyoDriver::send(Step step) {
  if (step != m_step) m_attempts = 0;
  m_step = step;
  ++m_attempts;
  switch (step) {
    case Step::StopStream: write(scip2::commandLaserOff()); break;
    case Step::Scip20: write(scip2::commandScip20()); break;
    case Step::Version: write(scip2::commandVersion()); break;
    case Step::Parameters: write(scip2::commandParameters()); break;
    case Step::Status: write(scip2::commandStatus()); break;
    case Step::LaserOn: write(scip2::commandLaserOn()); break;
    case Step::StartStream: write(scip2::commandScan(streamRequest())); break;
    case Step::Idle:
    case Step::Streaming: return;
  }
  m_reply_timer->start(std::max(1, static_cast<int>(m_options.reply_timeout_s * 1000.0)));
}

void HokuyoDriver::resend() {
  if (m_step == Step::Idle || m_step == Step::Streaming) return;
  if (m_attempts >= m_options.reply_attempts) {
    fail(tr("no valid SCIP 2.0 reply on %1 after %2 attempts").arg(linkOptions().port).arg(m_attempts));
    return;
  }
  // A sensor still streaming from an earlier client answers with scans first: stop it again.
  if (m_step != Step::StopStream && m_attempts == 2) write(scip2::commandLaserOff());
  send(m_step);
}

void HokuyoDriver::onBytes(const QByteArray& bytes) {
  const auto replies = m_parser.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  for (const auto& reply : replies) {
    if (!isOpen()) return;  // a reply failed the link
    onReply(reply);
  }
}

bool HokuyoDriver::expects(const scip2::Reply& reply) const {
  const std::string_view command = reply.command();
  switch (m_step) {
    case Step::StopStream: return command == "QT";
    case Step::Scip20: return command == "SCIP2.0";
    case Step::Version: return command == "VV";
    case Step::Parameters: return command == "PP";
    case Step::Status: return command == "II";
    case Step::LaserOn: return command == "BM";
    case Step::StartStream: return command == "MD" && reply.status == "00";
    case Step::Idle:
    case Step::Streaming: return false;
  }
  return false;
}

void HokuyoDriver::onReply(const scip2::Reply& reply) {
  if (m_step == Step::Streaming || m_step == Step::StartStream) {
    if (reply.command() == "MD" && reply.status == "99") {
      if (m_step == Step::StartStream) {  // the acknowledgement was lost: the scans say it worked
        m_reply_timer->stop();
        m_step = Step::Streaming;
        setState(DeviceState::Streaming);
      }
      onScan(reply);
      return;
    }
    if (m_step == Step::Streaming && reply.command() == "MD") {
      fail(tr("MD stream ended with status %1").arg(qs(reply.status)));
      return;
    }
  }
  if (!expects(reply)) return;  // a leftover of an earlier stream or a repeated command
  m_reply_timer->stop();
  kickWatchdog();
  onHandshakeReply(reply);
}

void HokuyoDriver::onHandshakeReply(const scip2::Reply& reply) {
  switch (m_step) {
    case Step::StopStream:
      if (reply.isScip11()) return send(Step::Scip20);  // one-character status: SCIP 1.1 firmware
      return send(Step::Version);
    case Step::Scip20:
      return send(Step::Version);  // "0" switched, "0E" already in 2.0
    case Step::Version:
      if (auto v = scip2::parseVersion(reply)) m_version = *v;
      else emit logMessage(tr("laser: VV: %1").arg(qs(v.error().message)));
      return send(Step::Parameters);
    case Step::Parameters: {
      auto params = scip2::parseParameters(reply);
      if (!params) {
        emit logMessage(tr("laser: PP: %1").arg(qs(params.error().message)));
        return;  // the reply timer asks again
      }
      m_params = *params;
      emit parametersRead(m_params);
      return send(Step::Status);
    }
    case Step::Status:
      if (auto s = scip2::parseStatusInfo(reply)) {
        m_status = *s;
        if (!m_status.healthy()) emit logMessage(tr("laser reports: %1").arg(qs(m_status.sensor_state)));
      }
      return send(Step::LaserOn);
    case Step::LaserOn:
      if (reply.status == "00" || reply.status == "02") return send(Step::StartStream);
      return fail(tr("laser did not switch on (BM status %1)").arg(qs(reply.status)));
    case Step::StartStream:
      m_step = Step::Streaming;
      setState(DeviceState::Streaming);
      return;
    case Step::Idle:
    case Step::Streaming: return;
  }
}

void HokuyoDriver::onScan(const scip2::Reply& reply) {
  auto scan = scip2::parseScan(reply);
  if (!scan) {
    countBadFrame();
    emit logMessage(tr("laser: %1").arg(qs(scan.error().message)));
    return;
  }
  const double sensor_s = static_cast<double>(m_sensor_clock.update(scan->timestamp_ms)) * 1e-3;
  countMeasurement();
  kickWatchdog();
  // Stamped by the sensor's own clock: the arrival time carries the port's and the machine's jitter.
  emit scanReceived(toLaserScan(*scan, m_params, m_time.update(sensor_s, now_s()), sensor_s, m_options.laser_offset));
}

}  // namespace slamr::devices
