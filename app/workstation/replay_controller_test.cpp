// The replay controller: a seek resets the worker, replays from the start as fast as it goes up to the
// target and ends where an uninterrupted run ends; pause holds, the cut-short run is not reported.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <mutex>

#include "app/workstation/replay_controller.h"
#include "core/slam/estimator_factory.h"
#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

constexpr int kScans = 121;  // 0.1 s apart: 12 s of log

// What one estimator (one run, between resets) saw.
struct RunRecord {
  std::atomic<int> scans{0};
  std::mutex mutex;
  Pose2D last_pose;
};

struct RunRegistry {
  std::mutex mutex;
  std::vector<std::shared_ptr<RunRecord>> runs;

  std::shared_ptr<RunRecord> latest() {
    std::lock_guard lock(mutex);
    return runs.back();
  }
  std::size_t count() {
    std::lock_guard lock(mutex);
    return runs.size();
  }
};

// The real estimator, watched: every scan's corrected pose is recorded for its run.
class RecordingEstimator final : public SlamEstimator {
 public:
  RecordingEstimator(std::unique_ptr<SlamEstimator> inner, std::shared_ptr<RunRecord> record)
      : m_inner(std::move(inner)), m_record(std::move(record)) {}
  void addOdometry(const OdometryReading& odometry) override { m_inner->addOdometry(odometry); }
  ScanUpdate addScan(const LaserScan& scan) override {
    const ScanUpdate update = m_inner->addScan(scan);
    {
      std::lock_guard lock(m_record->mutex);
      m_record->last_pose = m_inner->pose();
    }
    ++m_record->scans;
    return update;
  }
  void addTagRead(const TagRead& read) override { m_inner->addTagRead(read); }
  Pose2D pose() const override { return m_inner->pose(); }
  GridSnapshot mapSnapshot() const override { return m_inner->mapSnapshot(); }
  std::vector<Landmark> landmarks() const override { return m_inner->landmarks(); }
  const SlamOptions& options() const override { return m_inner->options(); }

 private:
  std::unique_ptr<SlamEstimator> m_inner;
  std::shared_ptr<RunRecord> m_record;
};

EstimatorFactory recordingFactory(RunRegistry& registry) {
  return [&registry](const SlamOptions& options) -> std::unique_ptr<SlamEstimator> {
    auto record = std::make_shared<RunRecord>();
    {
      std::lock_guard lock(registry.mutex);
      registry.runs.push_back(record);
    }
    return std::make_unique<RecordingEstimator>(createSlamEstimator(options), record);
  };
}

// The robot drives a curve through the synthetic room; odometry drifts so the matcher has work to do.
MeasurementSourceFactory roomSource() {
  return [] {
    auto index = std::make_shared<int>(0);
    auto walls = std::make_shared<std::vector<testing::Segment>>(testing::syntheticRoom());
    return MeasurementSource{[index, walls]() -> std::optional<Measurement> {
                               if (*index >= kScans) return std::nullopt;
                               const int k = (*index)++;
                               const Pose2D truth{0.02 * k - 1.0, 0.3 * std::sin(0.05 * k), 0.004 * k};
                               const Pose2D odometry{truth.x_m * 1.03, truth.y_m + 0.002 * k, truth.heading_rad * 0.97};
                               return testing::scanFrom(*walls, truth, 100.0 + 0.1 * k, odometry);
                             },
                             [index] { return double(*index) / kScans; }};
  };
}

Pose2D lastPose(RunRecord& run) {
  std::lock_guard lock(run.mutex);
  return run.last_pose;
}

}  // namespace

class ReplayControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void seekReplaysFromTheStartAndEndsWhereAnUninterruptedRunEnds() {
    RunRegistry registry;
    SlamWorkerHost host(recordingFactory(registry), SlamOptions{});
    host.start();
    ReplayController controller(host, LogSink{});
    QSignalSpy finished(&controller, &ReplayController::finished);

