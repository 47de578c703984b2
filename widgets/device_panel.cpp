#include "widgets/device_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QToolButton>

namespace slamr {

DevicePanel::DevicePanel(const QString& device_name, const QList<int>& baud_rates, int default_baud_rate,
                         QWidget* parent)
    : QGroupBox(device_name, parent), m_device(device_name) {
  m_port = new QComboBox;
  m_port->setEditable(true);
  m_port->setInsertPolicy(QComboBox::NoInsert);
  m_port->setMinimumContentsLength(14);
  m_port->setToolTip(tr("A detected serial port, or type a path such as a simulator's /dev/pts/N"));
  auto* refresh = new QToolButton;
  refresh->setText(QStringLiteral("⟳"));
  refresh->setToolTip(tr("Look for serial ports again"));
  connect(refresh, &QToolButton::clicked, this, &DevicePanel::refreshPorts);
  auto* port_row = new QHBoxLayout;
  port_row->addWidget(m_port, 1);
  port_row->addWidget(refresh);

  m_baud = new QComboBox;
  for (int baud : baud_rates) m_baud->addItem(QString::number(baud), baud);
  m_baud->setCurrentIndex(std::max(0, static_cast<int>(baud_rates.indexOf(default_baud_rate))));

  m_button = new QPushButton;
  connect(m_button, &QPushButton::clicked, this, &DevicePanel::onButton);
  m_state = new QLabel;
  m_counters = new QLabel;
  m_counters->setWordWrap(true);

  auto* form = new QFormLayout(this);
  form->addRow(tr("Port"), port_row);
  form->addRow(tr("Baud"), m_baud);
  form->addRow(m_button);
  form->addRow(tr("State"), m_state);
  form->addRow(m_counters);
  refreshPorts();
  updateLabels();
}

QString DevicePanel::port() const { return m_port->currentText().trimmed(); }

int DevicePanel::baudRate() const { return m_baud->currentData().toInt(); }

QStringList DevicePanel::listedPorts() const {
  QStringList out;
  for (int i = 0; i < m_port->count(); ++i) out.append(m_port->itemText(i));
  return out;
}

void DevicePanel::setStatus(const DeviceStatus& status) {
  m_status = status;
  updateLabels();
}

void DevicePanel::setAvailablePorts(const QStringList& ports) {
  const QString typed = port();
  m_port->clear();
  m_port->addItems(ports);
  if (!typed.isEmpty() && !ports.contains(typed)) m_port->addItem(typed);
  if (!typed.isEmpty()) m_port->setCurrentText(typed);
}

void DevicePanel::refreshPorts() {
  QStringList ports;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) ports.append(info.systemLocation());
  setAvailablePorts(ports);
}

void DevicePanel::setPort(const QString& port_path) { m_port->setCurrentText(port_path); }

void DevicePanel::setBaudRate(int baud_rate) {
  if (const int index = m_baud->findData(baud_rate); index >= 0) m_baud->setCurrentIndex(index);
}

void DevicePanel::onButton() {
  const bool active = m_status.state == DeviceState::Connected || m_status.state == DeviceState::Connecting;
  if (active) {
    emit disconnectRequested(m_device);
  } else if (!port().isEmpty()) {
    emit connectRequested(m_device, port(), baudRate());
  }
}

void DevicePanel::updateLabels() {
  const bool active = m_status.state == DeviceState::Connected || m_status.state == DeviceState::Connecting;
  m_button->setText(active ? tr("Disconnect") : tr("Connect"));
  m_port->setEnabled(!active);
  m_baud->setEnabled(!active);
  QString state;
  switch (m_status.state) {
    case DeviceState::Disconnected: state = tr("disconnected"); break;
    case DeviceState::Connecting: state = tr("connecting…"); break;
    case DeviceState::Connected: state = tr("connected, %1 Hz").arg(m_status.message_rate_hz, 0, 'f', 1); break;
    case DeviceState::Error: state = tr("error: %1").arg(m_status.last_error); break;
  }
  m_state->setText(state);
  m_counters->setText(tr("messages %1 · checksum errors %2 · dropped bytes %3 · reconnects %4")
                          .arg(m_status.messages)
                          .arg(m_status.checksum_errors)
                          .arg(m_status.dropped_bytes)
                          .arg(m_status.reconnects) +
                      QLatin1Char('\n') + clockText());
}

// Whether measurements carry the device's own time, and how much arrival jitter that took out.
QString DevicePanel::clockText() const {
  if (!m_status.has_device_clock) return tr("time: host arrival");
  return tr("time: device clock, offset %1 s · arrival jitter %2 ms rms, %3 ms max")
      .arg(m_status.clock_offset_s, 0, 'f', 3)
      .arg(m_status.jitter_rms_ms, 0, 'f', 1)
      .arg(m_status.jitter_max_ms, 0, 'f', 1);
}

}  // namespace slamr
