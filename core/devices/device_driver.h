#pragma once
// The part every serial driver shares: the QSerialPort, the state machine around it (open → handshake
// → streaming; on failure close, report, retry until the device comes back), statistics and a silence
// watchdog. Subclasses implement the device's handshake and decoding in the hooks. Event driven: lives
// on a device thread, never blocks, never touches widgets.
#include <cstdint>
#include <span>
#include <string_view>

#include <QByteArray>
#include <QObject>
#include <QSerialPort>
#include <QString>
#include <QTimer>

#include <optional>

#include "core/devices/device_clock.h"
#include "core/devices/device_time_filter.h"
#include "core/devices/device_types.h"
#include "core/devices/protocol/codec_counters.h"

namespace slamr::devices {

struct LinkOptions {
  QString port;                 // device path, e.g. /dev/ttyACM0 or a pty
  qint32 baud_rate = 115200;    // ignored by USB CDC-ACM devices and ptys
  double retry_period_s = 0.5;  // wall seconds between reopen attempts after a failure
  double silence_timeout_s = 2.0;  // wall seconds without progress while streaming before a reconnect
};

class DeviceDriver : public QObject {
  Q_OBJECT

 public:
  DeviceDriver(QString device_name, LinkOptions link, QObject* parent = nullptr);
  ~DeviceDriver() override;

  DeviceState state() const { return m_state; }
  QString errorString() const { return m_error; }
  DeviceStatistics statistics() const;
  QString deviceName() const { return m_device_name; }
  const LinkOptions& linkOptions() const { return m_link; }
  void setClock(const DeviceClock& clock) { m_clock = clock; }
  const DeviceClock& clock() const { return m_clock; }

 public slots:
  // Opens the port and keeps it open: failures are reported and retried until disconnectDevice().
  void connectDevice();
  // Says goodbye to the device (subclass hook), closes the port, state Disconnected.
  void disconnectDevice();

 signals:
  void stateChanged(slamr::devices::DeviceState state);
  void errorOccurred(const QString& message);
  void statisticsUpdated(const slamr::devices::DeviceStatistics& statistics);
  void logMessage(const QString& message);

 protected:
  // The port is open: begin the handshake.
  virtual void onOpened() = 0;
  virtual void onBytes(const QByteArray& bytes) = 0;
  // Before a graceful close: send the device's goodbye (QT, CLOSE).
  virtual void onClosing() {}
  // The link went away (failure or stop): drop partial messages and handshake state.
  virtual void onClosed() {}
  // The codec's counters, for the statistics.
  virtual protocol::CodecCounters codecCounters() const = 0;
  // How the device's clock maps to the host's, for a device that has one (none: stamped by arrival).
  virtual std::optional<DeviceTimeStats> timeStats() const { return std::nullopt; }
  // Nothing happened for silence_timeout_s: by default, reconnect.
  virtual void onSilence();

  void write(const QByteArray& bytes);
  void write(std::string_view bytes) { write(QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size()))); }
  void write(std::span<const std::uint8_t> bytes) {
    write(QByteArray(reinterpret_cast<const char*>(bytes.data()), static_cast<qsizetype>(bytes.size())));
  }
  void setState(DeviceState state);
  // A fatal link problem: report it, close the port and retry later.
  void fail(const QString& reason);
  // Progress (a reply, a measurement): restarts the silence watchdog.
  void kickWatchdog();
  void countMeasurement() { ++m_measurements; }
  void countBadFrame() { ++m_extra_bad; }
  double now_s() const { return m_clock.now_s(); }
  bool isOpen() const { return m_port->isOpen(); }
  // Wall milliseconds for `host_s` seconds of device time (timer periods follow the clock's time scale).
  int wallMs(double host_s) const;

 private:
  void tryOpen();
  void closePort();
  void onReadyRead();
  void onPortError(QSerialPort::SerialPortError error);
  void updateRate();

  QString m_device_name;
  LinkOptions m_link;
  DeviceClock m_clock;
  QSerialPort* m_port;  // child of this: moves to the device thread with the driver
  QTimer* m_retry_timer;
  QTimer* m_silence_timer;
  QTimer* m_stats_timer;
  DeviceState m_state = DeviceState::Disconnected;
  QString m_error;
  bool m_running = false;
  bool m_ever_opened = false;
  std::uint64_t m_measurements = 0;
  std::uint64_t m_extra_bad = 0;
  std::uint64_t m_reconnects = 0;
  std::uint64_t m_rate_last_count = 0;
  double m_rate_last_s = 0.0;
  double m_rate_hz = 0.0;
};

}  // namespace slamr::devices
