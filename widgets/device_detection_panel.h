#pragma once
// "Detect devices": a button that asks for every serial port to be probed, and the list of what was found
// ("/dev/ttyACM0: URG-04LX (serial H1234)"). It only emits the request; whoever runs the probes answers
// with setProbing() and setResults(), so the probing never runs on the GUI thread.
#include <QWidget>
#include <QList>

#include "widgets/detected_port.h"

class QLabel;
class QListWidget;
class QPushButton;

namespace slamr {

class DeviceDetectionPanel : public QWidget {
  Q_OBJECT

 public:
  explicit DeviceDetectionPanel(QWidget* parent = nullptr);

  // The line listed for one port.
  static QString describe(const DetectedPort& port);
  QStringList listedLines() const;
  bool isProbing() const { return m_probing; }

 public slots:
  void setProbing(int port_count);
  void setResults(const QList<slamr::DetectedPort>& ports);

 signals:
  void detectRequested();

 private:
  QString summary(const QList<DetectedPort>& ports) const;

  QPushButton* m_button = nullptr;
  QLabel* m_summary = nullptr;
  QListWidget* m_list = nullptr;
  bool m_probing = false;
};

}  // namespace slamr
