#include "widgets/device_panel.h"

#include "widgets/link_indicator.h"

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
  m_state->setObjectName(QStringLiteral("linkIndicator"));
  m_state->setTextFormat(Qt::RichText);
  m_state->setWordWrap(true);
  m_health = new QLabel;
  m_health->setObjectName(QStringLiteral("baseHealth"));
  m_health->setTextFormat(Qt::RichText);
  m_health->setWordWrap(true);
  m_health->hide();
  m_counters = new QLabel;
  m_counters->setObjectName(QStringLiteral("linkCounters"));
  m_counters->setWordWrap(true);

  auto* form = new QFormLayout(this);
  form->addRow(tr("Port"), port_row);
  form->addRow(tr("Baud"), m_baud);
  form->addRow(m_button);
  form->addRow(tr("State"), m_state);
  form->addRow(m_health);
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

// A link in error is still retrying: Disconnect is what stops it.
static bool isActive(DeviceState state) { return state != DeviceState::Disconnected; }

void DevicePanel::onButton() {
  const bool active = isActive(m_status.state);
  if (active) {
    emit disconnectRequested(m_device);
  } else if (!port().isEmpty()) {
    emit connectRequested(m_device, port(), baudRate());
  }
}

void DevicePanel::updateLabels() {
  const bool active = isActive(m_status.state);
  m_button->setText(active ? tr("Disconnect") : tr("Connect"));
  m_port->setEnabled(!active);
  m_baud->setEnabled(!active);
  m_state->setText(QStringLiteral("<span style=\"color:%1\">\u25CF</span> %2")
                       .arg(indicatorColour(linkIndicator(m_status)), indicatorText().toHtmlEscaped()));
  m_health->setVisible(m_status.has_base_health);
  m_health->setText(healthText());
  m_counters->setText(tr("messages %1 · checksum errors %2 · dropped bytes %3 · reconnects %4")
                          .arg(m_status.messages)
                          .arg(m_status.checksum_errors)
                          .arg(m_status.dropped_bytes)
                          .arg(m_status.reconnects) +
                      QLatin1Char('\n') + clockText());
  m_counters->setToolTip(clockToolTip());
}

LinkIndicator DevicePanel::indicator() const { return linkIndicator(m_status); }

// The indicator's word: the colour beside it only repeats it.
QString DevicePanel::indicatorText() const {
  const QString error = m_status.last_error;
  switch (indicator()) {
    case LinkIndicator::Off: return tr("not connected");
    case LinkIndicator::Connecting: return tr("connecting…");
    case LinkIndicator::Failed: return error.isEmpty() ? tr("cannot connect") : tr("cannot connect: %1").arg(error);
    case LinkIndicator::Connected:
      return tr("connected, idle");  // nothing in the last second: a reader with no tag near
    case LinkIndicator::Streaming: return tr("streaming, %1 Hz").arg(m_status.message_rate_hz, 0, 'f', 1);
    case LinkIndicator::Lost:
      return error.isEmpty() ? tr("lost, reconnecting…") : tr("lost, reconnecting: %1").arg(error);
  }
  return {};
}

QString DevicePanel::indicatorColour(LinkIndicator indicator) {
  switch (indicator) {
    case LinkIndicator::Off: return QStringLiteral("#808080");
    case LinkIndicator::Connecting: return QStringLiteral("#b07800");
    case LinkIndicator::Connected: return QStringLiteral("#2060c0");
    case LinkIndicator::Streaming: return QStringLiteral("#208020");
    case LinkIndicator::Failed:
    case LinkIndicator::Lost: return QStringLiteral("#c00000");
  }
  return QStringLiteral("#808080");
}

// The base's battery and wheels, with a warning in red when the battery is low or a wheel stalls. While the link
// is lost they are the last report, not the robot's state now: greyed and marked "(stale)", warnings included.
QString DevicePanel::healthText() const {
  const bool stale = indicator() == LinkIndicator::Lost;
  const auto line = [stale](const QString& text, bool warning) {
    const QString shown = warning ? QStringLiteral("\u26A0 ") + text : text;
    if (stale)
      return QStringLiteral("<span style=\"color:#808080\">%1</span>").arg(tr("%1 (stale)").arg(shown).toHtmlEscaped());
    if (warning) return QStringLiteral("<span style=\"color:#c00000\">%1</span>").arg(shown.toHtmlEscaped());
    return shown.toHtmlEscaped();
  };
  QStringList lines;
  const QString volts = QString::number(m_status.battery_v, 'f', 1);
  if (m_status.battery_v <= 0.0) lines << line(tr("battery: not reported"), false);
  else if (m_status.low_battery) lines << line(tr("battery low: %1 V, charge soon").arg(volts), true);
  else lines << line(tr("battery %1 V").arg(volts), false);
  if (m_status.left_stall && m_status.right_stall) lines << line(tr("both wheels stalled"), true);
  else if (m_status.left_stall) lines << line(tr("left wheel stalled"), true);
  else if (m_status.right_stall) lines << line(tr("right wheel stalled"), true);
  return lines.join(QStringLiteral("<br>"));
}

// Whether measurements carry the device's own time, and how much arrival jitter that took out. The offset itself
// (host epoch minus a counter that starts at the device's power-up: about 1.8e9 s) means nothing at a glance, so
// it is only in the tooltip.
QString DevicePanel::clockText() const {
  if (!m_status.has_device_clock) return tr("time: host arrival");
  return tr("time: device clock · arrival jitter %1 ms rms, %2 ms max")
      .arg(m_status.jitter_rms_ms, 0, 'f', 1)
      .arg(m_status.jitter_max_ms, 0, 'f', 1);
}

QString DevicePanel::clockToolTip() const {
  if (!m_status.has_device_clock) return {};
  return tr("host clock minus device clock: %1 s (the device counts from its power-up)")
      .arg(m_status.clock_offset_s, 0, 'f', 3);
}

}  // namespace slamr
