#pragma once
// Which device is on which serial port: opens each port and runs the Qt-free probe (protocol/port_probe.h)
// on it. Every port is probed at once, each on a QThread of its own, so a silent port costs its few
// seconds in parallel with the others and the caller's thread (the GUI) never waits.
#include <QList>
#include <QObject>
#include <QString>
#include <QStringList>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/devices/protocol/port_probe.h"

class QThread;

namespace slamr::devices {

struct PortReport {
  QString port;
  bool opened = false;
  QString error;  // why it could not be opened or read (busy, missing, no permission)
  probe::Verdict verdict = probe::Verdict::Silent;
  std::optional<probe::Identification> identification;
  std::uint64_t bytes_heard = 0;
};

// Blocking (seconds for a silent port): on a thread of its own only. Stops early when `cancel` is set.
PortReport probePort(const QString& port, const probe::ProbeOptions& options, const std::atomic<bool>& cancel);

// The serial ports the system lists (QSerialPortInfo): /dev/ttyUSB0, /dev/ttyACM0, ...
QStringList systemSerialPorts();

class PortDetector final : public QObject {
  Q_OBJECT

 public:
  explicit PortDetector(probe::ProbeOptions options = {}, QObject* parent = nullptr);
  ~PortDetector() override;  // cancels the probes and joins their threads

  // Probes `ports` (duplicates once); false, and nothing started, while a detection is still running.
  bool detect(const QStringList& ports);
  bool isRunning() const { return m_pending > 0; }

 signals:
  void portProbed(const slamr::devices::PortReport& report);
  // Every port's report, in the order asked.
  void finished(const QList<slamr::devices::PortReport>& reports);

 private:
  void onThreadFinished(std::size_t index);
  void joinThreads();

  probe::ProbeOptions m_options;
  std::shared_ptr<std::atomic<bool>> m_cancel;
  // Each thread writes only its own slot; the slot is read after that thread's finished().
  std::shared_ptr<std::vector<PortReport>> m_reports;
  std::vector<std::unique_ptr<QThread>> m_threads;
  int m_pending = 0;
};

}  // namespace slamr::devices
