#include "core/runtime/slam_worker.h"

#include "core/slam/relocaliser.h"

#include <QThread>
#include <QTimer>

#include <algorithm>

namespace slamr {

SlamWorker::SlamWorker(EstimatorFactory factory, const SlamOptions& options,
                       const SlamWorkerConfig& config, QObject* parent)
    : QObject(parent),
      m_factory(std::move(factory)),
      m_config(config),
      m_queue(config.queue_capacity) {
  registerRuntimeMetaTypes();
  adoptEstimator(m_factory(options));
  // Children move with the worker to its thread; they are started there by start().
  m_map_timer = new QTimer(this);
  m_view_timer = new QTimer(this);
  m_stats_timer = new QTimer(this);
  connect(m_map_timer, &QTimer::timeout, this, &SlamWorker::publishMap);
  connect(m_view_timer, &QTimer::timeout, this, &SlamWorker::publishView);
  connect(m_stats_timer, &QTimer::timeout, this, &SlamWorker::publishStats);
}

SlamWorker::~SlamWorker() = default;

void SlamWorker::adoptEstimator(std::unique_ptr<SlamEstimator> estimator) {
  m_runner.reset();
  if (!estimator) return;
  m_runner = std::make_unique<EstimatorRunner>(std::move(estimator));
  // Called on the worker thread while it processes; the signal queues the text to whoever listens.
  m_runner->estimator().setLogSink([this](LogLevel, const std::string& message) {
    emit warning(QString::fromStdString(message));
  });
  m_runner->setScanObserver([this](const LaserScan& scan, const ScanUpdate& update) { onScanProcessed(scan, update); });
}

void SlamWorker::submit(Measurement measurement) {
  m_queue.push(std::move(measurement));
  if (!m_drain_posted.exchange(true)) {
    QMetaObject::invokeMethod(this, &SlamWorker::drain, Qt::QueuedConnection);
  }
}

WorkerStats SlamWorker::stats() const {
  WorkerStats s;
  s.queued = m_queue.size();
  s.queue_capacity = m_queue.capacity();
  s.dropped = m_queue.dropped();
  s.scans = m_scans;
  s.integrated_scans = m_integrated;
  s.odometry = m_odometry;
  s.tag_reads = m_tag_reads;
  s.bad_inputs = m_bad_inputs;
  s.last_time_s = m_last_time_s;
  return s;
}

void SlamWorker::start() {
  m_map_timer->start(m_config.map_interval_ms);
  m_view_timer->start(m_config.view_interval_ms);
  m_stats_timer->start(m_config.stats_interval_ms);
}

void SlamWorker::stop() {
  m_map_timer->stop();
  m_view_timer->stop();
  m_stats_timer->stop();
}

void SlamWorker::reset(const SlamOptions& options) {
  m_queue.clear();
  m_relocaliser.reset();
  m_held.clear();
  m_not_localised = false;
  adoptEstimator(m_factory(options));
  m_corrected.clear();
  m_corrected_scans = 0;
  m_last_scan.reset();
  m_scans = m_integrated = m_odometry = m_tag_reads = m_bad_inputs = 0;
  m_tags_published = 0;
  m_map_dirty = m_view_dirty = m_landmarks_dirty = true;
  flush();
}

void SlamWorker::resetAndWait(const SlamOptions& options) {
  if (QThread::currentThread() == thread()) {
    reset(options);
    return;
  }
  QMetaObject::invokeMethod(
      this, [this, options] { reset(options); }, Qt::BlockingQueuedConnection);
}

void SlamWorker::beginRelocalisationAndWait() {
  if (QThread::currentThread() == thread()) return beginRelocalisation();
  QMetaObject::invokeMethod(
      this, [this] { beginRelocalisation(); }, Qt::BlockingQueuedConnection);
}

bool SlamWorker::continueAtAndWait(const Pose2D& start_map) {
  if (QThread::currentThread() == thread()) return continueAt(start_map);
  if (!thread()->isRunning()) return false;  // a stopped worker would never answer, and maps nothing more anyway
  bool continued = false;
  QMetaObject::invokeMethod(
      this, [this, &continued, start_map] { continued = continueAt(start_map); }, Qt::BlockingQueuedConnection);
  return continued;
}

bool SlamWorker::continueAt(const Pose2D& start_map) {
  if (!m_runner) return false;
  // The same order as the live path: the earlier run's input ends (beginRelocalisation), then the estimator
  // re-anchors and the new run's measurements follow (settleRelocalisation).
  while (auto item = m_queue.pop()) process(*item);
  if (!m_not_localised) m_runner->finish();
  m_relocaliser.reset();
  m_held.clear();
  m_not_localised = !m_runner->continueAt(start_map);
  if (m_not_localised) emit warning(QStringLiteral("slam worker: the estimator cannot continue a run at a given pose"));
  return !m_not_localised;
}

void SlamWorker::beginRelocalisation() {
  if (!m_runner) return;
  // What was queued before belongs to the map searched (an opened session's rebuild may still be queued when the
  // robot starts): map it all and end that input first. Otherwise the search sees part of the map, the rest goes
  // into the relocaliser, and the rebuild's pending finishWhenIdle() would end the relocalisation early.
  while (auto item = m_queue.pop()) process(*item);
  m_finish_when_idle = false;
  if (!m_not_localised) m_runner->finish();
  const SlamEstimator& saved = m_runner->estimator();
  m_relocaliser = std::make_unique<Relocaliser>(saved.mapSnapshot(), saved.landmarks(), saved.options());
  m_held.clear();
  m_not_localised = false;
}

void SlamWorker::relocalise(const Measurement& measurement) {
  m_held.push_back(measurement);
  m_relocaliser->push(measurement);
  if (m_relocaliser->decided()) settleRelocalisation();
}

// Localised: the map goes on from where the run started, with everything the relocaliser held.
void SlamWorker::settleRelocalisation() {
  const Relocalisation result = m_relocaliser->result();
  m_relocaliser.reset();
  const bool localised = result.state == RelocaliserState::kLocalised && m_runner->continueAt(result.start_map);
  m_not_localised = !localised;
  const auto first_scan =
      std::ranges::find_if(m_held, [](const Measurement& m) { return std::holds_alternative<LaserScan>(m); });
  const double start_time_s = first_scan == m_held.end() ? 0.0 : measurementTime_s(*first_scan);
  if (localised) {
    for (const Measurement& m : m_held) m_runner->push(m);
  }
  m_held.clear();
  emit relocalisationFinished(localised, QString::fromStdString(result.describe()), result.last.score, result.start_map,
                              start_time_s);
}

void SlamWorker::flush() {
  while (auto item = m_queue.pop()) process(*item);
  publishAll();
}

void SlamWorker::finishInput() {
  m_finish_when_idle = false;
  while (auto item = m_queue.pop()) process(*item);
  if (m_relocaliser) {
    m_relocaliser->finish();
    settleRelocalisation();
  }
  if (m_runner) m_runner->finish();
  publishAll();
}

void SlamWorker::finishWhenIdle() {
  // Processing goes on batch by batch, with the timers publishing as usual; drain() finishes this.
  m_finish_when_idle = true;
  if (m_queue.size() == 0) finishInput();
}

void SlamWorker::publishAll() {
  m_finish_when_idle = false;
  m_corrected_age.invalidate();  // everything published now is the back end's latest
  m_map_dirty = m_view_dirty = m_landmarks_dirty = true;
  publishMap();
  publishView();
  publishStats();
}

// Processes one batch, then yields to the event loop so the publishing timers keep their rate.
void SlamWorker::drain() {
  for (int i = 0; i < m_config.batch_size; ++i) {
    auto item = m_queue.pop();
    if (!item) {
      m_drain_posted = false;
      // A producer may have pushed between pop() and the store above without posting.
      if (m_queue.size() > 0 && !m_drain_posted.exchange(true)) break;
      if (m_finish_when_idle) finishInput();
      return;
    }
    process(*item);
  }
  QMetaObject::invokeMethod(this, &SlamWorker::drain, Qt::QueuedConnection);
}

void SlamWorker::process(const Measurement& measurement) {
  if (!m_runner) return;
  m_last_time_s = measurementTime_s(measurement);
  if (std::holds_alternative<LaserScan>(measurement)) ++m_scans;
  if (std::holds_alternative<OdometryReading>(measurement)) ++m_odometry;
  if (std::holds_alternative<TagRead>(measurement)) ++m_tag_reads;
  if (m_relocaliser) return relocalise(measurement);
  if (m_not_localised) return;
  m_runner->push(measurement);  // the scans it releases come back through onScanProcessed
  m_bad_inputs = m_runner->estimator().badInputs().total();
}

void SlamWorker::onScanProcessed(const LaserScan& scan, const ScanUpdate& update) {
  if (update.integrated) {
    ++m_integrated;
    m_map_dirty = true;
  }
  m_last_scan = std::make_shared<const LaserScan>(scan);
  m_last_scan_pose = update.pose;
  m_view_dirty = true;
  emit poseUpdated(update.time_s, update.pose);
  emit scanProcessed(update);
  emit scanPosed(m_last_scan, update);
}

void SlamWorker::publishMap() {
  if (!m_map_dirty || !m_runner) return;
  m_map_dirty = false;
  emit mapUpdated(std::make_shared<const GridSnapshot>(m_runner->estimator().mapSnapshot()));
}

// The back end revises earlier poses (loop closures, tag edges, smoothing): what the canvas draws, File ▸ Export
// writes and the session stores is the corrected trajectory, as `slamr map` writes. Recomputing it costs a pass
// over every scan, so it is refreshed at most every corrected_interval_ms, with the online poses appended between.
std::vector<TrajectoryPoint> SlamWorker::publishedTrajectory() {
  const auto& online = m_runner->onlinePoses();
  if (!m_corrected_age.isValid() || m_corrected_age.elapsed() >= m_config.corrected_interval_ms ||
      m_corrected_scans > online.size()) {
    m_corrected.clear();
    for (const auto& [time_s, pose] : m_runner->trajectory()) m_corrected.push_back({time_s, pose});
    m_corrected_scans = online.size();
    m_corrected_age.start();
  }
  std::vector<TrajectoryPoint> out = m_corrected;
  for (std::size_t i = m_corrected_scans; i < online.size(); ++i) out.push_back({online[i].first, online[i].second});
  return out;
}

void SlamWorker::publishView() {
  if (m_view_dirty && m_runner) {
    m_view_dirty = false;
    if (m_last_scan) emit laserScanUpdated(m_last_scan, m_last_scan_pose);
    emit trajectoryUpdated(std::make_shared<const std::vector<TrajectoryPoint>>(publishedTrajectory()));
  }
  // A tag read reaches the estimator when the runner releases it, not when it was submitted.
  if (m_runner && m_runner->stats().tag_reads != m_tags_published) m_landmarks_dirty = true;
  if (m_landmarks_dirty && m_runner) {
    m_tags_published = m_runner->stats().tag_reads;
    m_landmarks_dirty = false;
    emit landmarksUpdated(std::make_shared<const std::vector<Landmark>>(m_runner->estimator().landmarks()));
  }
}

void SlamWorker::publishStats() { emit statsUpdated(stats()); }

}  // namespace slamr
