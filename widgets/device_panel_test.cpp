// The device panel emits connect/disconnect requests with the chosen port and baud rate and
// shows the status it is given.
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include "widgets/device_panel.h"

namespace slamr {

class DevicePanelTest : public QObject {
  Q_OBJECT

 private slots:
  void connectRequestCarriesTypedPortAndBaud() {
    DevicePanel panel("Laser", {19200, 115200, 750000}, 115200);
    QSignalSpy connect_spy(&panel, &DevicePanel::connectRequested);
    QSignalSpy disconnect_spy(&panel, &DevicePanel::disconnectRequested);
    panel.setAvailablePorts({"/dev/ttyACM0", "/dev/ttyUSB0"});
    panel.setPort("/dev/pts/7");  // a simulator's pty, not detected
    auto* button = panel.findChild<QPushButton*>();
    QVERIFY(button);
    QCOMPARE(button->text(), QStringLiteral("Connect"));
    button->click();
    QCOMPARE(connect_spy.count(), 1);
    QCOMPARE(connect_spy.front().at(0).toString(), QStringLiteral("Laser"));
    QCOMPARE(connect_spy.front().at(1).toString(), QStringLiteral("/dev/pts/7"));
    QCOMPARE(connect_spy.front().at(2).toInt(), 115200);

    DeviceStatus status;
    status.state = DeviceState::Connected;
    status.message_rate_hz = 10.0;
    status.checksum_errors = 3;
    panel.setStatus(status);
    QCOMPARE(button->text(), QStringLiteral("Disconnect"));
    button->click();
    QCOMPARE(disconnect_spy.count(), 1);
    QCOMPARE(connect_spy.count(), 1);
    bool shows_errors = false;
    for (auto* label : panel.findChildren<QLabel*>()) shows_errors |= label->text().contains("checksum errors 3");
    QVERIFY(shows_errors);
  }

  void refreshKeepsATypedPath() {
    DevicePanel panel("RFID", {9600}, 9600);
    panel.setAvailablePorts({"/dev/ttyUSB1"});
    panel.setPort("/dev/pts/3");
    panel.setAvailablePorts({"/dev/ttyUSB1", "/dev/ttyUSB2"});
    QCOMPARE(panel.port(), QStringLiteral("/dev/pts/3"));
    QVERIFY(panel.listedPorts().contains("/dev/ttyUSB2"));
    QCOMPARE(panel.baudRate(), 9600);
  }

  void emptyPortRequestsNothing() {
    DevicePanel panel("Base", {9600}, 9600);
    panel.setAvailablePorts({});
    panel.setPort("");
    QSignalSpy spy(&panel, &DevicePanel::connectRequested);
    panel.findChild<QPushButton*>()->click();
    QCOMPARE(spy.count(), 0);
  }

  void setBaudRateTakesOnlyAnOfferedRate() {
    DevicePanel panel("Base", {9600, 19200, 38400}, 9600);
    panel.setBaudRate(38400);
    QCOMPARE(panel.baudRate(), 38400);
    panel.setBaudRate(12345);  // not offered: the choice stays
    QCOMPARE(panel.baudRate(), 38400);
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::DevicePanelTest)
#include "device_panel_test.moc"
