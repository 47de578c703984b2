// File ▸ Open session, then the robot starts (issue 18): the Workstation the window uses relocalises the run in
// the session's map before anything maps. Localised, it says "localised" and maps on in the session's frame; not
// localised, the operator is asked, Retry looks again, Start a new map starts a new session. Never a second copy.
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include "app/workstation/device_controller.h"
#include "app/workstation/testing/session_test_support.h"
#include "core/io/session/session_reader.h"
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

// The robot's start in the saved session's frame (the lap's estimator starts at the world's start pose).
Pose2D inLapFrame(const Pose2D& world_pose) {
  return sim::loadWorldByName("semi_rectangular")->start.inverse() * world_pose;
}

double distance_m(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

// Save As, then read the copy back (what a later File ▸ Open sees).
std::optional<SessionData> savedCopy(testing::SessionRig& rig, const QString& path) {
  QSignalSpy saved(rig.sessions, &SessionController::saveFinished);
  if (!rig.sessions->saveAs(path) || !saved.wait(30000) || !saved[0][1].toBool()) return std::nullopt;
  auto data = SessionReader::open(path.toStdString());
  if (!data) return std::nullopt;
  return std::move(*data);
}

std::size_t writeLapSession(const QString& path) {
  auto writer = SessionWriter::create(path.toStdString());
  if (!writer) return 0;
  const std::vector<Measurement> lap = simulated("semi_rectangular", std::nullopt, false);
  for (const Measurement& m : lap) {
    if (!(*writer)->append(m)) return 0;
  }
  (*writer)->setOptions(SlamOptions{});
  return (*writer)->close() ? lap.size() : 0;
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

// The saved session opened again in a fresh workstation: true when its rebuild gives back the trajectory the live
// session stored ("same within 1 mm"), every stored pose compared.
bool reopensAsItWasMapped(const QString& autosave_dir, const QString& path, std::size_t stored_poses) {
  Operator none;
  testing::SessionRig rig(autosave_dir, none.prompts());
  if (!rig.sessions->start()) return false;
  QSignalSpy checked(rig.sessions, &SessionController::rebuildChecked);
  QSignalSpy opened(rig.sessions, &SessionController::openFinished);
  if (!rig.sessions->open(path) || !opened.wait(30000) || !checked.wait(180000)) return false;
  qInfo("rebuild: same %d, %.6f m, %.6f rad, %llu poses (stored %zu)", checked[0][0].toBool(), checked[0][1].toDouble(),
        checked[0][2].toDouble(), checked[0][3].toULongLong(), stored_poses);
  return checked[0][0].toBool() && checked[0][3].toULongLong() == stored_poses;
}

}  // namespace

class RelocalisationFlowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void aRobotStartedElsewhereIsLocalisedBeforeMappingGoesOn() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lap.slamr");
    const std::size_t lap = writeLapSession(path);
    QVERIFY(lap > 0);
    Operator op;
    testing::SessionRig rig(dir.filePath("live"), op.prompts());
    QVERIFY(rig.sessions->start());
    QSignalSpy started(rig.app.get(), &Workstation::relocalisationStarted);
    QSignalSpy finished(rig.app.get(), &Workstation::relocalisationFinished);
    QSignalSpy poses(rig.host->worker(), &SlamWorker::poseUpdated);
    QVERIFY(openThenStartTheRobot(rig, path));
    QCOMPARE(started.count(), 1);
    const qsizetype rebuilt_poses = poses.count();  // the lap's, all mapped before the search began
    const Pose2D start{2.9, 1.6, 2.0};
    feedAll(rig, simulated("semi_rectangular", start, true));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 120000);
    QVERIFY2(finished[0][0].toBool(), qPrintable(finished[0][1].toString()));
    QVERIFY(finished[0][1].toString().startsWith("localised (score"));
    QVERIFY(op.asked.isEmpty());
    // Not a second copy: the run is mapped on in the lap's frame, where the robot really stood, not from the origin.
    QVERIFY(poses.count() > rebuilt_poses + 50);
    const Pose2D last = poses.last()[1].value<Pose2D>();
    QVERIFY2(distance_m(last, inLapFrame(start)) < 0.15, qPrintable(QString("%1 %2").arg(last.x_m).arg(last.y_m)));
    // The session records where the run joined the map (format v3), after the lap's rows.
    const auto saved = savedCopy(rig, dir.filePath("continued.slamr"));
    QVERIFY(saved);
    QCOMPARE(saved->relocalisations.size(), std::size_t{1});
    const RelocalisationRecord& record = saved->relocalisations[0];
    QCOMPARE(record.first_measurement, std::uint64_t{lap});
    QVERIFY(saved->measurements.size() > lap);
    QVERIFY2(distance_m(record.start_map, inLapFrame(start)) < 0.15,
             qPrintable(QString("%1 %2").arg(record.start_map.x_m).arg(record.start_map.y_m)));
    QCOMPARE(record.score, finished[0][2].toDouble());
    QCOMPARE(record.run_first_measurement, std::optional<std::uint64_t>{lap});  // (v4) no Retry: the same row
  }

  // Reopened, the continued session is rebuilt as it was mapped: the second run from where it was localised (far
  // from where the lap ended), not from the lap's end (issue 18).
  void aContinuedSessionReopensAsItWasMapped() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lap.slamr");
    QVERIFY(writeLapSession(path));
    Operator op;
    std::optional<SessionData> saved;
    {
      testing::SessionRig rig(dir.filePath("live"), op.prompts());
      QVERIFY(rig.sessions->start());
      QSignalSpy finished(rig.app.get(), &Workstation::relocalisationFinished);
      QVERIFY(openThenStartTheRobot(rig, path));
      feedAll(rig, simulated("semi_rectangular", Pose2D{2.9, 1.6, 2.0}, true));
      QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 120000);
      QVERIFY(finished[0][0].toBool());
      saved = savedCopy(rig, dir.filePath("continued.slamr"));
      QVERIFY(saved && saved->relocalisations.size() == 1 && !saved->trajectory.empty());
    }
    QVERIFY(reopensAsItWasMapped(dir.filePath("reopen"), dir.filePath("continued.slamr"), saved->trajectory.size()));
  }

  // After a Retry, what the run recorded before it was localised was never mapped (format v4 says from which row):
  // the rebuild leaves it out too.
  void aSessionContinuedAfterARetryReopensAsItWasMapped() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lap.slamr");
    const std::size_t lap = writeLapSession(path);
    QVERIFY(lap > 0);
    Operator op;
    op.choices = {RelocalisationChoice::Retry};
    std::optional<SessionData> saved;
    {
      testing::SessionRig rig(dir.filePath("live"), op.prompts());
      QVERIFY(rig.sessions->start());
      QSignalSpy finished(rig.app.get(), &Workstation::relocalisationFinished);
      QVERIFY(openThenStartTheRobot(rig, path));
      const std::vector<Measurement> elsewhere = simulated("square_8_objects", std::nullopt, true);
      feedAll(rig, elsewhere);
      QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 120000);
      QVERIFY(!finished[0][0].toBool());  // refused; the operator chose Retry
      feedAll(rig, simulated("semi_rectangular", Pose2D{2.9, 1.6, 2.0}, true));
      QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 120000);
      QVERIFY(finished[1][0].toBool());
      saved = savedCopy(rig, dir.filePath("retried.slamr"));
      QVERIFY(saved && saved->relocalisations.size() == 1 && !saved->trajectory.empty());
      const RelocalisationRecord& record = saved->relocalisations[0];
      QCOMPARE(record.run_first_measurement, std::optional<std::uint64_t>{lap});
      QCOMPARE(record.first_measurement, std::uint64_t{lap + elsewhere.size()});
    }
    QVERIFY(reopensAsItWasMapped(dir.filePath("reopen"), dir.filePath("retried.slamr"), saved->trajectory.size()));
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
    QSignalSpy poses(rig.host->worker(), &SlamWorker::poseUpdated);
    QVERIFY(openThenStartTheRobot(rig, path));
    const qsizetype rebuilt_poses = poses.count();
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
    QCOMPARE(poses.count(), rebuilt_poses);  // nothing of the other room was mapped into this one, silently or not
    QTRY_COMPARE_WITH_TIMEOUT(cleared.count(), 1, 30000);  // Start a new map: a new, empty session
    QVERIFY(!rig.sessions->hasMeasurements());
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::RelocalisationFlowTest)
#include "relocalisation_flow_test.moc"
