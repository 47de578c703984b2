// File ▸ Open session, then the robot starts (issue 18): the Workstation the window uses relocalises the run in
// the session's map before anything maps. Localised, it says "localised" and maps on in the session's frame; not
// localised, the operator is asked, Retry looks again, Start new map starts a new session. Never a second copy.
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include "app/workstation/device_controller.h"
#include "app/workstation/testing/session_test_support.h"
#include "core/io/session/session_writer.h"
#include "core/sim/sim_recording.h"
#include "core/sim/world_catalog.h"

namespace slamr {
namespace {

std::vector<Measurement> simulated(const char* world_name, const std::optional<Pose2D>& start, bool turn) {
  auto world = sim::loadWorldByName(world_name);
  if (start) world->start = *start;
  auto script =
      turn ? sim::parseDriveScript("slamr-drive 1\nvel 0 0.5 14\n", "turn") : sim::loadDriveByName(world_name);
  sim::SimRunnerOptions options;
  options.seed = 3;
  return sim::recordDrive(*world, *script, options, 600.0).measurements;
}

bool writeLapSession(const QString& path) {
  auto writer = SessionWriter::create(path.toStdString());
  if (!writer) return false;
  for (const Measurement& m : simulated("semi_rectangular", std::nullopt, false)) {
    if (!(*writer)->append(m)) return false;
  }
  (*writer)->setOptions(SlamOptions{});
  return (*writer)->close().has_value();
}

// The operator's answers, scripted; every question is recorded.
struct Operator {
  QList<RelocalisationChoice> choices;
  QStringList asked;
  SessionPrompts prompts() {
    SessionPrompts p;
    p.unsaved = [](const QString&) { return UnsavedChoice::Discard; };
    p.error = [](const QString&) {};
    p.notLocalised = [this](const QString& why) {
      asked << why;
      return choices.isEmpty() ? RelocalisationChoice::StartNewMap : choices.takeFirst();
    };
    return p;
  }
};

// The session opened and rebuilt, then the devices start: the same path as the window's Connect.
bool openThenStartTheRobot(testing::SessionRig& rig, const QString& path) {
  QSignalSpy opened(rig.sessions, &SessionController::openFinished);
  QSignalSpy rebuilt(rig.sessions, &SessionController::rebuildFinished);
  if (!rig.sessions->open(path) || !opened.wait(30000) || !rebuilt.wait(120000)) return false;
  emit rig.app->devices()->sessionStarting(QStringLiteral("devices"));
  return true;
}

void feedAll(testing::SessionRig& rig, const std::vector<Measurement>& measurements) {
  for (const Measurement& m : measurements) {
    while (rig.host->worker()->stats().queued > 2000) QTest::qWait(1);
    rig.feed(m);
  }
  // All of it processed before the test looks: the decision never depends on how far the worker had got.
  QMetaObject::invokeMethod(rig.host->worker(), &SlamWorker::finishInput, Qt::BlockingQueuedConnection);
}

}  // namespace

class RelocalisationFlowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void aRobotStartedElsewhereIsLocalisedBeforeMappingGoesOn() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lap.slamr");
    QVERIFY(writeLapSession(path));
    Operator op;
    testing::SessionRig rig(dir.filePath("live"), op.prompts());
    QVERIFY(rig.sessions->start());
    QSignalSpy started(rig.app.get(), &Workstation::relocalisationStarted);
    QSignalSpy finished(rig.app.get(), &Workstation::relocalisationFinished);
    QVERIFY(openThenStartTheRobot(rig, path));
    QCOMPARE(started.count(), 1);
    feedAll(rig, simulated("semi_rectangular", Pose2D{2.9, 1.6, 2.0}, true));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 120000);
    QVERIFY2(finished[0][0].toBool(), qPrintable(finished[0][1].toString()));
    QVERIFY(finished[0][1].toString().startsWith("localised (score"));
    QVERIFY(op.asked.isEmpty());
    QVERIFY(rig.sessions->hasMeasurements());  // the same session goes on
  }

  void aRobotInAnotherRoomIsRefusedThenRetriedThenANewMapIsStarted() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lap.slamr");
    QVERIFY(writeLapSession(path));
    Operator op;
    op.choices = {RelocalisationChoice::Retry, RelocalisationChoice::StartNewMap};
    testing::SessionRig rig(dir.filePath("live"), op.prompts());
    QVERIFY(rig.sessions->start());
    QSignalSpy started(rig.app.get(), &Workstation::relocalisationStarted);
    QSignalSpy finished(rig.app.get(), &Workstation::relocalisationFinished);
    QSignalSpy cleared(rig.sessions, &SessionController::cleared);
    QVERIFY(openThenStartTheRobot(rig, path));
    const std::vector<Measurement> elsewhere = simulated("square_8_objects", std::nullopt, true);
    feedAll(rig, elsewhere);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 120000);
    QVERIFY(!finished[0][0].toBool());
    QCOMPARE(op.asked.size(), 1);
    QVERIFY2(op.asked[0].startsWith("not localised"), qPrintable(op.asked[0]));
    QCOMPARE(started.count(), 2);  // Retry
    feedAll(rig, elsewhere);       // the same again, later: still not this map
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 120000);
    QCOMPARE(op.asked.size(), 2);
    QTRY_COMPARE_WITH_TIMEOUT(cleared.count(), 1, 30000);  // Start new map: a new, empty session
    QVERIFY(!rig.sessions->hasMeasurements());
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::RelocalisationFlowTest)
#include "relocalisation_flow_test.moc"
