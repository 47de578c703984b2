#include "widgets/device_detection_panel.h"

#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace slamr {

DeviceDetectionPanel::DeviceDetectionPanel(QWidget* parent) : QWidget(parent) {
  m_button = new QPushButton(tr("Detect devices"));
  m_button->setObjectName(QStringLiteral("detectDevicesButton"));
  m_button->setToolTip(
      tr("Probe every serial port for the laser, the base and the RFID reader, and fill in their ports"));
  connect(m_button, &QPushButton::clicked, this, &DeviceDetectionPanel::detectRequested);
  m_summary = new QLabel;  // shown once there is something to say
  m_summary->setWordWrap(true);
  m_summary->hide();
  m_list = new QListWidget;
  m_list->setObjectName(QStringLiteral("detectedPorts"));
  m_list->setWordWrap(true);
  m_list->setMaximumHeight(110);
  m_list->hide();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);  // a row of the Devices dock, like the Simulate button above it
  layout->addWidget(m_button);
  layout->addWidget(m_summary);
  layout->addWidget(m_list);
}

QString DeviceDetectionPanel::describe(const DetectedPort& p) {
  switch (p.kind) {
    case DetectedKind::Laser: {
      const QString model = p.model.isEmpty() ? tr("Hokuyo laser") : p.model;
      if (p.serial.isEmpty()) return tr("%1: %2").arg(p.port, model);
      return tr("%1: %2 (serial %3)").arg(p.port, model, p.serial);
    }
    case DetectedKind::Base:
      if (p.model.isEmpty()) return tr("%1: Pioneer base (already streaming, model not asked)").arg(p.port);
      return tr("%1: Pioneer %2").arg(p.port, p.model);
    case DetectedKind::Rfid: return tr("%1: ID-12 RFID reader (tag %2 in range)").arg(p.port, p.detail);
    case DetectedKind::Silent:
      if (!p.maybe_reader) return tr("%1: silent, nothing answered").arg(p.port);
      return tr("%1: silent; may be the RFID reader, which only talks when a tag is in range").arg(p.port);
    case DetectedKind::Unrecognised:
      return tr("%1: unknown device (%2 bytes, none understood)").arg(p.port).arg(p.bytes_heard);
    case DetectedKind::Unavailable: return tr("%1: cannot open (%2)").arg(p.port, p.detail);
    case DetectedKind::InUse: return tr("%1: in use by %2").arg(p.port, p.detail);
  }
  return p.port;
}

QStringList DeviceDetectionPanel::listedLines() const {
  QStringList lines;
  for (int i = 0; i < m_list->count(); ++i) lines << m_list->item(i)->text();
  return lines;
}

void DeviceDetectionPanel::setProbing(int port_count) {
  m_probing = true;
  m_button->setEnabled(false);
  m_summary->setText(tr("Probing %n port(s)…", nullptr, port_count));
  m_summary->show();
}

void DeviceDetectionPanel::setResults(const QList<DetectedPort>& ports) {
  m_probing = false;
  m_button->setEnabled(true);
  m_list->clear();
  for (const DetectedPort& port : ports) {
    auto* item = new QListWidgetItem(describe(port), m_list);
    item->setToolTip(item->text());
  }
  m_list->setVisible(!ports.isEmpty());
  m_summary->setText(summary(ports));
  m_summary->show();
}

QString DeviceDetectionPanel::summary(const QList<DetectedPort>& ports) const {
  if (ports.isEmpty()) return tr("No serial port found. Is the adapter plugged in?");
  int known = 0;  // found now, or already connected
  for (const DetectedPort& port : ports)
    known += port.kind == DetectedKind::Laser || port.kind == DetectedKind::Base || port.kind == DetectedKind::Rfid ||
             port.kind == DetectedKind::InUse;
  if (known == 0) return tr("No device answered on %n port(s).", nullptr, static_cast<int>(ports.size()));
  return tr("%n device(s) found; each one's panel below has its port.", nullptr, known);
}

}  // namespace slamr
