// The detection panel asks for a probe, says it is probing, then lists one line per port.
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include "widgets/device_detection_panel.h"

namespace slamr {

class DeviceDetectionPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void describesEachKindOfPort() {
    DetectedPort laser{QStringLiteral("/dev/ttyACM0"),
                       DetectedKind::Laser,
                       QStringLiteral("URG-04LX"),
                       QStringLiteral("H1234"),
                       {},
                       19200,
                       0};
    QCOMPARE(DeviceDetectionPanel::describe(laser), QStringLiteral("/dev/ttyACM0: URG-04LX (serial H1234)"));
    DetectedPort base{QStringLiteral("/dev/ttyUSB0"), DetectedKind::Base, QStringLiteral("P3-AT"), {}, {}, 9600, 0};
    QCOMPARE(DeviceDetectionPanel::describe(base), QStringLiteral("/dev/ttyUSB0: Pioneer P3-AT"));
    DetectedPort silent{QStringLiteral("/dev/ttyUSB1"), DetectedKind::Silent, {}, {}, {}, 0, 0};
    QVERIFY(DeviceDetectionPanel::describe(silent).contains(QStringLiteral("may be the RFID reader")));
    silent.maybe_reader = false;  // the reader was found on another port
    QCOMPARE(DeviceDetectionPanel::describe(silent), QStringLiteral("/dev/ttyUSB1: silent, nothing answered"));
    DetectedPort noise{QStringLiteral("/dev/ttyS0"), DetectedKind::Unrecognised, {}, {}, {}, 0, 512};
    QCOMPARE(DeviceDetectionPanel::describe(noise),
             QStringLiteral("/dev/ttyS0: unknown device (512 bytes, none understood)"));
    DetectedPort busy{
        QStringLiteral("/dev/ttyS1"), DetectedKind::Unavailable, {}, {}, QStringLiteral("Permission denied"), 0, 0};
    QCOMPARE(DeviceDetectionPanel::describe(busy), QStringLiteral("/dev/ttyS1: cannot open (Permission denied)"));
  }

  void buttonAsksAndResultsAreListed() {
    DeviceDetectionPanel panel;
    QSignalSpy asked(&panel, &DeviceDetectionPanel::detectRequested);
    auto* button = panel.findChild<QPushButton*>(QStringLiteral("detectDevicesButton"));
    QVERIFY(button);
    button->click();
    QCOMPARE(asked.count(), 1);
    panel.setProbing(3);
    QVERIFY(panel.isProbing());
    QVERIFY(!button->isEnabled());  // one detection at a time
    panel.setResults({{QStringLiteral("/dev/ttyACM0"),
                       DetectedKind::Laser,
                       QStringLiteral("URG-04LX"),
                       QStringLiteral("H1234"),
                       {},
                       19200,
                       0},
                      {QStringLiteral("/dev/ttyUSB1"), DetectedKind::Silent, {}, {}, {}, 0, 0}});
    QVERIFY(button->isEnabled());
    QCOMPARE(panel.listedLines().size(), 2);
    QCOMPARE(panel.listedLines().front(), QStringLiteral("/dev/ttyACM0: URG-04LX (serial H1234)"));
    bool summary = false;
    for (auto* label : panel.findChildren<QLabel*>()) summary |= label->text().contains(QStringLiteral("1 device"));
    QVERIFY(summary);
    panel.setResults({{QStringLiteral("/dev/ttyS0"), DetectedKind::Silent, {}, {}, {}, 0, 0}});
    bool none = false;
    for (auto* label : panel.findChildren<QLabel*>())
      none |= label->text().startsWith(QStringLiteral("No device answered"));
    QVERIFY(none);
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::DeviceDetectionPanelTest)
#include "device_detection_panel_test.moc"
