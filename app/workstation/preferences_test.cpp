// Preferences in QSettings: a round trip keeps every part; bad stored values keep defaults and are named.
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include "app/workstation/preferences.h"

namespace slamr {
namespace {

const std::vector<DeviceChoice> kDevices{{"laser", "Laser", {19200, 115200}, 115200}, {"rfid", "RFID", {9600}, 9600}};

}  // namespace

class PreferencesTest : public QObject {
  Q_OBJECT

 private slots:
  void roundTrip() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    Preferences preferences = loadPreferences(settings, kDevices);
    QCOMPARE(preferences.devices.size(), kDevices.size());
    QCOMPARE(preferences.devices[0].baud_rate, 115200);  // the device's default
    QVERIFY(preferences.language.isEmpty());              // the system's
    preferences.slam.front_end.map.hole_width_m = 0.3;
    preferences.language = "es";
    preferences.replay_speed = 20.0;
    preferences.devices[0] = {"/dev/ttyACM0", 19200};
    savePreferences(settings, kDevices, preferences);
    QStringList problems;
    const Preferences back = loadPreferences(settings, kDevices, &problems);
    QVERIFY(problems.isEmpty());
    QCOMPARE(back.slam.front_end.map.hole_width_m, 0.3);
    QCOMPARE(back.language, QStringLiteral("es"));
    QCOMPARE(back.replay_speed, 20.0);
    QVERIFY(back.devices[0] == (DeviceDefaults{"/dev/ttyACM0", 19200}));
    QVERIFY(back.devices[1] == (DeviceDefaults{"", 9600}));
  }

  void badStoredValuesKeepDefaultsAndAreNamed() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    settings.setValue("devices/laser/baud", 12345);  // not offered by the laser
    settings.setValue("ui/language", "fr");
    settings.setValue("replay/speed", "fast");
    QStringList problems;
    const Preferences preferences = loadPreferences(settings, kDevices, &problems);
    QCOMPARE(preferences.devices[0].baud_rate, 115200);
    QVERIFY(preferences.language.isEmpty());
    QCOMPARE(preferences.replay_speed, 0.0);
    QCOMPARE(problems.size(), 3);
    QVERIFY(problems.join('\n').contains("devices/laser/baud"));
    QVERIFY(problems.join('\n').contains("ui/language"));
    QVERIFY(problems.join('\n').contains("replay/speed"));
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::PreferencesTest)
#include "preferences_test.moc"
