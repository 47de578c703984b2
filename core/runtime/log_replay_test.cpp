// A replay delivers every measurement to the worker even through a tiny queue, and can be cancelled.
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
};

}  // namespace slamr

SLAMR_CORE_TEST_MAIN(slamr::LogReplayTest)
#include "log_replay_test.moc"
