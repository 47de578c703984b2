#pragma once
// Devices panel ▸ Detect devices: probes the system's serial ports (and the simulator's ptys while it runs)
// on the PortDetector's threads, lists what answered and fills each device's port into its panel. Ports one
// of our devices is connected to are listed as in use, not probed (the driver holds them).
#include <QList>
#include <QObject>
#include <QPointer>
#include <QStringList>

#include <optional>

#include "app/workstation/device_controller.h"
#include "core/common/log_sink.h"
#include "core/devices/port_detector.h"
#include "widgets/detected_port.h"

namespace slamr {

class DeviceDetectionPanel;

// What the panel lists for a probe's report.
DetectedPort detectedPort(const devices::PortReport& report);
// The device a detection is for; none for a port that said nothing useful.
std::optional<DeviceRole> detectedRole(DetectedKind kind);

class DeviceDetection : public QObject {
  Q_OBJECT

 public:
  DeviceDetection(DeviceController& devices, LogSink log, probe::ProbeOptions options = {}, QObject* parent = nullptr);

  void attach(DeviceDetectionPanel& panel);
  // The system's serial ports, plus the simulator's while it runs.
  QStringList candidatePorts() const;
  bool isRunning() const { return m_detector.isRunning(); }

 public slots:
  void detect();
  void detect(const QStringList& ports);

 signals:
  void started(int port_count);
  void finished(const QList<slamr::DetectedPort>& ports);

 private:
  void onReports(const QList<devices::PortReport>& reports);
  void fillPanels(const QList<DetectedPort>& ports);

  DeviceController& m_devices;
  LogSink m_log;
  devices::PortDetector m_detector;
  QList<DetectedPort> m_in_use;  // this run's ports held by our own drivers, listed first
  QPointer<DeviceDetectionPanel> m_panel;
};

}  // namespace slamr
