// DeviceController end to end: `slamr sim` on square_8_objects with its drive script, the real drivers,
// the SLAM worker and the tag table, as the workstation wires them (without the window).
#include <QDateTime>
#include <QFile>
#include <QImage>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/workstation/device_controller.h"
#include "app/workstation/export_controller.h"
#include "app/workstation/sim_launcher.h"
#include "app/workstation/world_tags.h"
#include "core/runtime/runtime_types.h"
#include "core/runtime/slam_worker_host.h"
#include "core/slam/estimator_factory.h"
#include "core/types/slam_estimator.h"
#include "widgets/tag_table_model.h"

using namespace slamr;

namespace {

std::size_t knownCells(const GridSnapshot& map) {
  return static_cast<std::size_t>(std::count_if(map.cells.begin(), map.cells.end(),
                                                [](std::uint16_t c) { return c != GridSnapshot::kUnknown; }));
}

// The named tags the estimator has placed.
QStringList placedNamedTags(const TagTableModel& model) {
  QStringList names;
  for (const TagEntry& entry : model.entries())
    if (!entry.name.isEmpty() && entry.has_position) names << entry.name;
  return names;
}

// Exports of a live map read back: the PGM has the map's cells, the YAML sits beside it, the labelled PNG
// loads, and the tag CSV carries a named tag the drive placed.
void exportWhatWasMapped(ExportController& exporter, const QTemporaryDir& out, const QString& named_tag) {
  QTRY_VERIFY_WITH_TIMEOUT(exporter.hasMap(), 10000);
  QSignalSpy finished(&exporter, &ExportController::exportFinished);
  const QString pgm = out.filePath(QStringLiteral("map.pgm"));
  QVERIFY(exporter.exportMapPgmYaml(pgm));
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
  QVERIFY2(finished.at(0).at(1).toBool(), qPrintable(finished.at(0).at(2).toString()));
  const QString png = out.filePath(QStringLiteral("map.png"));
  QVERIFY(exporter.exportMapPng(png, MapPngOptions{}));
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 20000);
  QVERIFY2(finished.at(1).at(1).toBool(), qPrintable(finished.at(1).at(2).toString()));
  const QString csv = out.filePath(QStringLiteral("tags.csv"));
  QVERIFY(exporter.exportTags(csv));
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 3, 20000);
  QVERIFY2(finished.at(2).at(1).toBool(), qPrintable(finished.at(2).at(2).toString()));

  const QImage pgm_image(pgm);
  QVERIFY(!pgm_image.isNull());
  QVERIFY(pgm_image.width() > 10 && pgm_image.height() > 10);
  QVERIFY(QFile::exists(out.filePath(QStringLiteral("map.yaml"))));
  QVERIFY(!QImage(png).isNull());
  QFile tags_file(csv);
  QVERIFY(tags_file.open(QIODevice::ReadOnly));
  QVERIFY2(QString::fromUtf8(tags_file.readAll()).contains(named_tag), qPrintable(named_tag));
}

}  // namespace

class DeviceControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { registerRuntimeMetaTypes(); }

  void parsesTheSimulatorGreeting() {
    SimulatorPorts ports;
    QVERIFY(parseSimulatorLine(QStringLiteral("laser /dev/pts/4\n"), ports));
    QVERIFY(!ports.complete());
    QVERIFY(parseSimulatorLine(QStringLiteral("rfid /dev/pts/5"), ports));
    QVERIFY(!parseSimulatorLine(QStringLiteral("slamr sim: hello"), ports));
    QVERIFY(!parseSimulatorLine(QStringLiteral("base"), ports));
    QVERIFY(parseSimulatorLine(QStringLiteral("base /dev/pts/6"), ports));
    QVERIFY(ports.complete());
    QCOMPARE(ports.laser, QStringLiteral("/dev/pts/4"));
    QCOMPARE(ports.base, QStringLiteral("/dev/pts/6"));
  }

  void rewritesTheOptionalSimulateValue() {
    const QStringList worlds{QStringLiteral("office_loop"), QStringLiteral("square_8_objects")};
    const QString fallback = QStringLiteral("square_8_objects");
    QCOMPARE(normalizeSimulateArgument({"ws", "--simulate", "office_loop", "log.clf"}, worlds, fallback),
             QStringList({"ws", "--simulate=office_loop", "log.clf"}));
    QCOMPARE(normalizeSimulateArgument({"ws", "--simulate", "log.clf"}, worlds, fallback),
             QStringList({"ws", "--simulate=square_8_objects", "log.clf"}));
    QCOMPARE(normalizeSimulateArgument({"ws", "--simulate"}, worlds, fallback),
             QStringList({"ws", "--simulate=square_8_objects"}));
    QCOMPARE(normalizeSimulateArgument({"ws", "--tags", "t.csv"}, worlds, fallback), QStringList({"ws", "--tags", "t.csv"}));
  }

  void preloadsTheWorldsTagNamesWithoutOverridingTheUsers() {
    TagTableModel model;
    QVERIFY(model.addNamedTag(QStringLiteral("0C000621A5"), QStringLiteral("mine")));
    QCOMPARE(preloadWorldTagNames(model, QStringLiteral("square_8_objects")), 7);  // tags 2..8
    QCOMPARE(model.entries()[static_cast<std::size_t>(model.rowOf(QStringLiteral("0C000621A5")))].name,
             QStringLiteral("mine"));
    QCOMPARE(model.entries()[static_cast<std::size_t>(model.rowOf(QStringLiteral("0C000621A6")))].name,
             QStringLiteral("2"));
    QCOMPARE(model.undoStack()->count(), 1);  // only the operator's own add: the world's names are no edit
    QString error;
    QCOMPARE(preloadWorldTagNames(model, QStringLiteral("no_such_world"), &error), -1);
    QVERIFY(!error.isEmpty());
  }

  void mapsDriverStatesForThePanel() {
    QCOMPARE(panelState(devices::DeviceState::Streaming), DeviceState::Connected);
    QCOMPARE(panelState(devices::DeviceState::Error), DeviceState::Error);
    devices::DeviceStatistics statistics;
    statistics.measurements = 12;
    statistics.frames_bad = 3;
    statistics.rate_hz = 9.5;
    DeviceStatus before;
    before.port = QStringLiteral("/dev/pts/9");
    const DeviceStatus after = panelStatus(statistics, before);
    QCOMPARE(after.messages, quint64(12));
    QCOMPARE(after.checksum_errors, quint64(3));
    QCOMPARE(after.message_rate_hz, 9.5);
    QCOMPARE(after.port, before.port);
  }

  // Navigation measures each scan's age on the clock that stamps the laser's scans: connecting the laser hands it
  // (a copy, reading the host's epoch seconds), disconnecting takes it back. No device needs to answer.
  void theLaserClockComesAndGoesWithTheLaser() {
    SlamWorkerHost host(&createSlamEstimator, SlamOptions{});
    DeviceController devices(*host.worker(), {});
    std::vector<ScanClock> clocks;
    connect(&devices, &DeviceController::laserClockChanged, this,
            [&clocks](const ScanClock& clock) { clocks.push_back(clock); });
    QVERIFY(!devices.laserClock());
    devices.connectDevice(DeviceRole::Rfid, QStringLiteral("/dev/slamr-no-such-port-1"), 9600);
    QVERIFY(clocks.empty());  // another device's link: the scans' clock is unchanged
    devices.connectDevice(DeviceRole::Laser, QStringLiteral("/dev/slamr-no-such-port-0"), 115200);
    QCOMPARE(clocks.size(), std::size_t{1});
    QVERIFY(clocks.back());
    const double epoch_s = static_cast<double>(QDateTime::currentMSecsSinceEpoch()) * 1e-3;
    QVERIFY2(std::abs(clocks.back()() - epoch_s) < 5.0, "not the host's clock");
    QVERIFY(devices.laserClock());
    devices.disconnectDevice(DeviceRole::Laser);
    QCOMPARE(clocks.size(), std::size_t{2});
    QVERIFY(!clocks.back());
    QVERIFY(!devices.laserClock());
    devices.disconnectAll();
  }

  // The operator's whole loop: simulate, connect, drive the script, watch the map grow and named tags appear,
  // then export the map and the tag table.
  void simulatedDriveGrowsTheMapAndPlacesNamedTags() {
    if (findSlamrBinary().isEmpty()) QSKIP("the slamr binary is not built beside this test");
    SlamWorkerHost host(&createSlamEstimator, SlamOptions{});
    TagTableModel tags;
    QVERIFY(preloadWorldTagNames(tags, QStringLiteral("square_8_objects")) > 0);
    std::size_t known = 0;
    std::size_t first_known = 0;
    double last_odometry_speed = 0.0;
    QTemporaryDir out;
    QSettings settings(out.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    ExportController exporter(tags, settings, nullptr);
    exporter.connectWorker(*host.worker());
    {
      DeviceController devices(*host.worker(), {});
      connect(host.worker(), &SlamWorker::landmarksUpdated, &tags,
              [&tags](LandmarksPtr l) { if (l) tags.mergeLandmarks(*l); }, Qt::QueuedConnection);
      connect(host.worker(), &SlamWorker::mapUpdated, &tags,
              [&known, &first_known](GridSnapshotPtr map) {
                if (!map) return;
                known = knownCells(*map);
                if (first_known == 0) first_known = known;
              }, Qt::QueuedConnection);
      connect(&devices, &DeviceController::measuredVelocity, &tags,
              [&last_odometry_speed](double v, double) { last_odometry_speed = std::max(last_odometry_speed, v); });
      QSignalSpy started(&devices, &DeviceController::simulationStarted);
      QSignalSpy session(&devices, &DeviceController::sessionStarting);
      host.start();
      SimulationRequest request;
      request.world = QStringLiteral("square_8_objects");
      request.drive = QStringLiteral("square_8_objects");
      request.speed = 3.0;
      devices.startSimulation(request);
      QTRY_COMPARE_WITH_TIMEOUT(started.count(), 1, 20000);
      QCOMPARE(session.count(), 1);  // one reset for all three devices
      QVERIFY(devices.isSimulating());
      QTRY_VERIFY_WITH_TIMEOUT(devices.status(DeviceRole::Laser).state == DeviceState::Connected, 20000);
      QTRY_VERIFY_WITH_TIMEOUT(devices.status(DeviceRole::Base).state == DeviceState::Connected, 20000);
      // Half the lap: several of the world's named tags read and placed, the map grown past the first view.
      QTRY_VERIFY_WITH_TIMEOUT(placedNamedTags(tags).size() >= 3, 90000);
      QTRY_VERIFY_WITH_TIMEOUT(first_known > 0 && known > first_known + 500, 30000);
      QVERIFY(last_odometry_speed > 0.05);  // the drive script moved the base and the pad would show it
      QTRY_VERIFY_WITH_TIMEOUT(devices.status(DeviceRole::Laser).messages > 0, 10000);
      exportWhatWasMapped(exporter, out, placedNamedTags(tags).front());
      if (QTest::currentTestFailed()) return;
      devices.disconnectAll();
      QVERIFY(!devices.isSimulating());
      QVERIFY(!devices.isConnected(DeviceRole::Base));
      QCOMPARE(devices.status(DeviceRole::Laser).state, DeviceState::Disconnected);
    }
    host.stop();
    qInfo("placed named tags %s; known cells %zu -> %zu", qPrintable(placedNamedTags(tags).join(QLatin1Char(' '))),
          first_known, known);
  }

  void teleopCommandsDriveTheSimulatedBase() {
    if (findSlamrBinary().isEmpty()) QSKIP("the slamr binary is not built beside this test");
    SlamWorkerHost host(&createSlamEstimator, SlamOptions{});
    host.start();
    double measured_mps = 0.0;
    {
      DeviceController devices(*host.worker(), {});
      connect(&devices, &DeviceController::measuredVelocity, this, [&measured_mps](double v, double) { measured_mps = v; });
      SimulationRequest request;
      request.world = QStringLiteral("empty_square");
      request.speed = 2.0;
      devices.startSimulation(request);
      QTRY_VERIFY_WITH_TIMEOUT(devices.status(DeviceRole::Base).state == DeviceState::Connected, 20000);
      QCOMPARE(measured_mps, 0.0);  // no drive script: the robot waits
      devices.setVelocity(0.2, 0.0);
      QTRY_VERIFY_WITH_TIMEOUT(measured_mps > 0.1, 20000);
      devices.emergencyStop();
      QTRY_VERIFY_WITH_TIMEOUT(std::abs(measured_mps) < 0.02, 20000);
      devices.disconnectAll();
    }
    host.stop();
  }
};

QTEST_MAIN(DeviceControllerTest)
#include "device_controller_test.moc"
