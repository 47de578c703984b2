#include "app/workstation/device_detection.h"

#include "widgets/device_detection_panel.h"

#include <algorithm>

namespace slamr {
namespace {

QString qs(const std::string& text) { return QString::fromStdString(text); }

DetectedKind kindOf(probe::DeviceKind kind) {
  switch (kind) {
    case probe::DeviceKind::Laser: return DetectedKind::Laser;
    case probe::DeviceKind::Base: return DetectedKind::Base;
    case probe::DeviceKind::Rfid: return DetectedKind::Rfid;
  }
  return DetectedKind::Unrecognised;
}

QString roleName(DeviceRole role) {
  switch (role) {
    case DeviceRole::Laser: return DeviceDetection::tr("the laser");
    case DeviceRole::Rfid: return DeviceDetection::tr("the RFID reader");
    case DeviceRole::Base: return DeviceDetection::tr("the base");
  }
  return {};
}

}  // namespace

DetectedPort detectedPort(const devices::PortReport& report) {
  DetectedPort port;
  port.port = report.port;
  port.bytes_heard = report.bytes_heard;
  if (!report.opened) {
    port.kind = DetectedKind::Unavailable;
    port.detail = report.error;
    return port;
  }
  if (const auto& id = report.identification) {
    port.kind = kindOf(id->kind);
    port.model = qs(id->model);
    port.serial = qs(id->serial);
    port.detail = qs(id->name);
    port.baud_rate = id->baud_rate;
    return port;
  }
  port.kind = report.verdict == probe::Verdict::Silent ? DetectedKind::Silent : DetectedKind::Unrecognised;
  return port;
}

std::optional<DeviceRole> detectedRole(DetectedKind kind) {
  switch (kind) {
    case DetectedKind::Laser: return DeviceRole::Laser;
    case DetectedKind::Base: return DeviceRole::Base;
    case DetectedKind::Rfid: return DeviceRole::Rfid;
    default: return std::nullopt;
  }
}

DeviceDetection::DeviceDetection(DeviceController& devices, LogSink log, probe::ProbeOptions options, QObject* parent)
    : QObject(parent), m_devices(devices), m_log(std::move(log)), m_detector(std::move(options)) {
  qRegisterMetaType<QList<slamr::DetectedPort>>("QList<slamr::DetectedPort>");
  connect(&m_detector, &devices::PortDetector::finished, this, &DeviceDetection::onReports);
}

void DeviceDetection::attach(DeviceDetectionPanel& panel) {
  m_panel = &panel;
  connect(&panel, &DeviceDetectionPanel::detectRequested, this, qOverload<>(&DeviceDetection::detect));
  connect(this, &DeviceDetection::started, &panel, &DeviceDetectionPanel::setProbing);
  connect(this, &DeviceDetection::finished, &panel, &DeviceDetectionPanel::setResults);
}

QStringList DeviceDetection::candidatePorts() const {
  QStringList ports = devices::systemSerialPorts();
  ports += m_devices.simulatorPorts();
  ports.removeDuplicates();
  return ports;
}

void DeviceDetection::detect() { detect(candidatePorts()); }

void DeviceDetection::detect(const QStringList& ports) {
  if (m_detector.isRunning()) return;
  m_in_use.clear();
  QStringList to_probe;
  for (const QString& port : ports) {
    std::optional<DeviceRole> user;
    for (DeviceRole role : {DeviceRole::Laser, DeviceRole::Rfid, DeviceRole::Base})
      if (m_devices.isConnected(role) && m_devices.status(role).port == port) user = role;
    if (user) m_in_use.append(DetectedPort{port, DetectedKind::InUse, {}, {}, roleName(*user), 0, 0});
    else to_probe.append(port);
  }
  logTo(m_log, LogLevel::Info, tr("Detect devices: probing %n port(s)", nullptr, to_probe.size()).toStdString());
  emit started(static_cast<int>(to_probe.size()));
  m_detector.detect(to_probe);
}

void DeviceDetection::onReports(const QList<devices::PortReport>& reports) {
  QList<DetectedPort> ports = m_in_use;
  for (const devices::PortReport& report : reports) ports.append(detectedPort(report));
  const bool reader_known = std::any_of(ports.begin(), ports.end(), [this](const DetectedPort& p) {
    return p.kind == DetectedKind::Rfid ||
           (p.kind == DetectedKind::InUse && p.port == m_devices.status(DeviceRole::Rfid).port);
  });
  for (DetectedPort& port : ports) port.maybe_reader = !reader_known;
  for (const DetectedPort& port : ports)
    logTo(m_log, LogLevel::Info, tr("Detect devices: %1").arg(DeviceDetectionPanel::describe(port)).toStdString());
  fillPanels(ports);
  emit finished(ports);
}

// Each found device's port goes into its panel; a lone silent port is the reader's best guess.
void DeviceDetection::fillPanels(const QList<DetectedPort>& ports) {
  bool rfid_found = false;
  QStringList silent;
  for (const DetectedPort& port : ports) {
    if (port.kind == DetectedKind::Silent) silent << port.port;
    const auto role = detectedRole(port.kind);
    if (!role) continue;
    rfid_found |= *role == DeviceRole::Rfid;
    m_devices.suggestPort(*role, port.port, port.baud_rate);
  }
  if (!rfid_found && silent.size() == 1) m_devices.suggestPort(DeviceRole::Rfid, silent.front(), 0);
}

}  // namespace slamr
