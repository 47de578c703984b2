#include "core/devices/device_driver.h"

#include <algorithm>
#include <cmath>

namespace slamr::devices {

namespace {

int msFromSeconds(double s) { return std::clamp(static_cast<int>(std::lround(s * 1000.0)), 1, 3'600'000); }

// Errors a pseudo-terminal (or a USB adapter without modem lines) reports for DTR/RTS, flow control or
// baud ioctls: the link still works, so they are only logged.
bool isHarmless(QSerialPort::SerialPortError error) {
  return error == QSerialPort::UnsupportedOperationError || error == QSerialPort::TimeoutError ||
         error == QSerialPort::UnknownError || error == QSerialPort::NoError;
}

}  // namespace

DeviceDriver::DeviceDriver(QString device_name, LinkOptions link, QObject* parent)
    : QObject(parent),
      m_device_name(std::move(device_name)),
      m_link(std::move(link)),
      m_port(new QSerialPort(this)),
      m_retry_timer(new QTimer(this)),
      m_silence_timer(new QTimer(this)),
      m_stats_timer(new QTimer(this)) {
  m_retry_timer->setSingleShot(true);
  m_silence_timer->setSingleShot(true);
  m_stats_timer->setInterval(1000);
  connect(m_retry_timer, &QTimer::timeout, this, &DeviceDriver::tryOpen);
  connect(m_silence_timer, &QTimer::timeout, this, &DeviceDriver::onSilence);
  connect(m_stats_timer, &QTimer::timeout, this, &DeviceDriver::updateRate);
  connect(m_port, &QSerialPort::readyRead, this, &DeviceDriver::onReadyRead);
  connect(m_port, &QSerialPort::errorOccurred, this, &DeviceDriver::onPortError);
}

DeviceDriver::~DeviceDriver() = default;

DeviceStatistics DeviceDriver::statistics() const {
  const protocol::CodecCounters c = codecCounters();
  DeviceStatistics s;
  s.frames_good = c.good;
  s.frames_bad = c.bad_checksum + c.malformed + c.overflows + m_extra_bad;
  s.skipped_bytes = c.skipped_bytes;
  s.measurements = m_measurements;
  s.reconnects = m_reconnects;
  s.rate_hz = m_rate_hz;
  if (const auto time = timeStats()) {
    s.has_device_clock = true;
    s.clock_offset_s = time->offset_s;
    s.jitter_rms_s = time->jitter_rms_s;
    s.jitter_max_s = time->jitter_max_s;
  }
  return s;
}

void DeviceDriver::connectDevice() {
  if (m_running) return;
  m_running = true;
  m_rate_last_s = now_s();
  m_rate_last_count = m_measurements;
  m_stats_timer->start();
  tryOpen();
}

void DeviceDriver::disconnectDevice() {
  m_running = false;
  m_retry_timer->stop();
  m_stats_timer->stop();
  if (m_port->isOpen()) {
    onClosing();
    m_port->flush();
    m_port->waitForBytesWritten(200);  // the device thread only: the goodbye must leave before close
  }
  closePort();
  setState(DeviceState::Disconnected);
  emit statisticsUpdated(statistics());
}

void DeviceDriver::tryOpen() {
  if (!m_running || m_port->isOpen()) return;
  setState(m_state == DeviceState::Error ? DeviceState::Error : DeviceState::Connecting);
  m_port->setPortName(m_link.port);
  m_port->setBaudRate(m_link.baud_rate);
  m_port->setDataBits(QSerialPort::Data8);
  m_port->setParity(QSerialPort::NoParity);
  m_port->setStopBits(QSerialPort::OneStop);
  m_port->setFlowControl(QSerialPort::NoFlowControl);
  if (!m_port->open(QIODevice::ReadWrite)) {
    const QString reason = tr("cannot open %1: %2").arg(m_link.port, m_port->errorString());
    if (m_error != reason) {
      m_error = reason;
      emit errorOccurred(QStringLiteral("%1: %2").arg(m_device_name, reason));
    }
    setState(DeviceState::Error);
    m_retry_timer->start(msFromSeconds(m_link.retry_period_s));
    return;
  }
  m_port->clear();  // stale input from before we opened belongs to nobody
  if (m_ever_opened) ++m_reconnects;
  m_ever_opened = true;
  emit logMessage(tr("%1: opened %2").arg(m_device_name, m_link.port));
  setState(DeviceState::Connecting);
  kickWatchdog();
  onOpened();
}

void DeviceDriver::closePort() {
  m_silence_timer->stop();
  if (m_port->isOpen()) m_port->close();
  m_port->clearError();
  onClosed();
}

void DeviceDriver::fail(const QString& reason) {
  m_error = reason;
  emit errorOccurred(QStringLiteral("%1: %2").arg(m_device_name, reason));
  closePort();
  setState(DeviceState::Error);
  if (m_running) m_retry_timer->start(msFromSeconds(m_link.retry_period_s));
}

void DeviceDriver::onSilence() { fail(tr("no data from %1 for %2 s").arg(m_link.port).arg(m_link.silence_timeout_s)); }

void DeviceDriver::kickWatchdog() {
  if (m_port->isOpen() && m_link.silence_timeout_s > 0.0)
    m_silence_timer->start(msFromSeconds(m_link.silence_timeout_s));
}

void DeviceDriver::setState(DeviceState state) {
  if (state == m_state) return;
  m_state = state;
  if (state == DeviceState::Streaming) m_error.clear();
  emit stateChanged(state);
}

void DeviceDriver::write(const QByteArray& bytes) {
  if (m_port->isOpen()) m_port->write(bytes);
}

int DeviceDriver::wallMs(double host_s) const { return msFromSeconds(m_clock.wallSeconds(host_s)); }

void DeviceDriver::onReadyRead() {
  const QByteArray bytes = m_port->readAll();
  if (!bytes.isEmpty()) onBytes(bytes);
}

void DeviceDriver::onPortError(QSerialPort::SerialPortError error) {
  if (isHarmless(error) || !m_port->isOpen()) return;
  if (error == QSerialPort::ResourceError || error == QSerialPort::ReadError ||
      error == QSerialPort::WriteError || error == QSerialPort::NotOpenError) {
    const QString reason = tr("link lost on %1: %2").arg(m_link.port, m_port->errorString());
    // Not from inside QSerialPort's own notification: close once it has returned.
    QTimer::singleShot(0, this, [this, reason] {
      if (m_port->isOpen()) fail(reason);
    });
    return;
  }
  emit logMessage(tr("%1: %2 (ignored)").arg(m_device_name, m_port->errorString()));
}

void DeviceDriver::updateRate() {
  const double t = now_s();
  const double dt = t - m_rate_last_s;
  if (dt > 0.0) {
    const double instant = static_cast<double>(m_measurements - m_rate_last_count) / dt;
    m_rate_hz = m_rate_hz == 0.0 ? instant : 0.5 * m_rate_hz + 0.5 * instant;
  }
  m_rate_last_s = t;
  m_rate_last_count = m_measurements;
  emit statisticsUpdated(statistics());
}

}  // namespace slamr::devices
