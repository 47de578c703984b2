#pragma once
// One device's connection controls and health: port (detected ports plus any typed path), baud
// rate, connect/disconnect, a connected / streaming / lost indicator (colour and word), the base's battery and
// stall warnings, rates and error counters. It only emits requests; whoever owns
// the driver answers with setStatus().
#include <QGroupBox>

#include "widgets/device_status.h"
#include "widgets/link_indicator.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace slamr {

class DevicePanel : public QGroupBox {
  Q_OBJECT

 public:
  DevicePanel(const QString& device_name, const QList<int>& baud_rates, int default_baud_rate,
              QWidget* parent = nullptr);

  QString deviceName() const { return m_device; }
  QString port() const;
  int baudRate() const;
  DeviceState state() const { return m_status.state; }
  QStringList listedPorts() const;
  // What the state row shows: the one-glance indicator and its word.
  LinkIndicator indicator() const;
  QString indicatorText() const;

 public slots:
  void setStatus(const slamr::DeviceStatus& status);
  void setAvailablePorts(const QStringList& ports);  // keeps a typed path that is not among them
  void refreshPorts();                               // from QSerialPortInfo
  void setPort(const QString& port);
  void setBaudRate(int baud_rate);  // ignored when the panel does not offer it

 signals:
  void connectRequested(const QString& device_name, const QString& port, int baud_rate);
  void disconnectRequested(const QString& device_name);

 private:
  void onButton();
  void updateLabels();
  QString clockText() const;
  QString clockToolTip() const;
  QString healthText() const;
  static QString indicatorColour(LinkIndicator indicator);

  QString m_device;
  DeviceStatus m_status;
  QComboBox* m_port = nullptr;
  QComboBox* m_baud = nullptr;
  QPushButton* m_button = nullptr;
  QLabel* m_state = nullptr;
  QLabel* m_health = nullptr;
  QLabel* m_counters = nullptr;
};

}  // namespace slamr
