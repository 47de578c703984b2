// The worker processes on its own thread, publishes map snapshots, and drops the oldest input when full.
#include <QCoreApplication>
#include <QStandardPaths>
#include <QTest>

#include "core/slam/estimator_factory.h"
#include "tests/support/qt_core_test_main.h"
#include <QThread>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>

#include "core/runtime/slam_worker.h"
#include "core/runtime/slam_worker_host.h"

namespace slamr {
namespace {

// Records which thread it ran on and the times of the scans it saw.
class FakeEstimator final : public SlamEstimator {
 public:
  struct Shared {
    std::mutex mutex;
    std::vector<double> scan_times_s;
    std::atomic<QThread*> thread{nullptr};
    bool can_continue = true;
    std::vector<std::size_t> continued_after_scans;  // how many scans it had when each run was continued
  };
  explicit FakeEstimator(Shared& shared) : m_shared(shared) {}

  void addOdometry(const OdometryReading&) override {}
  ScanUpdate addScan(const LaserScan& scan) override {
    m_shared.thread = QThread::currentThread();
    std::lock_guard lock(m_shared.mutex);
    m_shared.scan_times_s.push_back(scan.time_s);
    m_pose.x_m = scan.time_s;
    return {scan.time_s, m_pose, true, true, 0.0, false};
  }
  void addTagRead(const TagRead&) override {}
  bool continueAt(const Pose2D&) override {
    std::lock_guard lock(m_shared.mutex);
    if (m_shared.can_continue) m_shared.continued_after_scans.push_back(m_shared.scan_times_s.size());
    return m_shared.can_continue;
  }
  Pose2D pose() const override { return m_pose; }
  GridSnapshot mapSnapshot() const override {
    GridSnapshot grid;
    grid.width_cells = 8;
    grid.height_cells = 4;
    grid.cells.assign(32, GridSnapshot::kUnknown);
    return grid;
  }
  std::vector<Landmark> landmarks() const override { return {}; }
  const SlamOptions& options() const override { return m_options; }

