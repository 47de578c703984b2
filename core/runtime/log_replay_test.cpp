// A replay delivers every measurement to the worker even through a tiny queue, can be cancelled,
// paused and resumed, sped up while running, catches up to a point before pacing, and paces a log whose clock
// jumps back afresh from the jump.
#include <QTest>
#include <QThread>

#include <atomic>
#include <mutex>

#include "tests/support/qt_core_test_main.h"
#include "core/runtime/log_replay.h"
#include "core/runtime/slam_worker_host.h"

namespace slamr {
namespace {

class CountingEstimator final : public SlamEstimator {
 public:
  explicit CountingEstimator(std::atomic<int>& scans) : m_scans(scans) {}
  void addOdometry(const OdometryReading&) override {}
  ScanUpdate addScan(const LaserScan& scan) override {
    ++m_scans;
    return {scan.time_s, {}, false, false, 0.0, false};
  }
  void addTagRead(const TagRead&) override {}
  Pose2D pose() const override { return {}; }
  GridSnapshot mapSnapshot() const override { return {}; }
  std::vector<Landmark> landmarks() const override { return {}; }
  const SlamOptions& options() const override { return m_options; }

 private:
  std::atomic<int>& m_scans;
  SlamOptions m_options;
};

MeasurementSource countingSource(int total, std::atomic<int>& produced) {
  auto index = std::make_shared<int>(0);
  return {[index, total, &produced]() -> std::optional<Measurement> {
            if (*index >= total) return std::nullopt;
            LaserScan scan;
            scan.time_s = 0.01 * (*index)++;
            ++produced;
            return scan;
          },
          [index, total] { return double(*index) / total; }};
}

// `first` scans 0.01 s apart from t = 0, then `after` scans 0.01 s apart from t = -100 s: a clock that jumps back.
MeasurementSource jumpingBackSource(int first, int after) {
  auto index = std::make_shared<int>(0);
  return {[index, first, after]() -> std::optional<Measurement> {
            const int i = (*index)++;
            if (i >= first + after) return std::nullopt;
            LaserScan scan;
            scan.time_s = i < first ? 0.01 * i : -100.0 + 0.01 * (i - first);
            return scan;
          },
          [index, first, after] { return double(*index) / (first + after); }};
}

}  // namespace

class LogReplayTest : public QObject {
  Q_OBJECT

