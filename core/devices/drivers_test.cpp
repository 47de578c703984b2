// The drivers against in-test fake devices on pseudo-terminals (core/devices/testing): handshakes,
// streaming, conversions to slamr measurements, the base's watchdog, unplug/replug and corrupt bytes.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

#include "core/devices/device_hub.h"
#include "core/devices/hokuyo_driver.h"
#include "core/devices/id12_driver.h"
#include "core/devices/pioneer_driver.h"
#include "core/devices/testing/fake_devices.h"
#include "core/devices/testing/fake_device_port.h"
#include "tests/support/qt_core_test_main.h"

using namespace slamr;
using namespace slamr::devices;
using namespace slamr::devices::testing;

namespace {

LinkOptions link(const QString& path, double silence_s = 1.0) {
  LinkOptions l;
  l.port = path;
  l.retry_period_s = 0.1;
  l.silence_timeout_s = silence_s;
  return l;
}

HokuyoOptions hokuyo(const QString& path, double silence_s = 1.0) {
  HokuyoOptions o;
  o.link = link(path, silence_s);
  return o;
}

}  // namespace

class DriversTest : public QObject {
  Q_OBJECT

 private:
  QString portPath(const char* name) { return m_dir.filePath(QString::fromLatin1(name)); }
  QTemporaryDir m_dir;

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    registerDeviceMetaTypes();
  }

  void hokuyoReadsParametersAndStreams() {
    FakeDevicePort port(portPath("urg"));
    QVERIFY(port.plug());
    FakeUrgOptions fake_options;
    fake_options.params.dmax_mm = 5000;  // not the URG-04LX default: must come from PP
    fake_options.clock_start_ms = (1u << 24) - 700;  // the sensor clock wraps during the test
    FakeUrg urg(port, fake_options);

    HokuyoDriver driver(hokuyo(port.path()));
    std::vector<LaserScan> scans;
    connect(&driver, &HokuyoDriver::scanReceived, [&](const LaserScan& s) { scans.push_back(s); });
    driver.connectDevice();
    QTRY_VERIFY_WITH_TIMEOUT(scans.size() >= 15, 10000);
    QCOMPARE(driver.state(), DeviceState::Streaming);
    QCOMPARE(driver.parameters().dmax_mm, 5000);
    QCOMPARE(driver.version().product, std::string("URG-04LX"));
    QVERIFY(driver.status().healthy());

    const LaserScan& scan = scans.back();
    QCOMPARE(scan.ranges_m.size(), std::size_t{682});
    QCOMPARE(scan.range_max_m, 5.0f);
    QCOMPARE(scan.range_min_m, 0.02f);
    QVERIFY(std::abs(scan.angle_min_rad - (44 - 384) * 2.0 * std::numbers::pi / 1024.0) < 1e-12);
    QVERIFY(std::abs(scan.angle_increment_rad - 2.0 * std::numbers::pi / 1024.0) < 1e-12);
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const std::uint32_t mm = FakeUrg::rangeOf(i);
      if (mm < 20) QVERIFY2(!scan.isHit(i), "an error code must never be a distance");
      else QVERIFY(std::abs(scan.ranges_m[i] - mm * 1e-3f) < 1e-6f);
    }
    // Host time on arrival, sensor time unwrapped across the 24-bit wrap: both strictly increasing.
    for (std::size_t i = 1; i < scans.size(); ++i) {
      QVERIFY(scans[i].time_s > scans[i - 1].time_s);
      QVERIFY(scans[i].sensor_time_s > scans[i - 1].sensor_time_s);
    }
    QVERIFY(scans.back().sensor_time_s > (1u << 24) * 1e-3);
    QVERIFY(driver.statistics().frames_good >= scans.size());

    driver.disconnectDevice();
    QCOMPARE(driver.state(), DeviceState::Disconnected);
    QTRY_VERIFY_WITH_TIMEOUT(!urg.streaming(), 2000);  // QT on close
  }

  void hokuyoSwitchesFromScip11() {
    FakeDevicePort port(portPath("urg11"));
    QVERIFY(port.plug());
    FakeUrgOptions fake_options;
    fake_options.starts_in_scip11 = true;
    FakeUrg urg(port, fake_options);
    HokuyoDriver driver(hokuyo(port.path()));
    QSignalSpy scans(&driver, &HokuyoDriver::scanReceived);
    driver.connectDevice();
    QTRY_VERIFY_WITH_TIMEOUT(scans.count() >= 3, 10000);
  }

  void id12ReportsTagsAndRereads() {
    FakeDevicePort port(portPath("id12"));
    QVERIFY(port.plug());
    FakeId12 reader(port);
    Id12Options options;
    options.link = link(port.path(), 0.0);
    options.reread_hold_s = 0.3;
    Id12Driver driver(options);
    std::vector<TagRead> reads;
    connect(&driver, &Id12Driver::tagRead, [&](const TagRead& r) { reads.push_back(r); });
    driver.connectDevice();
    QTRY_COMPARE_WITH_TIMEOUT(driver.state(), DeviceState::Streaming, 5000);

    reader.send("0C000621A5");
    QTRY_COMPARE_WITH_TIMEOUT(reads.size(), std::size_t{1}, 5000);
    reader.send("0C000621A5");  // still in the field
    QTRY_COMPARE_WITH_TIMEOUT(reads.size(), std::size_t{2}, 5000);
    reader.send("1A2B3C4D5E");
    QTRY_COMPARE_WITH_TIMEOUT(reads.size(), std::size_t{3}, 5000);
    QTest::qWait(400);  // longer than the hold: a new sighting
    reader.send("1A2B3C4D5E");
    QTRY_COMPARE_WITH_TIMEOUT(reads.size(), std::size_t{4}, 5000);

    QCOMPARE(reads[0].tag_id, std::string("0C000621A5"));
    QVERIFY(!reads[0].reread);
    QVERIFY(reads[1].reread);
    QCOMPARE(reads[2].tag_id, std::string("1A2B3C4D5E"));
    QVERIFY(!reads[2].reread);
    QVERIFY(!reads[3].reread);
    QVERIFY(reads[1].time_s > reads[0].time_s);
  }

  void pioneerHandshakeOdometryAndLimits() {
    FakeDevicePort port(portPath("p3at"));
    QVERIFY(port.plug());
    FakePioneer robot(port, {});
    PioneerOptions options;
    options.link = link(port.path());
    PioneerDriver driver(options);
    std::vector<OdometryReading> odometry;
    connect(&driver, &PioneerDriver::odometryReceived, [&](const OdometryReading& o) { odometry.push_back(o); });
    driver.connectDevice();
    QTRY_COMPARE_WITH_TIMEOUT(driver.state(), DeviceState::Streaming, 10000);
    QCOMPARE(driver.identity().subclass, std::string("P3AT-SH"));
    QCOMPARE(driver.identity().robot_class, std::string("Pioneer"));
    QVERIFY(driver.config().has_value());
    QVERIFY(robot.motorsEnabled());

    driver.setVelocity(5.0, 10.0);  // beyond a P3-AT: clamped to 1.2 m/s, 300 °/s
    QTRY_VERIFY_WITH_TIMEOUT(robot.linear_mps() > 1.0, 5000);
    QVERIFY(std::abs(robot.linear_mps() - 1.2) < 1e-9);
    QVERIFY(std::abs(robot.angular_radps() - 300.0 * std::numbers::pi / 180.0) < 1e-9);

    driver.setVelocity(0.3, 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(robot.linear_mps() - 0.3) < 1e-9, 5000);
    const std::size_t mark = odometry.size();
    QTRY_VERIFY_WITH_TIMEOUT(odometry.size() >= mark + 8, 5000);
    // The readings follow the robot's own odometry (to the SIP's mm and angle-unit resolution).
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(odometry.back().pose.x_m - robot.pose().x_m) < 0.002, 2000);
    QVERIFY(std::abs(odometry.back().pose.y_m - robot.pose().y_m) < 0.002);
    QVERIFY(std::abs(normalizeAngle(odometry.back().pose.heading_rad - robot.pose().heading_rad)) < 0.002);
    QVERIFY(std::abs(odometry.back().linear_velocity_mps - 0.3) < 1e-3);

    driver.stop();
    QTRY_VERIFY_WITH_TIMEOUT(robot.linear_mps() == 0.0, 5000);
    driver.emergencyStop();
    QTRY_COMPARE_WITH_TIMEOUT(robot.eStops(), 1, 5000);
    driver.disconnectDevice();
    QTRY_COMPARE_WITH_TIMEOUT(robot.closes(), 1, 5000);
  }

  // The SIP's battery voltage and stall flags reach the driver's health, once per change.
  void pioneerReportsBatteryAndStalls() {
    FakeDevicePort port(portPath("p3at-health"));
    QVERIFY(port.plug());
    FakePioneer robot(port, {});
    PioneerOptions options;
    options.link = link(port.path());
    PioneerDriver driver(options);
    QSignalSpy health(&driver, &PioneerDriver::healthChanged);
    driver.connectDevice();
    QTRY_COMPARE_WITH_TIMEOUT(health.count(), 1, 10000);
    QCOMPARE(driver.health().battery_v, 13.0);
    QVERIFY(!driver.health().low_battery && !driver.health().stalled());
    QTest::qWait(300);  // three more SIPs, nothing new in them
    QCOMPARE(health.count(), 1);

    robot.setBattery(110);
    robot.setStallBumpers(0x0100);
    QTRY_VERIFY_WITH_TIMEOUT(driver.health().right_stall, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(driver.health().low_battery, 5000);
    QVERIFY(std::abs(driver.health().battery_v - 11.0) < 1e-9);
    QVERIFY(!driver.health().left_stall);
    QVERIFY(health.count() <= 3);
    driver.disconnectDevice();
  }

  // An ARCOS robot configured slower than its class (a vendor simulator caps a P3-AT at 0.6 m/s, 43 deg/s): the
  // driver keeps commands within the robot's own CONFIG maxima.
  void pioneerTakesItsSpeedLimitsFromConfig() {
    FakeDevicePort port(portPath("p3at-slow"));
    QVERIFY(port.plug());
    FakePioneerOptions fake;
    fake.config.trans_vel_max = 600;
    fake.config.rot_vel_max = 43;
    FakePioneer robot(port, fake);
    PioneerOptions options;
    options.link = link(port.path());
    PioneerDriver driver(options);
    driver.connectDevice();
    QTRY_COMPARE_WITH_TIMEOUT(driver.state(), DeviceState::Streaming, 10000);
    QVERIFY(std::abs(driver.limits().max_linear_mps - 0.6) < 1e-9);
    QVERIFY(std::abs(driver.limits().max_angular_radps - 43.0 * std::numbers::pi / 180.0) < 1e-9);
    driver.setVelocity(5.0, 10.0);
    QTRY_VERIFY_WITH_TIMEOUT(robot.linear_mps() > 0.5, 5000);
    QVERIFY(std::abs(robot.linear_mps() - 0.6) < 1e-9);
    QVERIFY(std::abs(robot.angular_radps() - 43.0 * std::numbers::pi / 180.0) < 0.01);
    driver.disconnectDevice();
  }

  void pioneerDxLimitsAndPositionWrap() {
    FakeDevicePort port(portPath("p3dx"));
    QVERIFY(port.plug());
    FakePioneerOptions fake;
    fake.identity.subclass = "P3DX-SH";
    fake.offer_config = false;           // old firmware: the driver must go on without CONFIG
    fake.start = Pose2D{32.55, -0.1, 0.0};  // XPOS wraps at 32.767 m; y starts just below 0
    FakePioneer robot(port, fake);
    PioneerOptions options;
    options.link = link(port.path());
    options.config_wait_s = 0.2;
    PioneerDriver driver(options);
    std::vector<OdometryReading> odometry;
    connect(&driver, &PioneerDriver::odometryReceived, [&](const OdometryReading& o) { odometry.push_back(o); });
    driver.connectDevice();
    QTRY_COMPARE_WITH_TIMEOUT(driver.state(), DeviceState::Streaming, 10000);
    QVERIFY(std::abs(driver.limits().max_linear_mps - 2.2) < 1e-9);
    QVERIFY(!driver.config().has_value());
    QTRY_VERIFY_WITH_TIMEOUT(!odometry.empty(), 5000);
    // Seen from the 15-bit wire, 32.55 m is -0.218 m: the first reading is taken as signed.
    const double x0 = odometry.front().pose.x_m;
    QVERIFY(std::abs(odometry.front().pose.y_m + 0.1) < 0.002);

    driver.setVelocity(2.0, 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(!odometry.empty() && odometry.back().pose.x_m > x0 + 0.6, 10000);
    for (std::size_t i = 1; i < odometry.size(); ++i)
      QVERIFY2(std::abs(odometry[i].pose.x_m - odometry[i - 1].pose.x_m) < 0.5, "no jump at the wrap");
    driver.stop();
  }

  void pioneerWatchdogStopsRobotWhenPulsesStop() {
    FakeDevicePort port(portPath("wd"));
    QVERIFY(port.plug());
    FakePioneerOptions fake;
    fake.watchdog_ms = 600;
    FakePioneer robot(port, fake);
    PioneerOptions options;
    options.link = link(port.path());
    options.pulse_period_s = 0.2;
    PioneerDriver driver(options);
    driver.connectDevice();
    QTRY_COMPARE_WITH_TIMEOUT(driver.state(), DeviceState::Streaming, 10000);
    driver.setVelocity(0.2, 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(robot.linear_mps() > 0.1, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(robot.pulses() >= 5, 5000);  // PULSE keeps the robot going
    QVERIFY(!robot.watchdogTripped());
    QVERIFY(robot.linear_mps() > 0.1);

    driver.setKeepAlivePaused(true);
    QTRY_VERIFY_WITH_TIMEOUT(robot.watchdogTripped(), 5000);
    QCOMPARE(robot.linear_mps(), 0.0);
    driver.setKeepAlivePaused(false);
    QTRY_VERIFY_WITH_TIMEOUT(!robot.watchdogTripped(), 5000);
  }

  void reconnectsWhenDevicesComeBack() {
    FakeDevicePort laser_port(portPath("laser-rp")), base_port(portPath("base-rp"));
    QVERIFY(laser_port.plug());
    QVERIFY(base_port.plug());
    FakeUrg urg(laser_port, {});
    FakePioneer robot(base_port, {});
    HokuyoDriver laser(hokuyo(laser_port.path()));
    PioneerOptions base_options;
    base_options.link = link(base_port.path());
    PioneerDriver base(base_options);
    QSignalSpy scans(&laser, &HokuyoDriver::scanReceived);
    QSignalSpy odometry(&base, &PioneerDriver::odometryReceived);
    laser.connectDevice();
    base.connectDevice();
    QTRY_VERIFY_WITH_TIMEOUT(scans.count() >= 3 && odometry.count() >= 3, 10000);

    laser_port.unplug();
    base_port.unplug();
    QTRY_COMPARE_WITH_TIMEOUT(laser.state(), DeviceState::Error, 5000);
    QTRY_COMPARE_WITH_TIMEOUT(base.state(), DeviceState::Error, 5000);
    QVERIFY(!laser.errorString().isEmpty());
    QTest::qWait(300);  // a few failed reopen attempts
    QCOMPARE(laser.state(), DeviceState::Error);

    QVERIFY(laser_port.plug());
    QVERIFY(base_port.plug());
    urg.powerUp();
    robot.powerUp();
    const int scans_before = static_cast<int>(scans.count());
    const int odometry_before = static_cast<int>(odometry.count());
    QTRY_COMPARE_WITH_TIMEOUT(laser.state(), DeviceState::Streaming, 10000);
    QTRY_COMPARE_WITH_TIMEOUT(base.state(), DeviceState::Streaming, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(scans.count() >= scans_before + 3, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(odometry.count() >= odometry_before + 3, 10000);
    QVERIFY(laser.statistics().reconnects >= 1);
    QVERIFY(base.statistics().reconnects >= 1);
    QVERIFY(laser.errorString().isEmpty());
  }

  void survivesCorruptBytes() {
    FakeDevicePort laser_port(portPath("laser-bad")), rfid_port(portPath("rfid-bad")), base_port(portPath("base-bad"));
    QVERIFY(laser_port.plug() && rfid_port.plug() && base_port.plug());
    FakeUrg urg(laser_port, {});
    FakeId12 reader(rfid_port);
    FakePioneer robot(base_port, {});
    HokuyoDriver laser(hokuyo(laser_port.path(), 3.0));
    Id12Options rfid_options;
    rfid_options.link = link(rfid_port.path(), 0.0);
    Id12Driver rfid(rfid_options);
    PioneerOptions base_options;
    base_options.link = link(base_port.path(), 3.0);
    PioneerDriver base(base_options);
    QSignalSpy scans(&laser, &HokuyoDriver::scanReceived);
    QSignalSpy tags(&rfid, &Id12Driver::tagRead);
    QSignalSpy odometry(&base, &PioneerDriver::odometryReceived);
    laser.connectDevice();
    rfid.connectDevice();
    base.connectDevice();
    QTRY_VERIFY_WITH_TIMEOUT(laser.state() == DeviceState::Streaming && base.state() == DeviceState::Streaming &&
                                 rfid.state() == DeviceState::Streaming, 10000);

    // 1 % of the bytes changed, garbage before a fifth of the messages. A scan is ~2.2 kB, so at 1 %
    // none would arrive intact: the laser gets 0.03 % (about half the scans hit).
    laser_port.setFaults(0.0003, 0.2, 11);
    rfid_port.setFaults(0.01, 0.2, 12);
    base_port.setFaults(0.01, 0.2, 13);
    const int scans0 = static_cast<int>(scans.count()), odometry0 = static_cast<int>(odometry.count());
    const int urg_sent0 = urg.scansSent(), urg_intact0 = urg.scansIntact();
    const int sip_sent0 = robot.sipsSent(), sip_intact0 = robot.sipsIntact();
    for (int i = 0; i < 300; ++i) {
      char id[11];
      std::snprintf(id, sizeof id, "%010X", 0x1000 + i);
      reader.send(id);
      if (i % 20 == 19) QTest::qWait(20);
    }
    QTest::qWait(2500);
    laser_port.setFaults(0.0, 0.0);
    base_port.setFaults(0.0, 0.0);
    const int urg_sent = urg.scansSent() - urg_sent0, urg_intact = urg.scansIntact() - urg_intact0;
    const int sip_sent = robot.sipsSent() - sip_sent0, sip_intact = robot.sipsIntact() - sip_intact0;
    QTest::qWait(300);  // what is in flight arrives

    QVERIFY(urg_intact < urg_sent);  // the faults did hit some scans
    QVERIFY(urg_intact > 0);         // and left others intact, which must all arrive
    QVERIFY(laser.statistics().frames_bad + laser.statistics().skipped_bytes > 0);
    QVERIFY(rfid.statistics().frames_bad > 0);
    QVERIFY(base.statistics().frames_bad + base.statistics().skipped_bytes > 0);
    // Every frame that arrived intact was decoded (a frame right after a fault may also survive).
    QVERIFY2(tags.count() >= reader.framesIntact(), qPrintable(QStringLiteral("%1 tag reads, %2 intact frames")
                                                                  .arg(tags.count()).arg(reader.framesIntact())));
    QVERIFY(tags.count() <= reader.framesSent());
    QVERIFY2(scans.count() - scans0 >= urg_intact,
             qPrintable(QStringLiteral("%1 scans, %2 intact").arg(scans.count() - scans0).arg(urg_intact)));
    QVERIFY2(odometry.count() - odometry0 >= sip_intact,
             qPrintable(QStringLiteral("%1 SIPs, %2 intact").arg(odometry.count() - odometry0).arg(sip_intact)));
    QVERIFY(sip_intact < sip_sent || base.statistics().frames_bad > 0);
    QCOMPARE(laser.state(), DeviceState::Streaming);
    QCOMPARE(base.state(), DeviceState::Streaming);
  }

  void hubRunsTheDriversOnItsThread() {
    FakeDevicePort laser_port(portPath("hub-laser")), base_port(portPath("hub-base"));
    QVERIFY(laser_port.plug() && base_port.plug());
    FakeUrg urg(laser_port, {});
    FakePioneer robot(base_port, {});
    DeviceHubOptions options;
    options.laser = hokuyo(laser_port.path());
    PioneerOptions base_options;
    base_options.link = link(base_port.path());
    options.base = base_options;
    DeviceHub hub(options);
    QVERIFY(hub.rfid() == nullptr);
    // Measurements come from the drivers themselves (the hub does not copy them to this thread), queued here.
    int scans = 0, odometry = 0;
    connect(
        hub.laser(), &HokuyoDriver::scanReceived, this, [&scans] { ++scans; }, Qt::QueuedConnection);
    connect(
        hub.base(), &PioneerDriver::odometryReceived, this, [&odometry] { ++odometry; }, Qt::QueuedConnection);
    QCOMPARE(DeviceHub::staticMetaObject.indexOfSignal("scanReceived(slamr::LaserScan)"), -1);
    QSignalSpy states(&hub, &DeviceHub::deviceStateChanged);
    QStringList log;
    connect(&hub, &DeviceHub::logMessage, this, [&log](const QString& line) { log << line; });
    hub.start();
    QTRY_VERIFY_WITH_TIMEOUT(scans >= 3 && odometry >= 3, 10000);
    QVERIFY(states.count() >= 2);
    // What the handshakes learnt is shown (the workstation's log console, `slamr record`'s stderr).
    QVERIFY2(log.contains(QStringLiteral("laser: URG-04LX(Hokuyo Automatic Co.,Ltd.), firmware 3.3.00, 682 steps, "
                                         "20-5600 mm")),
             qPrintable(log.join(u'\n')));
    QVERIFY2(log.contains(QStringLiteral("base: Pioneer P3AT-SH \"FakeBot\"")), qPrintable(log.join(u'\n')));
    hub.setVelocity(0.25, 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(robot.linear_mps() - 0.25) < 1e-9, 5000);
    hub.stop();  // stops the robot and closes the session
    QTRY_COMPARE_WITH_TIMEOUT(robot.closes(), 1, 5000);
    QCOMPARE(robot.linear_mps(), 0.0);
  }
};

SLAMR_CORE_TEST_MAIN(DriversTest)
#include "drivers_test.moc"
