#include "core/devices/port_detector.h"

#include <QElapsedTimer>
#include <QSerialPort>
#include <QSerialPortInfo>
#include <QThread>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace slamr::devices {
namespace {

constexpr int kPollMs = 100;  // how often a probe looks at the cancel flag while it listens

bool configure(QSerialPort& port) {
  return port.setDataBits(QSerialPort::Data8) && port.setParity(QSerialPort::NoParity) &&
         port.setStopBits(QSerialPort::OneStop) && port.setFlowControl(QSerialPort::NoFlowControl);
}

// Reads for the step's listen time, feeding the probe; false when the port failed (unplugged meanwhile).
bool listen(QSerialPort& port, probe::PortProbe& probe, double listen_s, const std::atomic<bool>& cancel) {
  QElapsedTimer timer;
  timer.start();
  const qint64 listen_ms = std::llround(listen_s * 1000.0);
  for (qint64 left = listen_ms; left > 0 && !cancel; left = listen_ms - timer.elapsed()) {
    if (port.bytesAvailable() == 0 && !port.waitForReadyRead(static_cast<int>(std::min<qint64>(left, kPollMs)))) {
      if (port.error() != QSerialPort::TimeoutError && port.error() != QSerialPort::NoError) return false;
      port.clearError();
      continue;
    }
    const QByteArray bytes = port.readAll();
    if (probe.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())))) break;
  }
  return true;
}

}  // namespace

PortReport probePort(const QString& path, const probe::ProbeOptions& options, const std::atomic<bool>& cancel) {
  PortReport report;
  report.port = path;
  QSerialPort port;
  port.setPortName(path);
  if (!port.open(QIODevice::ReadWrite)) {
    report.error = port.errorString();
    return report;
  }
  report.opened = true;
  configure(port);  // a pty refuses some of it; the bytes still pass
  probe::PortProbe probe(options);
  while (const auto step = probe.nextStep()) {
    if (cancel) break;
    port.setBaudRate(step->baud_rate);  // ignored by USB CDC-ACM and ptys
    if (!step->bytes.empty()) {
      port.write(step->bytes.data(), static_cast<qint64>(step->bytes.size()));
      port.waitForBytesWritten(200);
    }
    if (!listen(port, probe, step->listen_s, cancel)) {
      report.error = port.errorString();
      break;
    }
  }
  port.close();
  report.verdict = probe.verdict();
  report.identification = probe.identification();
  report.bytes_heard = probe.bytesHeard();
  return report;
}

QStringList systemSerialPorts() {
  QStringList ports;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) ports.append(info.systemLocation());
  return ports;
}

PortDetector::PortDetector(probe::ProbeOptions options, QObject* parent)
    : QObject(parent), m_options(std::move(options)) {
  qRegisterMetaType<slamr::devices::PortReport>("slamr::devices::PortReport");
}

PortDetector::~PortDetector() {
  if (m_cancel) *m_cancel = true;
  joinThreads();
}

bool PortDetector::detect(const QStringList& ports) {
  if (isRunning()) return false;
  joinThreads();
  QStringList unique = ports;
  unique.removeDuplicates();
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  m_reports = std::make_shared<std::vector<PortReport>>(static_cast<std::size_t>(unique.size()));
  if (unique.isEmpty()) {
    emit finished({});
    return true;
  }
  m_pending = static_cast<int>(unique.size());
  for (std::size_t i = 0; i < m_reports->size(); ++i) {
    // The thread holds its own references: the detector may be gone before a cancelled probe returns.
    auto* thread = QThread::create(
        [cancel = m_cancel, reports = m_reports, options = m_options, i, port = unique[static_cast<qsizetype>(i)]] {
          (*reports)[i] = probePort(port, options, *cancel);
        });
    thread->setObjectName(QStringLiteral("slamr-probe"));
    connect(
        thread, &QThread::finished, this, [this, i] { onThreadFinished(i); }, Qt::QueuedConnection);
    m_threads.emplace_back(thread);
    thread->start();
  }
  return true;
}

void PortDetector::onThreadFinished(std::size_t index) {
  emit portProbed((*m_reports)[index]);
  if (--m_pending > 0) return;
  emit finished(QList<PortReport>(m_reports->begin(), m_reports->end()));
}

void PortDetector::joinThreads() {
  for (auto& thread : m_threads) thread->wait();  // finished (or cancelled): returns at once or within kPollMs
  m_threads.clear();
}

}  // namespace slamr::devices