 private slots:
  void everyMeasurementArrivesThroughASmallQueue() {
    std::atomic<int> scans{0}, produced{0};
    SlamWorkerConfig config;
    config.queue_capacity = 8;
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<CountingEstimator>(scans); }, SlamOptions{},
                        config);
    host.start();
    LogReplay replay(*host.worker(), ReplayOptions{});
    quint64 finished_count = 0;
    bool done = false, was_cancelled = true;
    connect(&replay, &LogReplay::finished, this, [&](quint64 n, bool cancelled) {
      finished_count = n;
      was_cancelled = cancelled;
      done = true;
    });
    QVERIFY(replay.start(countingSource(3000, produced)));
    QTRY_VERIFY_WITH_TIMEOUT(done, 30000);
    QTRY_COMPARE_WITH_TIMEOUT(scans.load(), 3000, 30000);
    QCOMPARE(finished_count, quint64{3000});
    QVERIFY(!was_cancelled);
    QCOMPARE(host.worker()->stats().dropped, std::uint64_t{0});
    host.stop();
  }

  void cancelStopsEarly() {
    std::atomic<int> scans{0}, produced{0};
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<CountingEstimator>(scans); }, SlamOptions{});
    host.start();
    ReplayOptions options;
    options.speed = 1.0;  // real time: 10 000 scans at 100 Hz would take 100 s
    LogReplay replay(*host.worker(), options);
    bool done = false, was_cancelled = false;
    connect(&replay, &LogReplay::finished, this, [&](quint64, bool cancelled) {
      was_cancelled = cancelled;
      done = true;
    });
    QVERIFY(replay.start(countingSource(10000, produced)));
    QVERIFY(!replay.start(countingSource(1, produced)));  // one at a time
    replay.cancel();
    QTRY_VERIFY_WITH_TIMEOUT(done, 30000);
    QVERIFY(was_cancelled);
    QVERIFY(produced.load() < 10000);
    host.stop();
  }

  void pauseHoldsMeasurementsBackAndResumeFinishes() {
    std::atomic<int> scans{0}, produced{0};
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<CountingEstimator>(scans); }, SlamOptions{});
    host.start();
    ReplayOptions options;
    options.speed = 1.0;  // 100 scans a second: still running when paused
    LogReplay replay(*host.worker(), options);
    bool done = false;
    quint64 finished_count = 0;
    connect(&replay, &LogReplay::finished, this, [&](quint64 n, bool) {
      finished_count = n;
      done = true;
    });
    constexpr int kTotal = 20000;
    QVERIFY(replay.start(countingSource(kTotal, produced)));
    QTRY_VERIFY_WITH_TIMEOUT(scans.load() > 10, 30000);
    replay.setPaused(true);
    QVERIFY(replay.isPaused());
    // Paused, the replay thread holds the one measurement it has read: produced = delivered + 1. (Delivered: taken
    // by the worker; its runner holds the newest quarter second for ordering, so the estimator has a few fewer.)
    const auto delivered = [&] { return static_cast<int>(host.worker()->stats().scans); };
    QTRY_VERIFY_WITH_TIMEOUT(host.worker()->stats().queued == 0 && produced.load() == delivered() + 1, 30000);
    // The worker counts a measurement when it takes it off the queue, before the runner sees it: wait for the
    // worker thread to finish what it took (one no-op queued behind it) before reading the estimator's count.
    QVERIFY(QMetaObject::invokeMethod(host.worker(), [] {}, Qt::BlockingQueuedConnection));
    QVERIFY(!done);
    const int held_at = delivered();
    const int estimated_at = scans.load();
    for (int turn = 0; turn < 10; ++turn) {
      QTest::qWait(20);
      QCOMPARE(delivered(), held_at);
      QCOMPARE(scans.load(), estimated_at);
      QCOMPARE(produced.load(), held_at + 1);
    }
    QVERIFY(held_at < kTotal);
    replay.setSpeed(0.0);  // the rest as fast as the worker goes
    replay.setPaused(false);
    QTRY_VERIFY_WITH_TIMEOUT(done, 60000);
    QCOMPARE(finished_count, quint64(kTotal));
    QTRY_COMPARE_WITH_TIMEOUT(scans.load(), kTotal, 30000);
    host.stop();
  }

  void catchUpIgnoresThePauseThenHolds() {
    std::atomic<int> scans{0}, produced{0};
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<CountingEstimator>(scans); }, SlamOptions{});
    host.start();
    ReplayOptions options;
    options.speed = 1.0;
    options.catch_up_to_s = 4.995;  // scans are 0.01 s apart: the first 500 come at once
    LogReplay replay(*host.worker(), options);
    double last_position_s = -1.0;
    connect(&replay, &LogReplay::positionChanged, this, [&](double s) { last_position_s = s; });
    bool done = false;
    connect(&replay, &LogReplay::finished, this, [&](quint64, bool) { done = true; });
    replay.setPaused(true);
    QVERIFY(replay.start(countingSource(1000, produced)));
    const auto delivered = [&] { return static_cast<int>(host.worker()->stats().scans); };
    QTRY_COMPARE_WITH_TIMEOUT(delivered(), 500, 30000);
    QTRY_COMPARE_WITH_TIMEOUT(produced.load(), 501, 30000);
    QTest::qWait(50);
    QCOMPARE(delivered(), 500);  // the pause holds once caught up
    replay.setSpeed(0.0);         // the rest as fast as possible (real time would be another 5 s)
    replay.setPaused(false);
    QTRY_VERIFY_WITH_TIMEOUT(done, 30000);
    QTRY_COMPARE_WITH_TIMEOUT(scans.load(), 1000, 30000);
    QCOMPARE(last_position_s, 9.99);
    host.stop();
  }

  // Held to the anchor from before the jump, every later scan would be 100 s overdue and all 1000 (10 s of log)
  // would arrive at once; paced afresh, a third of a second of real time lets through about 30 of them.
  void aClockThatJumpsBackIsPacedAfreshFromTheJump() {
    std::atomic<int> scans{0};
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<CountingEstimator>(scans); }, SlamOptions{});
    host.start();
    ReplayOptions options;
    options.speed = 1.0;
    LogReplay replay(*host.worker(), options);
    bool done = false;
    connect(&replay, &LogReplay::finished, this, [&](quint64, bool) { done = true; });
    QVERIFY(replay.start(jumpingBackSource(10, 1000)));
    const auto delivered = [&] { return static_cast<int>(host.worker()->stats().scans); };
    QTRY_VERIFY_WITH_TIMEOUT(delivered() > 10, 30000);  // the first scan after the jump has arrived
    QTest::qWait(300);
    QVERIFY2(delivered() < 10 + 500, qPrintable(QString::number(delivered())));
    QVERIFY(!done);
    replay.setSpeed(0.0);  // the rest at once
    QTRY_VERIFY_WITH_TIMEOUT(done, 30000);
    QTRY_COMPARE_WITH_TIMEOUT(scans.load(), 1010, 30000);
    host.stop();
  }

  void speedChangeWhileRunningTakesEffect() {
    std::atomic<int> scans{0}, produced{0};
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<CountingEstimator>(scans); }, SlamOptions{});
    host.start();
    ReplayOptions options;
    options.speed = 1.0;  // 10 000 scans at 100 Hz: 100 s in real time
    LogReplay replay(*host.worker(), options);
    bool done = false, was_cancelled = true;
    connect(&replay, &LogReplay::finished, this, [&](quint64, bool cancelled) {
      was_cancelled = cancelled;
      done = true;
    });
    QVERIFY(replay.start(countingSource(10000, produced)));
    QTRY_VERIFY_WITH_TIMEOUT(scans.load() > 0, 30000);
    QCOMPARE(replay.speed(), 1.0);
    replay.setSpeed(0.0);
    QCOMPARE(replay.speed(), 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(done, 30000);  // far sooner than the 100 s the old speed needed
    QVERIFY(!was_cancelled);
    QTRY_COMPARE_WITH_TIMEOUT(scans.load(), 10000, 30000);
    host.stop();
  }
};

}  // namespace slamr

SLAMR_CORE_TEST_MAIN(slamr::LogReplayTest)
#include "log_replay_test.moc"