 private:
  Shared& m_shared;
  SlamOptions m_options;
  Pose2D m_pose;
};

// Lives on the test thread; every connection to it is queued, as in the GUI.
class Collector : public QObject {
 public:
  std::vector<GridSnapshotPtr> maps;
  std::vector<double> pose_times_s;
  TrajectoryPtr trajectory;
  void connectTo(SlamWorker* worker) {
    connect(worker, &SlamWorker::mapUpdated, this, [this](GridSnapshotPtr m) { maps.push_back(m); },
            Qt::QueuedConnection);
    connect(worker, &SlamWorker::poseUpdated, this,
            [this](double t, Pose2D) { pose_times_s.push_back(t); }, Qt::QueuedConnection);
    connect(worker, &SlamWorker::trajectoryUpdated, this, [this](TrajectoryPtr t) { trajectory = t; },
            Qt::QueuedConnection);
  }
};

LaserScan scanAt(double time_s) {
  LaserScan scan;
  scan.time_s = time_s;
  scan.range_max_m = 30.0f;
  scan.angle_increment_rad = 0.01;
  scan.ranges_m.assign(10, 1.0f);
  return scan;
}

[[maybe_unused]] LaserScan roomScan(double time_s, double x_m);

// A scan from a robot at (x, 0) heading +x inside the square room [-2, 2]².
LaserScan roomScan(double time_s, double x_m) {
  LaserScan scan;
  scan.time_s = time_s;
  scan.angle_min_rad = -std::numbers::pi / 2;
  scan.angle_increment_rad = std::numbers::pi / 180;
  scan.range_max_m = 30.0f;
  scan.has_odometry = true;
  scan.odometry_pose = {x_m, 0.0, 0.0};
  for (int i = 0; i <= 180; ++i) {
    const double b = scan.bearing_rad(static_cast<std::size_t>(i));
    const double dx = std::cos(b), dy = std::sin(b);
    double t = 1e9;
    if (dx > 1e-9) t = std::min(t, (2.0 - x_m) / dx);
    if (dx < -1e-9) t = std::min(t, (-2.0 - x_m) / dx);
    if (dy > 1e-9) t = std::min(t, 2.0 / dy);
    if (dy < -1e-9) t = std::min(t, -2.0 / dy);
    scan.ranges_m.push_back(static_cast<float>(t));
  }
  return scan;
}

}  // namespace

class SlamWorkerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void processesOnWorkerThreadAndPublishesMaps() {
    FakeEstimator::Shared shared;
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<FakeEstimator>(shared); },
                        SlamOptions{});
    Collector collector;
    collector.connectTo(host.worker());
    host.start();
    for (int i = 0; i < 10; ++i) host.worker()->addScan(scanAt(i));
    // The runner holds the newest scans until no earlier tag read can come (estimator_runner.h): the input ends here.
    QMetaObject::invokeMethod(host.worker(), &SlamWorker::finishInput, Qt::QueuedConnection);

    QTRY_COMPARE_WITH_TIMEOUT(collector.pose_times_s.size(), std::size_t{10}, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(!collector.maps.empty(), 10000);
    QVERIFY(shared.thread.load() != nullptr);
    QVERIFY(shared.thread.load() != QThread::currentThread());
    QCOMPARE(shared.thread.load(), host.thread());
    QCOMPARE(collector.maps.back()->width_cells, 8);
    QCOMPARE(collector.pose_times_s.front(), 0.0);
    QCOMPARE(collector.pose_times_s.back(), 9.0);
    QTRY_VERIFY_WITH_TIMEOUT(collector.trajectory && collector.trajectory->size() == 10, 10000);
    host.stop();
  }

  // Navigation steps on every scan: each one comes out with its pose, none skipped by the view's throttle.
  void everyScanComesOutWithItsPose() {
    FakeEstimator::Shared shared;
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<FakeEstimator>(shared); }, SlamOptions{});
    std::vector<std::pair<double, double>> scan_and_pose_times;
    QObject receiver;
    connect(
        host.worker(), &SlamWorker::scanPosed, &receiver,
        [&](LaserScanPtr scan, ScanUpdate update) {
          if (scan) scan_and_pose_times.emplace_back(scan->time_s, update.pose.x_m);
        },
        Qt::QueuedConnection);
    host.start();
    for (int i = 0; i < 10; ++i) host.worker()->addScan(scanAt(i));
    QMetaObject::invokeMethod(host.worker(), &SlamWorker::finishInput, Qt::QueuedConnection);
    QTRY_COMPARE_WITH_TIMEOUT(scan_and_pose_times.size(), std::size_t{10}, 10000);
    for (int i = 0; i < 10; ++i) {
      QCOMPARE(scan_and_pose_times[std::size_t(i)].first, double(i));
      QCOMPARE(scan_and_pose_times[std::size_t(i)].second, double(i));  // the fake places each scan at x = time
    }
    host.stop();
  }

  void dropsOldestWhenQueueIsFull() {
    FakeEstimator::Shared shared;
    SlamWorkerConfig config;
    config.queue_capacity = 4;
    // Not started: nothing drains, so the queue fills deterministically.
    SlamWorker worker([&](const SlamOptions&) { return std::make_unique<FakeEstimator>(shared); },
                      SlamOptions{}, config);
    for (int i = 0; i < 10; ++i) worker.addScan(scanAt(i));
    QCOMPARE(worker.stats().dropped, std::uint64_t{6});
    QCOMPARE(worker.stats().queued, std::size_t{4});
    worker.finishInput();
    QCOMPARE(shared.scan_times_s, (std::vector<double>{6, 7, 8, 9}));
    QCOMPARE(worker.stats().queued, std::size_t{0});
    QCOMPARE(worker.stats().scans, std::uint64_t{4});
  }

  void finishWhenIdleSendsTheFinalStateAfterTheQueueDrains() {
    FakeEstimator::Shared shared;
    SlamWorkerConfig config;
    config.map_interval_ms = config.view_interval_ms = 3600 * 1000;  // timers never fire during the test
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<FakeEstimator>(shared); },
                        SlamOptions{}, config);
    Collector collector;
    collector.connectTo(host.worker());
    host.start();
    for (int i = 0; i < 100; ++i) host.worker()->addScan(scanAt(i));
    QMetaObject::invokeMethod(host.worker(), &SlamWorker::finishWhenIdle, Qt::QueuedConnection);
    QTRY_VERIFY_WITH_TIMEOUT(!collector.maps.empty(), 10000);
    QTRY_VERIFY_WITH_TIMEOUT(collector.trajectory != nullptr, 10000);
    QCOMPARE(collector.trajectory->size(), std::size_t{100});  // published after the last scan
    QCOMPARE(collector.maps.size(), std::size_t{1});
    host.stop();
  }

  // The reset is done when resetAndWait returns: a scan submitted right after it is processed, not thrown away
  // by a reset still queued behind it (which is what a plain queued reset does).
  void resetAndWaitKeepsWhatIsSubmittedAfterIt() {
    FakeEstimator::Shared shared;
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<FakeEstimator>(shared); }, SlamOptions{});
    host.start();
    for (int i = 0; i < 3; ++i) host.worker()->addScan(scanAt(i));
    QTRY_COMPARE_WITH_TIMEOUT(host.worker()->stats().scans, std::uint64_t{3}, 10000);
    host.worker()->resetAndWait(SlamOptions{});
    QCOMPARE(host.worker()->stats().scans, std::uint64_t{0});  // already reset, no waiting
    host.worker()->addScan(scanAt(7));
    QTRY_COMPARE_WITH_TIMEOUT(host.worker()->stats().scans, std::uint64_t{1}, 10000);
    host.stop();
  }

  // A reopened session's rebuild continues a run at its recorded pose from the replay's thread: everything
  // submitted before is mapped first, everything after it maps in the continued run.
  void continueAtAndWaitFallsBetweenWhatCameBeforeAndAfter() {
    FakeEstimator::Shared shared;
    SlamWorkerHost host([&](const SlamOptions&) { return std::make_unique<FakeEstimator>(shared); }, SlamOptions{});
    host.start();
    for (int i = 0; i < 40; ++i) host.worker()->addScan(scanAt(i));
    QVERIFY(host.worker()->continueAtAndWait(Pose2D{3.0, 1.0, 0.5}));
    for (int i = 0; i < 3; ++i) host.worker()->addScan(scanAt(i));  // the new run's own clock
    QMetaObject::invokeMethod(host.worker(), &SlamWorker::finishInput, Qt::BlockingQueuedConnection);
    std::lock_guard lock(shared.mutex);
    QCOMPARE(shared.continued_after_scans, (std::vector<std::size_t>{40}));
    QCOMPARE(shared.scan_times_s.size(), std::size_t{43});
    QCOMPARE(shared.scan_times_s.back(), 2.0);
    host.stop();
  }

  // An estimator that cannot continue a run: said so, and the run maps nowhere (never from the wrong place).
  void continueAtThatTheEstimatorRefusesMapsNothingOfTheRun() {
    FakeEstimator::Shared shared;
    shared.can_continue = false;
    SlamWorker worker([&](const SlamOptions&) { return std::make_unique<FakeEstimator>(shared); }, SlamOptions{});
    QStringList warnings;
    connect(&worker, &SlamWorker::warning, this, [&](const QString& w) { warnings << w; });
    worker.addScan(scanAt(0));
    QVERIFY(!worker.continueAtAndWait(Pose2D{}));  // on the worker's own thread: at once
    worker.addScan(scanAt(1));
    worker.finishInput();
    QCOMPARE(shared.scan_times_s, (std::vector<double>{0.0}));
    QCOMPARE(warnings.size(), 1);
  }

  void resetAndWaitOnTheWorkersThreadResetsAtOnce() {
    FakeEstimator::Shared shared;
    // Not started: this thread is the worker's, where a blocking queued call would deadlock.
    SlamWorker worker([&](const SlamOptions&) { return std::make_unique<FakeEstimator>(shared); }, SlamOptions{});
    worker.addScan(scanAt(0));
    worker.flush();
    QCOMPARE(worker.stats().scans, std::uint64_t{1});
    worker.resetAndWait(SlamOptions{});
    QCOMPARE(worker.stats().scans, std::uint64_t{0});
  }

  void realEstimatorMapsASyntheticRoom() {
    SlamWorkerHost host(&createSlamEstimator, SlamOptions{});
    Collector collector;
    collector.connectTo(host.worker());
    host.start();
    for (int i = 0; i < 20; ++i) host.worker()->addScan(roomScan(0.1 * i, 0.02 * i));
    QMetaObject::invokeMethod(host.worker(), &SlamWorker::finishInput, Qt::QueuedConnection);
    QTRY_COMPARE_WITH_TIMEOUT(collector.pose_times_s.size(), std::size_t{20}, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!collector.maps.empty(), 20000);
    const GridSnapshot& map = *collector.maps.back();
    // The wall ahead (x = 2 m) is occupied, the centre of the room is free.
    auto cellValue = [&](double x_m, double y_m) {
      const int col = static_cast<int>(std::floor((x_m - map.origin_x_m) / map.resolution_m));
      const int row = static_cast<int>(std::floor((y_m - map.origin_y_m) / map.resolution_m));
      return map.at(col, row);
    };
    QVERIFY(map.width_cells > 0);
    QVERIFY(cellValue(1.0, 0.0) > GridSnapshot::kUnknown);
    int darkest = 65535;
    for (double x = 1.9; x <= 2.1; x += map.resolution_m / 2) darkest = std::min<int>(darkest, cellValue(x, 0.0));
    QVERIFY(darkest < GridSnapshot::kUnknown);
    host.stop();
  }

  // Issue 7: a scan with non-finite geometry and a NaN odometry reading reach the worker. The estimator
  // refuses both, the worker passes its warning on (a signal, once) and counts it; the map equals the map
  // of the same run without them.
  void badInputIsWarnedCountedAndKeptOutOfTheMap() {
    SlamWorkerHost host(&createSlamEstimator, SlamOptions{});
    Collector collector;
    collector.connectTo(host.worker());
    QStringList warnings;
    connect(host.worker(), &SlamWorker::warning, this, [&](const QString& m) { warnings << m; }, Qt::QueuedConnection);
    host.start();
    auto reference = createSlamEstimator(SlamOptions{});
    for (int i = 0; i < 12; ++i) {
      const LaserScan scan = roomScan(0.1 * i, 0.02 * i);
      host.worker()->addScan(scan);
      reference->addScan(scan);
      if (i == 5) {
        LaserScan broken = roomScan(0.1 * i + 0.05, 0.02 * i);
        broken.angle_min_rad = std::numeric_limits<double>::quiet_NaN();
        host.worker()->addScan(broken);
        host.worker()->addOdometry({0.56, {std::numeric_limits<double>::infinity(), 0.0, 0.0}, 0.0, 0.0});
      }
    }
    QMetaObject::invokeMethod(host.worker(), &SlamWorker::finishInput, Qt::QueuedConnection);
    QTRY_COMPARE_WITH_TIMEOUT(collector.pose_times_s.size(), std::size_t{12}, 20000);  // none for the refused scan
    // The last snapshot (published by flush) is the reference map; earlier ones are partial.
    const std::vector<std::uint16_t> expected = reference->mapSnapshot().cells;
    QTRY_VERIFY_WITH_TIMEOUT(!collector.maps.empty() && collector.maps.back()->cells == expected, 20000);
    QTRY_COMPARE_WITH_TIMEOUT(warnings.size(), 2, 10000);
    // Odometry reaches the estimator as it arrives, a scan once the runner releases it: the odometry warning may
    // come first. One of each.
    const auto count = [&](const char* word) {
      return std::count_if(warnings.begin(), warnings.end(), [&](const QString& w) { return w.contains(word); });
    };
    QVERIFY2(count("dropped") == 1, qPrintable(warnings.join(" | ")));
    QVERIFY2(count("odometry at") == 1, qPrintable(warnings.join(" | ")));
    QCOMPARE(host.worker()->stats().bad_inputs, std::uint64_t{2});
    host.stop();
  }
};

}  // namespace slamr

SLAMR_CORE_TEST_MAIN(slamr::SlamWorkerTest)
#include "slam_worker_test.moc"
