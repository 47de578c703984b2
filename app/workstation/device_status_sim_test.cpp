// The Devices panel against the simulator's device server in this process: the indicator follows an
// unplugged laser to "lost" and back to "streaming", the base shows its battery, and Detect devices finds
// the three simulated devices on their ptys (handed over shuffled) and fills in their panels.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "app/workstation/device_controller.h"
#include "app/workstation/device_detection.h"
#include "core/runtime/runtime_types.h"
#include "core/runtime/slam_worker_host.h"
#include "core/sim/emulators/sim_device_server.h"
#include "core/sim/world_catalog.h"
#include "core/slam/estimator_factory.h"
#include "widgets/device_panel.h"

using namespace slamr;

namespace {

QString linkOf(const sim::SimDeviceServer& server, sim::SimDevice device) {
  return QString::fromStdString(server.symlinkPath(device).string());
}

std::unique_ptr<sim::SimDeviceServer> startServer(const QTemporaryDir& dir) {
  auto world = sim::loadWorldByName("square_8_objects");
  if (!world) qFatal("no world: %s", world.error().message.c_str());
  sim::SimServerOptions options;
  options.symlink_dir = dir.path().toStdString();
  auto server = sim::SimDeviceServer::start(*world, options);
  if (!server) qFatal("cannot start the simulator: %s", server.error().message.c_str());
  return std::move(*server);
}

}  // namespace

class DeviceStatusSimTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { registerRuntimeMetaTypes(); }

  void indicatorGoesLostWhenUnpluggedThenStreamsAgain() {
    QTemporaryDir dir;
    auto server = startServer(dir);
    SlamWorkerHost host(&createSlamEstimator, SlamOptions{});
    host.start();
    DeviceController devices(*host.worker(), {});
    DevicePanel laser("Laser", {115200}, 115200);
    DevicePanel base("Base", {9600}, 9600);
    devices.addPanel(laser, DeviceRole::Laser);
    devices.addPanel(base, DeviceRole::Base);
    devices.connectDevice(DeviceRole::Laser, linkOf(*server, sim::SimDevice::Laser), 115200);
    devices.connectDevice(DeviceRole::Base, linkOf(*server, sim::SimDevice::Base), 9600);
    QTRY_COMPARE_WITH_TIMEOUT(laser.indicator(), LinkIndicator::Streaming, 20000);
    QTRY_COMPARE_WITH_TIMEOUT(base.indicator(), LinkIndicator::Streaming, 20000);
    QVERIFY(laser.indicatorText().startsWith(QStringLiteral("streaming")));
    // The simulated P3-AT's SIPs carry 13.0 V and no stall.
    QTRY_VERIFY_WITH_TIMEOUT(devices.status(DeviceRole::Base).has_base_health, 10000);
    QCOMPARE(devices.status(DeviceRole::Base).battery_v, 13.0);
    QVERIFY(!devices.status(DeviceRole::Base).low_battery && !devices.status(DeviceRole::Base).left_stall);

    QVERIFY(server->unplug(sim::SimDevice::Laser).has_value());
    QTRY_COMPARE_WITH_TIMEOUT(laser.indicator(), LinkIndicator::Lost, 15000);
    QVERIFY2(laser.indicatorText().startsWith(QStringLiteral("lost")), qPrintable(laser.indicatorText()));
    QCOMPARE(base.indicator(), LinkIndicator::Streaming);  // the other links go on

    QVERIFY(server->replug(sim::SimDevice::Laser).has_value());
    QTRY_COMPARE_WITH_TIMEOUT(laser.indicator(), LinkIndicator::Streaming, 20000);
    QCOMPARE(devices.status(DeviceRole::Laser).reconnects, quint64(1));

    devices.disconnectAll();
    QCOMPARE(laser.indicator(), LinkIndicator::Off);
    QCOMPARE(base.indicator(), LinkIndicator::Off);
  }

  void detectionFillsEachPanelWithItsPort() {
    QTemporaryDir dir;
    auto server = startServer(dir);
    SlamWorkerHost host(&createSlamEstimator, SlamOptions{});
    host.start();
    DeviceController devices(*host.worker(), {});
    DevicePanel laser("Laser", {19200, 115200}, 19200);
    DevicePanel rfid("RFID", {9600}, 9600);
    DevicePanel base("Base", {9600, 115200}, 115200);
    devices.addPanel(laser, DeviceRole::Laser);
    devices.addPanel(rfid, DeviceRole::Rfid);
    devices.addPanel(base, DeviceRole::Base);
    const QString laser_port = linkOf(*server, sim::SimDevice::Laser);
    const QString rfid_port = linkOf(*server, sim::SimDevice::Rfid);
    const QString base_port = linkOf(*server, sim::SimDevice::Base);

    DeviceDetection detection(devices, {});
    QSignalSpy finished(&detection, &DeviceDetection::finished);
    detection.detect({rfid_port, base_port, laser_port});
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
    QCOMPARE(laser.port(), laser_port);
    QCOMPARE(laser.baudRate(), 115200);  // the rate the URG answered at first (a pty takes any)
    QCOMPARE(base.port(), base_port);
    QCOMPARE(base.baudRate(), 9600);
    QCOMPARE(rfid.port(), rfid_port);  // the one silent port: the reader with no tag in range
    const auto first = finished.at(0).at(0).value<QList<DetectedPort>>();
    QCOMPARE(first.at(0).kind, DetectedKind::Silent);
    QVERIFY(first.at(0).maybe_reader);

    // A connected device's port is listed as in use, not probed from under its driver.
    devices.connectDevice(DeviceRole::Laser, laser_port, 19200);
    QTRY_COMPARE_WITH_TIMEOUT(laser.indicator(), LinkIndicator::Streaming, 20000);
    detection.detect({laser_port, base_port});
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 20000);
    const auto ports = finished.at(1).at(0).value<QList<DetectedPort>>();
    QCOMPARE(ports.size(), 2);
    QCOMPARE(ports[0].port, laser_port);
    QCOMPARE(ports[0].kind, DetectedKind::InUse);
    QCOMPARE(ports[1].kind, DetectedKind::Base);
    QCOMPARE(laser.indicator(), LinkIndicator::Streaming);  // the probe left the laser's link alone
    devices.disconnectAll();
  }
};

QTEST_MAIN(DeviceStatusSimTest)
#include "device_status_sim_test.moc"
