// The operator's path and the offline path on the same data (issue 14): a live simulated run through the ptys,
// the real drivers and the workstation's worker; the rebuild of the session it stored, through the same worker;
// and `slamr map` of the log it recorded. All three must agree within 1 mm and 0.05 degrees at every pose.
#include <QCoreApplication>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "app/slamr/live_job.h"
#include "app/slamr/map_job.h"
#include "core/eval/trajectory_compare.h"
#include "core/eval/trajectory_error.h"
#include "core/io/session/session_reader.h"
#include "core/runtime/slam_worker_host.h"
#include "core/slam/estimator_factory.h"

namespace slamr {
namespace {

std::vector<std::pair<double, Pose2D>> pairs(const std::vector<TimedPose>& t) {
  std::vector<std::pair<double, Pose2D>> out;
  for (const TimedPose& p : t) out.emplace_back(p.time_s, p.pose);
  return out;
}

std::vector<std::pair<double, Pose2D>> pairs(const TrajectoryPtr& t) {
  std::vector<std::pair<double, Pose2D>> out;
  if (t) for (const TrajectoryPoint& p : *t) out.emplace_back(p.time_s, p.pose);
  return out;
}

// The session rebuild: the stored measurements, in their stored order, through a fresh worker (as
// SessionController does through LogReplay), then the end of the input.
TrajectoryPtr rebuildThroughTheWorker(const SessionData& session) {
  SlamWorkerHost host(&createSlamEstimator, session.options);
  TrajectoryPtr last;
  QObject context;
  QObject::connect(host.worker(), &SlamWorker::trajectoryUpdated, &context, [&](TrajectoryPtr t) { last = t; });
  host.start();
  for (const Measurement& m : session.measurements) {
    while (host.worker()->stats().queued > 2000) QThread::msleep(1);  // never let the bound drop one
    host.worker()->submit(m);
  }
  QMetaObject::invokeMethod(host.worker(), &SlamWorker::finishInput, Qt::BlockingQueuedConnection);
  QCoreApplication::sendPostedEvents(&context);
  host.stop();
  return last;
}

std::string describe(const TrajectoryDifference& d) {
  return std::to_string(d.matched) + " poses, worst " + std::to_string(d.max_position_m * 1000.0) + " mm, " +
         std::to_string(d.max_heading_rad * 180.0 / 3.14159265358979) + " deg";
}

}  // namespace

class LiveAgreementTest : public QObject {
  Q_OBJECT

 private slots:
  void liveRebuildAndOfflineAgreeAtEveryPose() {
    QTemporaryDir dir;
    cli::LiveOptions options;
    options.world = "semi_rectangular";
    options.drive = "semi_rectangular";  // two 2 rad/s U-turns: where pairing by arrival went wrong
    auto live = cli::runLive(options);
    QVERIFY2(live.has_value(), live ? "" : live.error().message.c_str());
    QCOMPARE(live->worker.dropped, std::uint64_t{0});
    QVERIFY(live->trajectory.size() > 80);
    const std::string out = dir.path().toStdString();
    QVERIFY(cli::writeLiveOutputs(out, *live, options.slam).has_value());

    auto session = SessionReader::open(out + "/session.slamr");
    QVERIFY2(session.has_value(), session ? "" : session.error().message.c_str());
    const TrajectoryDifference stored = compareByTime(pairs(live->trajectory), pairs(session->trajectory));
    QCOMPARE(stored.matched, live->trajectory.size());
    const TrajectoryDifference rebuilt = compareByTime(pairs(live->trajectory), pairs(rebuildThroughTheWorker(*session)));
    QVERIFY2(rebuilt.matched == live->trajectory.size(), describe(rebuilt).c_str());
    QVERIFY2(rebuilt.within(kSameRunPosition_m, kSameRunHeading_rad), describe(rebuilt).c_str());

    cli::MapJobOptions map_options;
    map_options.slam = options.slam;
    auto offline = cli::runMapJob(out + "/recording.clf", map_options, {}, {});
    QVERIFY2(offline.has_value(), offline ? "" : offline.error().message.c_str());
    const TrajectoryDifference mapped = compareByTime(pairs(live->trajectory), pairs(offline->trajectory));
    QVERIFY2(mapped.matched == live->trajectory.size(), describe(mapped).c_str());
    QVERIFY2(mapped.within(kSameRunPosition_m, kSameRunHeading_rad), describe(mapped).c_str());
  }

  // The ground truth `slamr live` writes is on the trajectory's clock and in its frame: at the first pose they
  // coincide, and a good live run stays close to it (a sanity bound here; bench/live.sh holds the accuracy claims).
  void theGroundTruthSharesTheTrajectorysClockAndFrame() {
    cli::LiveOptions options;
    options.world = "semi_rectangular";
    options.drive = "semi_rectangular";
    options.sim_seed = 2;
    auto live = cli::runLive(options);
    QVERIFY2(live.has_value(), live ? "" : live.error().message.c_str());
    QCOMPARE(live->ground_truth.size(), live->trajectory.size());
    QCOMPARE(live->ground_truth.front().time_s, live->trajectory.front().time_s);
    const Pose2D first_gap = relativePose(live->trajectory.front().pose, live->ground_truth.front().pose);
    QVERIFY(first_gap.translationNorm_m() < 1e-9 && std::abs(first_gap.heading_rad) < 1e-9);
    std::vector<Pose2D> estimate, truth;
    for (std::size_t i = 0; i < live->trajectory.size(); ++i) {
      estimate.push_back(live->trajectory[i].pose);
      truth.push_back(live->ground_truth[i].pose);
    }
    const AbsoluteTrajectoryError ate = absoluteTrajectoryError(estimate, truth);
    QVERIFY2(ate.max_m < 0.25, qPrintable(QString::number(ate.max_m)));
  }
};

}  // namespace slamr

QTEST_GUILESS_MAIN(slamr::LiveAgreementTest)
#include "live_agreement_test.moc"