    // An uninterrupted run.
    QVERIFY(controller.openSource("room", roomSource(), SlamOptions{}, 0.0));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    QTRY_COMPARE_WITH_TIMEOUT(registry.latest()->scans.load(), kScans, 60000);
    const Pose2D uninterrupted = lastPose(*registry.latest());
    QVERIFY(uninterrupted.x_m > 0.5);  // it went somewhere

    // Again, paused soon after the start; seek to 50 %: the catch-up ignores the pause, then the pause holds.
    finished.clear();
    QSignalSpy seek_started(&controller, &ReplayController::seekStarted);
    QVERIFY(controller.openSource("room", roomSource(), SlamOptions{}, 1.0));
    QVERIFY(!controller.isPaused());
    controller.setPaused(true);
    const std::size_t runs_before_seek = registry.count();
    QTRY_VERIFY_WITH_TIMEOUT(controller.duration_s() > 0.0, 60000);
    QCOMPARE(controller.duration_s(), 0.1 * (kScans - 1));
    controller.seek(0.5 * controller.duration_s());
    QCOMPARE(seek_started.count(), 1);
    QCOMPARE(registry.count(), runs_before_seek + 1);  // the worker was reset: a new estimator
    // Delivered to the worker (its runner holds the newest quarter second of data back for ordering).
    const auto delivered = [&] { return static_cast<int>(host.worker()->stats().scans); };
    QTRY_VERIFY_WITH_TIMEOUT(delivered() >= kScans / 2 - 1, 60000);
    QTest::qWait(100);
    const int held = delivered();
    QVERIFY2(held < kScans / 2 + 2, qPrintable(QString::number(held)));
    QCOMPARE(finished.count(), 0);  // the run the seek cut short is not reported as stopped

    controller.setPaused(false);
    controller.setSpeed(0.0);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    QCOMPARE(finished.at(0).at(1).toULongLong(), quint64(kScans));  // the whole log, once more from the start
    QCOMPARE(finished.at(0).at(2).toBool(), false);
    QTRY_COMPARE_WITH_TIMEOUT(registry.latest()->scans.load(), kScans, 60000);
    const Pose2D after_seek = lastPose(*registry.latest());
    QCOMPARE(after_seek.x_m, uninterrupted.x_m);
    QCOMPARE(after_seek.y_m, uninterrupted.y_m);
    QCOMPARE(after_seek.heading_rad, uninterrupted.heading_rad);
    host.stop();
  }

  void pauseAndSpeedAreReported() {
    RunRegistry registry;
    SlamWorkerHost host(recordingFactory(registry), SlamOptions{});
    host.start();
    ReplayController controller(host, LogSink{});
    QSignalSpy paused(&controller, &ReplayController::pausedChanged);
    controller.setPaused(true);
    controller.setPaused(true);  // no change, no signal
    QCOMPARE(paused.count(), 1);
    QVERIFY(controller.isPaused());
    controller.setSpeed(5.0);
    QCOMPARE(controller.speed(), 5.0);
    controller.seek(3.0);  // nothing opened yet: nothing happens
    QVERIFY(!controller.isRunning());
    QVERIFY(!controller.hasSource());
    host.stop();
  }

  void aFileThatIsNotALogIsRefused() {
    RunRegistry registry;
    SlamWorkerHost host(recordingFactory(registry), SlamOptions{});
    host.start();
    QStringList messages;
    ReplayController controller(host, [&](LogLevel, const std::string& m) { messages.append(QString::fromStdString(m)); });
    QSignalSpy started(&controller, &ReplayController::started);
    QTemporaryDir dir;
    QFile file(dir.filePath("junk.clf"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("this is not a log\n");
    file.close();
    QVERIFY(!controller.open(file.fileName(), SlamOptions{}, 0.0));
    QCOMPARE(started.count(), 0);
    QCOMPARE(messages.size(), 1);
    QVERIFY(messages[0].contains("junk.clf"));
    host.stop();
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::ReplayControllerTest)
#include "replay_controller_test.moc"
