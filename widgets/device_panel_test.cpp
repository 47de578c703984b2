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

  // The state row: one word per link state beside its coloured dot (the colour never says it alone).
  void indicatorSaysConnectedStreamingOrLost() {
    DevicePanel panel("Laser", {115200}, 115200);
    auto* row = panel.findChild<QLabel*>(QStringLiteral("linkIndicator"));
    QVERIFY(row);
    QCOMPARE(panel.indicator(), LinkIndicator::Off);
    QVERIFY(row->text().contains(QStringLiteral("not connected")));

    DeviceStatus status;
    status.state = DeviceState::Connecting;
    panel.setStatus(status);
    QCOMPARE(panel.indicator(), LinkIndicator::Connecting);

    status.state = DeviceState::Connected;
    status.was_up = true;
    panel.setStatus(status);
    QCOMPARE(panel.indicator(), LinkIndicator::Connected);  // up, nothing in the last second
    QVERIFY(row->text().contains(QStringLiteral("connected, idle")));

    status.receiving = true;
    status.message_rate_hz = 10.0;
    panel.setStatus(status);
    QCOMPARE(panel.indicator(), LinkIndicator::Streaming);
    QVERIFY(row->text().contains(QStringLiteral("streaming, 10.0 Hz")));
    const QString streaming_html = row->text();

    status.state = DeviceState::Error;
    status.receiving = false;
    status.lost = true;
    status.last_error = QStringLiteral("link lost on /dev/ttyACM0");
    panel.setStatus(status);
    QCOMPARE(panel.indicator(), LinkIndicator::Lost);
    QVERIFY(row->text().contains(QStringLiteral("lost, reconnecting: link lost on /dev/ttyACM0")));
    QVERIFY(row->text() != streaming_html);
    QCOMPARE(panel.findChild<QPushButton*>()->text(), QStringLiteral("Disconnect"));  // stops the retries

    status.state = DeviceState::Connecting;  // the port reopened, the handshake runs: still lost to the operator
    panel.setStatus(status);
    QCOMPARE(panel.indicator(), LinkIndicator::Lost);
  }

  void aPortThatNeverOpenedIsNotLost() {
    DeviceStatus status;
    status.state = DeviceState::Error;
    status.last_error = QStringLiteral("cannot open /dev/ttyUSB9");
    QCOMPARE(linkIndicator(status), LinkIndicator::Failed);
    status.was_up = true;
    QCOMPARE(linkIndicator(status), LinkIndicator::Lost);
  }

  void baseHealthWarnsOnLowBatteryAndStalls() {
    DevicePanel panel("Base", {9600}, 9600);
    auto* health = panel.findChild<QLabel*>(QStringLiteral("baseHealth"));
    QVERIFY(health);
    panel.show();
    QVERIFY(!health->isVisible());  // the laser and the reader have no battery
    DeviceStatus status;
    status.state = DeviceState::Connected;
    status.has_base_health = true;
    status.battery_v = 12.8;
    panel.setStatus(status);
    QVERIFY(health->isVisible());
    QVERIFY(health->text().contains(QStringLiteral("battery 12.8 V")));
    QVERIFY(!health->text().contains(QStringLiteral("\u26A0")));

    status.battery_v = 11.1;
    status.low_battery = true;
    status.left_stall = true;
    panel.setStatus(status);
    QVERIFY(health->text().contains(QStringLiteral("\u26A0 battery low: 11.1 V")));
    QVERIFY(health->text().contains(QStringLiteral("\u26A0 left wheel stalled")));
    status.right_stall = true;
    panel.setStatus(status);
    QVERIFY(health->text().contains(QStringLiteral("both wheels stalled")));
  }

  // Issue 19: while the base's link is lost, its battery and stall flags are the last report, not the robot's
  // state: greyed and marked "(stale)" (the warnings too, not red), and current again once it streams.
  void baseHealthIsMarkedStaleWhileTheLinkIsLost() {
    DevicePanel panel("Base", {9600}, 9600);
    auto* health = panel.findChild<QLabel*>(QStringLiteral("baseHealth"));
    QVERIFY(health);
    DeviceStatus status;
    status.state = DeviceState::Connected;
    status.was_up = true;
    status.receiving = true;
    status.has_base_health = true;
    status.battery_v = 11.1;
    status.low_battery = true;
    status.left_stall = true;
    panel.setStatus(status);
    QCOMPARE(panel.indicator(), LinkIndicator::Streaming);
    QVERIFY(!health->text().contains(QStringLiteral("(stale)")));
    QVERIFY(health->text().contains(QStringLiteral("#c00000")));

    status.state = DeviceState::Error;
    status.receiving = false;
    status.lost = true;
    panel.setStatus(status);
    QCOMPARE(panel.indicator(), LinkIndicator::Lost);
    QVERIFY2(health->text().contains(QStringLiteral("battery low: 11.1 V, charge soon (stale)")),
             qPrintable(health->text()));
    QVERIFY(health->text().contains(QStringLiteral("left wheel stalled (stale)")));
    QVERIFY2(!health->text().contains(QStringLiteral("#c00000")), qPrintable(health->text()));  // grey, not red
    QVERIFY(health->text().contains(QStringLiteral("#808080")));

    status.state = DeviceState::Connected;
    status.lost = false;
    status.receiving = true;
    status.battery_v = 12.8;
    status.low_battery = false;
    status.left_stall = false;
    panel.setStatus(status);
    QCOMPARE(health->text(), QStringLiteral("battery 12.8 V"));
  }

  // The clock line says whether the device's own time is used and how much jitter it removed; the offset (host
  // epoch minus a power-up counter) is only in the tooltip, not an epoch-sized number in the panel.
  void clockLineShowsJitterAndKeepsTheOffsetInTheToolTip() {
    DevicePanel panel("Laser", {115200}, 115200);
    auto* counters = panel.findChild<QLabel*>(QStringLiteral("linkCounters"));
    QVERIFY(counters);
    DeviceStatus status;
    status.state = DeviceState::Connected;
    status.has_device_clock = true;
    status.clock_offset_s = 1797826796.367;
    status.jitter_rms_ms = 1.25;
    status.jitter_max_ms = 4.0;
    panel.setStatus(status);
    QVERIFY(counters->text().contains(QStringLiteral("time: device clock")));
    QVERIFY(counters->text().contains(QStringLiteral("arrival jitter 1.2 ms rms, 4.0 ms max")) ||
            counters->text().contains(QStringLiteral("arrival jitter 1.3 ms rms, 4.0 ms max")));
    QVERIFY(!counters->text().contains(QStringLiteral("1797826796")));
    QVERIFY(counters->toolTip().contains(QStringLiteral("1797826796.367 s")));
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
