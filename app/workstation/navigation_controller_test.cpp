// NavigationController without a window or devices: a synthetic room and scans go in as the SLAM worker would
// send them, and what comes out is what the base would be told. Cancel and the emergency stop send a zero at
// once, and nothing the navigator still had in flight for the old goal reaches the base afterwards.
#include <QSignalSpy>
#include <QTest>

#include <memory>
#include <vector>

#include "app/workstation/navigation_controller.h"
#include "core/nav/testing/fake_scan.h"
#include "core/nav/testing/synthetic_grid.h"
#include "widgets/tag_table_model.h"

namespace slamr {
namespace {

using nav::testing::Segment;

// A 5 m x 5 m room centred on the origin, known and free inside: the map and the walls the laser sees.
GridSnapshotPtr roomMap() {
  GridSnapshot grid = nav::testing::makeGrid(100, 100, 0.05);
  grid.origin_x_m = -2.5;
  grid.origin_y_m = -2.5;
  nav::testing::paintBorderWalls(grid);
  return std::make_shared<const GridSnapshot>(std::move(grid));
}

const std::vector<Segment> kRoomWalls = {
    {-2.45, -2.45, 2.45, -2.45}, {2.45, -2.45, 2.45, 2.45}, {2.45, 2.45, -2.45, 2.45}, {-2.45, 2.45, -2.45, -2.45}};

// The robot standing at the origin facing +x: one scan as the worker posts it.
void postScan(NavigationController& navigation, double time_s) {
  auto scan = std::make_shared<const LaserScan>(nav::testing::fakeScan({}, kRoomWalls, time_s));
  ScanUpdate update;
  update.time_s = time_s;
  navigation.onScan(scan, update);
}

// The state as the navigator names it ("idle", "following", "failed"...), which QCOMPARE can print.
QString stateOf(const NavigationController& navigation) {
  return QString::fromUtf8(nav::toString(navigation.status().state).data());
}
QString reasonOf(const NavigationController& navigation) { return QString::fromStdString(navigation.status().reason); }

bool moving(const QList<QVariant>& command) { return command.at(0).toDouble() != 0.0 || command.at(1).toDouble() != 0.0; }

// Scans at 10 Hz (data time) until the navigator commands motion; false if it never does.
bool feedUntilMoving(NavigationController& navigation, QSignalSpy& commands, double& time_s) {
  for (int i = 0; i < 40; ++i) {
    postScan(navigation, time_s += 0.1);
    QTest::qWait(20);  // let the navigator's thread step; the count below is what the test checks
    for (const QList<QVariant>& command : commands)
      if (moving(command)) return true;
  }
  return false;
}

}  // namespace

class NavigationControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void aPointGoalDrivesTheBase() {
    NavigationController navigation(nullptr, {});
    QSignalSpy commands(&navigation, &NavigationController::velocityCommanded);
    navigation.onMap(roomMap());
    navigation.goTo(1.5, 0.0);
    QVERIFY(navigation.isActive());
    double time_s = 100.0;
    QVERIFY(feedUntilMoving(navigation, commands, time_s));
    QTRY_VERIFY(stateOf(navigation) == QStringLiteral("following"));
    QVERIFY(navigation.status().path_m.size() >= 2);
    QVERIFY(navigation.status().remaining_m > 1.0);
  }

  void cancelMidPathStopsTheBaseAndDropsWhatWasInFlight() {
    NavigationController navigation(nullptr, {});
    QSignalSpy commands(&navigation, &NavigationController::velocityCommanded);
    navigation.onMap(roomMap());
    navigation.goTo(1.5, 0.0);
    double time_s = 100.0;
    QVERIFY(feedUntilMoving(navigation, commands, time_s));
    // A command the navigator sent for a scan before the operator cancels, not yet delivered: it must not move
    // the robot after the zero.
    postScan(navigation, time_s += 0.1);
    navigation.waitForWorker();
    const qsizetype before = commands.count();
    navigation.cancel();
    QCOMPARE(commands.count(), before + 1);  // the zero goes out before cancel() returns
    QVERIFY(!moving(commands.last()));
    QCOMPARE(stateOf(navigation), QStringLiteral("idle"));
    QCOMPARE(reasonOf(navigation), QStringLiteral("cancelled"));
    for (int i = 0; i < 10; ++i) postScan(navigation, time_s += 0.1);
    QTest::qWait(200);
    for (qsizetype i = before; i < commands.count(); ++i) QVERIFY2(!moving(commands.at(i)), "moved after cancel");
    QCOMPARE(stateOf(navigation), QStringLiteral("idle"));
  }

  void emergencyStopMidPathStopsTheBaseAndAsksForItsEmergencyStop() {
    NavigationController navigation(nullptr, {});
    QSignalSpy commands(&navigation, &NavigationController::velocityCommanded);
    QSignalSpy estops(&navigation, &NavigationController::emergencyStopRequested);
    navigation.onMap(roomMap());
    navigation.goTo(1.5, 0.0);
    double time_s = 100.0;
    QVERIFY(feedUntilMoving(navigation, commands, time_s));
    postScan(navigation, time_s += 0.1);
    navigation.waitForWorker();
    const qsizetype before = commands.count();
    navigation.emergencyStop();
    QCOMPARE(estops.count(), 1);
    QVERIFY(commands.count() > before);
    QVERIFY(!moving(commands.last()));
    QCOMPARE(stateOf(navigation), QStringLiteral("failed"));
    QCOMPARE(reasonOf(navigation), QStringLiteral("emergency stop"));
    for (int i = 0; i < 10; ++i) postScan(navigation, time_s += 0.1);
    QTest::qWait(200);
    for (qsizetype i = before; i < commands.count(); ++i) QVERIFY2(!moving(commands.at(i)), "moved after the stop");
  }

  void aTagNotReadYetFailsWithItsReason() {
    TagTableModel tags;
    QVERIFY(tags.addNamedTag(QStringLiteral("0C000621A5"), QStringLiteral("planta")));
    NavigationController navigation(&tags, {});
    navigation.onMap(roomMap());
    navigation.goToTag(QStringLiteral("0C000621A5"));
    QVERIFY(navigation.status().goal == nav::NavGoal::Kind::Tag);
    QCOMPARE(navigation.status().label, QStringLiteral("planta"));
    double time_s = 100.0;
    postScan(navigation, time_s);
    QTRY_COMPARE(stateOf(navigation), QStringLiteral("failed"));
    QCOMPARE(reasonOf(navigation), QStringLiteral("tag not on the map yet: planta"));
  }

  void aGoalWithoutABaseIsRefused() {
    NavigationController navigation(nullptr, {});
    navigation.setBaseCheck([] { return false; });
    QSignalSpy statuses(&navigation, &NavigationController::statusChanged);
    navigation.explore();
    QVERIFY(!navigation.isActive());
    QCOMPARE(statuses.count(), 0);
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::NavigationControllerTest)
#include "navigation_controller_test.moc"
