// NavigationController without a window or devices: a synthetic room and scans go in as the SLAM worker would
// send them, and what comes out is what the base would be told. Cancel and the emergency stop send a zero at
// once, and nothing the navigator still had in flight for the old goal reaches the base afterwards.
#include <QSignalSpy>
#include <QTest>

#include <atomic>

#include "app/workstation/navigation_controller.h"
#include "app/workstation/testing/navigation_test_util.h"
#include "widgets/tag_table_model.h"

namespace slamr {

using namespace slamr::testing;

class NavigationControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void aPointGoalDrivesTheBase() {
    NavigationController navigation(nullptr, {});
    QSignalSpy commands(&navigation, &NavigationController::velocityCommanded);
    navigation.onMap(navigationRoomMap());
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
    navigation.onMap(navigationRoomMap());
    navigation.goTo(1.5, 0.0);
    double time_s = 100.0;
    QVERIFY(feedUntilMoving(navigation, commands, time_s));
    // A command the navigator sent for a scan before the operator cancels, not yet delivered: it must not move
    // the robot after the zero.
    postRoomScan(navigation, time_s += 0.1);
    navigation.waitForWorker();
    const qsizetype before = commands.count();
    navigation.cancel();
    QCOMPARE(commands.count(), before + 1);  // the zero goes out before cancel() returns
    QVERIFY(!isMotion(commands.last()));
    QCOMPARE(stateOf(navigation), QStringLiteral("idle"));
    QCOMPARE(reasonOf(navigation), QStringLiteral("cancelled"));
    for (int i = 0; i < 10; ++i) postRoomScan(navigation, time_s += 0.1);
    QTest::qWait(200);
    for (qsizetype i = before; i < commands.count(); ++i) QVERIFY2(!isMotion(commands.at(i)), "moved after cancel");
    QCOMPARE(stateOf(navigation), QStringLiteral("idle"));
  }

  void emergencyStopMidPathStopsTheBaseAndAsksForItsEmergencyStop() {
    NavigationController navigation(nullptr, {});
    QSignalSpy commands(&navigation, &NavigationController::velocityCommanded);
    QSignalSpy estops(&navigation, &NavigationController::emergencyStopRequested);
    navigation.onMap(navigationRoomMap());
    navigation.goTo(1.5, 0.0);
    double time_s = 100.0;
    QVERIFY(feedUntilMoving(navigation, commands, time_s));
    postRoomScan(navigation, time_s += 0.1);
    navigation.waitForWorker();
    const qsizetype before = commands.count();
    navigation.emergencyStop();
    QCOMPARE(estops.count(), 1);
    QVERIFY(commands.count() > before);
    QVERIFY(!isMotion(commands.last()));
    QCOMPARE(stateOf(navigation), QStringLiteral("failed"));
    QCOMPARE(reasonOf(navigation), QStringLiteral("emergency stop"));
    for (int i = 0; i < 10; ++i) postRoomScan(navigation, time_s += 0.1);
    QTest::qWait(200);
    for (qsizetype i = before; i < commands.count(); ++i) QVERIFY2(!isMotion(commands.at(i)), "moved after the stop");
  }

  // The laser's clock given to the controller reaches the navigator's thread: each step there measures its scan's
  // age on it, and a scan 0.8 s old (past max_scan_age_s) moves nothing but the heading.
  void aScanClockMakesAnOldScanStopTranslation() {
    std::atomic<double> now_s{0.0};  // read on the navigator's thread
    NavigationController navigation(nullptr, {});
    navigation.setScanClock([&now_s] { return now_s.load(); });
    QSignalSpy commands(&navigation, &NavigationController::velocityCommanded);
    navigation.onMap(navigationRoomMap());
    navigation.goTo(1.5, 0.0);
    for (double time_s = 100.0; time_s < 102.0; time_s += 0.1) {
      now_s = time_s + 0.8;
      postRoomScan(navigation, time_s);
      navigation.waitForWorker();  // each scan stepped with the clock at its age
    }
    QTRY_VERIFY(navigation.status().scan_age_s.has_value());
    QCOMPARE(qRound(*navigation.status().scan_age_s * 1000.0), 800);
    QVERIFY(navigation.status().safety_limited);
    for (const QList<QVariant>& command : commands) QCOMPARE(command.at(0).toDouble(), 0.0);
  }

  void aTagNotReadYetFailsWithItsReason() {
    TagTableModel tags;
    QVERIFY(tags.addNamedTag(QStringLiteral("0C000621A5"), QStringLiteral("planta")));
    NavigationController navigation(&tags, {});
    navigation.onMap(navigationRoomMap());
    navigation.goToTag(QStringLiteral("0C000621A5"));
    QVERIFY(navigation.status().goal == nav::NavGoal::Kind::Tag);
    QCOMPARE(navigation.status().label, QStringLiteral("planta"));
    double time_s = 100.0;
    postRoomScan(navigation, time_s);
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
