// The workstation's path to relocalisation (SlamWorker::beginRelocalisation): the worker holds a saved lap of the
// semi-rectangular room, a run that starts elsewhere is relocalised on the worker's thread and then mapped on from the
// pose found; a run in another room is refused, said so, and nothing of it is mapped (no second copy).
#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <cmath>

#include "core/runtime/slam_worker_host.h"
#include "core/sim/sim_recording.h"
#include "core/sim/world_catalog.h"
#include "core/slam/estimator_factory.h"

namespace slamr {
namespace {

sim::SimRecording recordIn(const char* world_name, const std::optional<Pose2D>& start, const char* script_text) {
  auto world = sim::loadWorldByName(world_name);
  if (start) world->start = *start;
  auto script = script_text ? sim::parseDriveScript(script_text, "turn") : sim::loadDriveByName(world_name);
  sim::SimRunnerOptions options;
  options.seed = 3;
  return sim::recordDrive(*world, *script, options, 600.0);
}

void feed(SlamWorker& worker, const std::vector<Measurement>& measurements) {
  for (const Measurement& m : measurements) {
    while (worker.stats().queued > 2000) QThread::msleep(1);  // never let the bound drop one
    worker.submit(m);
  }
  QMetaObject::invokeMethod(&worker, &SlamWorker::finishInput, Qt::BlockingQueuedConnection);
}

constexpr const char* kTurn = "slamr-drive 1\nvel 0 0.5 14\n";

}  // namespace

class WorkerRelocalisationTest : public QObject {
  Q_OBJECT

 private slots:
  void aRunStartedElsewhereIsLocalisedThenMappedOn() {
    SlamWorkerHost host(&createSlamEstimator, SlamOptions{});
    host.start();
    const sim::World world = *sim::loadWorldByName("semi_rectangular");
    feed(*host.worker(), recordIn("semi_rectangular", std::nullopt, nullptr).measurements);
    QSignalSpy decided(host.worker(), &SlamWorker::relocalisationFinished);
    QSignalSpy poses(host.worker(), &SlamWorker::poseUpdated);
    host.worker()->beginRelocalisationAndWait();
    const Pose2D start{2.9, 1.6, 2.0};
    feed(*host.worker(), recordIn("semi_rectangular", start, kTurn).measurements);
    QCoreApplication::processEvents();
    QCOMPARE(decided.count(), 1);
    QVERIFY2(decided[0][0].toBool(), qPrintable(decided[0][1].toString()));
    QVERIFY2(decided[0][1].toString().startsWith("localised (score"), qPrintable(decided[0][1].toString()));
    QVERIFY(poses.count() > 50);  // the held run was mapped once localised
    const Pose2D last = poses.last()[1].value<Pose2D>();
    const Pose2D truth = world.start.inverse() * start;
    QVERIFY2(std::hypot(last.x_m - truth.x_m, last.y_m - truth.y_m) < 0.15,
             qPrintable(QString("%1 %2 against %3 %4").arg(last.x_m).arg(last.y_m).arg(truth.x_m).arg(truth.y_m)));
    host.stop();
  }

  // An opened session's rebuild may still be queued when the robot starts: the search waits for all of it.
  void whatWasQueuedBeforeIsMappedBeforeTheSearch() {
    SlamWorkerHost host(&createSlamEstimator, SlamOptions{});
    host.start();
    for (const Measurement& m : recordIn("semi_rectangular", std::nullopt, nullptr).measurements) {
      host.worker()->submit(m);  // the queue holds the whole lap: never more than its bound
    }
    QMetaObject::invokeMethod(host.worker(), &SlamWorker::finishWhenIdle, Qt::QueuedConnection);
    QSignalSpy decided(host.worker(), &SlamWorker::relocalisationFinished);
    host.worker()->beginRelocalisationAndWait();
    feed(*host.worker(), recordIn("semi_rectangular", Pose2D{2.9, 1.6, 2.0}, kTurn).measurements);
    QCoreApplication::processEvents();
    QCOMPARE(decided.count(), 1);
    QVERIFY2(decided[0][0].toBool(), qPrintable(decided[0][1].toString()));
    host.stop();
  }

  void aRunInAnotherRoomIsRefusedAndNotMapped() {
    SlamWorkerHost host(&createSlamEstimator, SlamOptions{});
    host.start();
    feed(*host.worker(), recordIn("semi_rectangular", std::nullopt, nullptr).measurements);
    QSignalSpy decided(host.worker(), &SlamWorker::relocalisationFinished);
    QSignalSpy poses(host.worker(), &SlamWorker::poseUpdated);
    host.worker()->beginRelocalisationAndWait();
    feed(*host.worker(), recordIn("square_8_objects", std::nullopt, kTurn).measurements);
    QCoreApplication::processEvents();
    QCOMPARE(decided.count(), 1);
    QVERIFY(!decided[0][0].toBool());
    QVERIFY2(decided[0][1].toString().startsWith("not localised"), qPrintable(decided[0][1].toString()));
    QCOMPARE(poses.count(), 0);
    host.stop();
  }
};

}  // namespace slamr

QTEST_GUILESS_MAIN(slamr::WorkerRelocalisationTest)
#include "worker_relocalisation_test.moc"
