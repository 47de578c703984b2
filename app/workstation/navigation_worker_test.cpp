// NavigationWorker on the test's thread with the test's own scan clock (issue 17): each step measures how old its
// scan is, from the scan's stamp to the clock's now at the step, so a scan older than the safety layer's limit
// lets the robot turn but never translate, a fresh one drives, and the status carries the age. No sleeps: the
// step the worker posts itself is delivered by sendPostedEvents.
#include <QCoreApplication>
#include <QTest>

#include <vector>

#include "app/workstation/navigation_text.h"
#include "app/workstation/navigation_worker.h"
#include "app/workstation/testing/navigation_test_util.h"

namespace slamr {

using namespace slamr::testing;

namespace {

// A worker heading for (1.5, 0) m in the room, what it commands and reports, and the clock it reads.
struct WorkerRig {
  NavigationWorker worker;
  double now_s = 0.0;  // the scan clock's reading
  std::vector<nav::VelocityCommand> commands;
  std::vector<NavigationStatus> statuses;

  WorkerRig() {
    QObject::connect(&worker, &NavigationWorker::velocityCommanded, [this](quint64, double v, double w) {
      commands.push_back({v, w});
    });
    QObject::connect(&worker, &NavigationWorker::statusChanged,
                     [this](quint64, const NavigationStatus& s) { statuses.push_back(s); });
    worker.onMap(navigationRoomMap());
    worker.setGoal(nav::NavGoal::point(1.5, 0.0), 1);
  }
  void useClock() {
    worker.setScanClock([this] { return now_s; });
  }
  // A scan stamped stamp_s reaches the worker when the clock reads delivered_s; its step runs at stepped_s.
  void feed(double stamp_s, double delivered_s, double stepped_s) {
    now_s = delivered_s;
    worker.onScan(roomScan(stamp_s), roomScanUpdate(stamp_s));
    now_s = stepped_s;
    QCoreApplication::sendPostedEvents(&worker);  // the step onScan posted
  }
  // Ten scans a second, each aged age_s at its step.
  void feedAged(int scans, double age_s) {
    for (int i = 0; i < scans; ++i) {
      const double stamp_s = 100.0 + 0.1 * i;
      feed(stamp_s, stamp_s + age_s, stamp_s + age_s);
    }
  }
  bool translated() const {
    for (const nav::VelocityCommand& c : commands)
      if (c.linear_mps != 0.0) return true;
    return false;
  }
};

}  // namespace

class NavigationWorkerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { registerNavigationMetaTypes(); }

  // 0.8 s old, past max_scan_age_s (0.5 s): no evidence of free space, so no translation, however long it goes on
  // (the laser-stopped recovery backs off blind only on a fresh scan).
  void aScanOlderThanTheLimitOnlyLetsTheRobotTurn() {
    WorkerRig rig;
    rig.useClock();
    rig.feedAged(30, 0.8);
    QVERIFY(!rig.statuses.empty());
    QVERIFY2(!rig.translated(), "translated on a scan 0.8 s old");
    bool limited = false;
    for (const NavigationStatus& s : rig.statuses) limited = limited || s.safety_limited;
    QVERIFY2(limited, "the safety layer never said it held the robot");
    const NavigationStatus& last = rig.statuses.back();
    QVERIFY(last.active());
    QVERIFY(last.scan_age_s.has_value());
    QCOMPARE(qRound(*last.scan_age_s * 1000.0), 800);
  }

  void aFreshScanDrivesAndTheStatusLineShowsItsAge() {
    WorkerRig rig;
    rig.useClock();
    rig.feedAged(30, 0.04);
    QVERIFY2(rig.translated(), "never drove on a scan 40 ms old");
    const NavigationStatus& last = rig.statuses.back();
    QVERIFY(last.scan_age_s.has_value());
    QCOMPARE(qRound(*last.scan_age_s * 1000.0), 40);
    const QString line = navigationStatusText(last);
    QVERIFY2(line.endsWith(QStringLiteral(", scan 40 ms")), qPrintable(line));
  }

  // The age runs to the step, not to the scan's arrival: a scan fresh when it reached the worker but stepped on
  // 0.8 s later (the navigator's thread busy planning) is old.
  void theAgeIsTakenAtTheStepNotAtArrival() {
    WorkerRig rig;
    rig.useClock();
    for (int i = 0; i < 30; ++i) {
      const double stamp_s = 100.0 + 0.1 * i;
      rig.feed(stamp_s, stamp_s + 0.01, stamp_s + 0.8);
    }
    QVERIFY2(!rig.translated(), "translated on a scan that waited 0.8 s for its step");
    QCOMPARE(qRound(*rig.statuses.back().scan_age_s * 1000.0), 800);
  }

  // No clock (a replay's log times, no laser): the scan is taken as of its own time, and no age is shown.
  void withoutAClockTheScanIsAsOfItsOwnTime() {
    WorkerRig rig;
    rig.feedAged(30, 0.8);
    QVERIFY(rig.translated());
    QVERIFY(!rig.statuses.back().scan_age_s.has_value());
    QVERIFY(!navigationStatusText(rig.statuses.back()).contains(QStringLiteral("scan")));
  }
};

}  // namespace slamr

QTEST_GUILESS_MAIN(slamr::NavigationWorkerTest)
#include "navigation_worker_test.moc"
