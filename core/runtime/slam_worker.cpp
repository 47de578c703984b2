#include "core/runtime/slam_worker.h"

#include <QTimer>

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
  m_estimator = std::move(estimator);
  if (!m_estimator) return;
  // Called on the worker thread while it processes; the signal queues the text to whoever listens.
  m_estimator->setLogSink([this](LogLevel, const std::string& message) {
    emit warning(QString::fromStdString(message));
  });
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
  adoptEstimator(m_factory(options));
  m_trajectory.clear();
  m_last_scan.reset();
  m_scans = m_integrated = m_odometry = m_tag_reads = m_bad_inputs = 0;
  m_map_dirty = m_view_dirty = m_landmarks_dirty = true;
  flush();
}

void SlamWorker::flush() {
  while (auto item = m_queue.pop()) process(*item);
  publishAll();
}

void SlamWorker::publishWhenIdle() {
  // Processing goes on batch by batch, with the timers publishing as usual; drain() finishes this.
  m_publish_when_idle = true;
  if (m_queue.size() == 0) publishAll();
}

void SlamWorker::publishAll() {
  m_publish_when_idle = false;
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
      if (m_publish_when_idle) publishAll();
      return;
    }
    process(*item);
  }
  QMetaObject::invokeMethod(this, &SlamWorker::drain, Qt::QueuedConnection);
}

void SlamWorker::process(const Measurement& measurement) {
  if (!m_estimator) return;
  m_last_time_s = measurementTime_s(measurement);
  if (const auto* scan = std::get_if<LaserScan>(&measurement)) {
    processScan(*scan);
  } else if (const auto* odometry = std::get_if<OdometryReading>(&measurement)) {
    m_estimator->addOdometry(*odometry);
    ++m_odometry;
  } else if (const auto* read = std::get_if<TagRead>(&measurement)) {
    m_estimator->addTagRead(*read);
    ++m_tag_reads;
    m_landmarks_dirty = true;
  }
  m_bad_inputs = m_estimator->badInputs().total();
}

void SlamWorker::processScan(const LaserScan& scan) {
  const ScanUpdate update = m_estimator->addScan(scan);
  ++m_scans;
  if (update.rejected) return;  // nothing changed; the warning went out through the estimator's sink
  if (update.integrated) {
    ++m_integrated;
    m_map_dirty = true;
  }
  m_trajectory.push_back({update.time_s, update.pose});
  m_last_scan = std::make_shared<const LaserScan>(scan);
  m_last_scan_pose = update.pose;
  m_view_dirty = true;
  emit poseUpdated(update.time_s, update.pose);
  emit scanProcessed(update);
}

void SlamWorker::publishMap() {
  if (!m_map_dirty || !m_estimator) return;
  m_map_dirty = false;
  emit mapUpdated(std::make_shared<const GridSnapshot>(m_estimator->mapSnapshot()));
}

void SlamWorker::publishView() {
  if (m_view_dirty) {
    m_view_dirty = false;
    if (m_last_scan) emit laserScanUpdated(m_last_scan, m_last_scan_pose);
    emit trajectoryUpdated(std::make_shared<const std::vector<TrajectoryPoint>>(m_trajectory));
  }
  if (m_landmarks_dirty && m_estimator) {
    m_landmarks_dirty = false;
    emit landmarksUpdated(std::make_shared<const std::vector<Landmark>>(m_estimator->landmarks()));
  }
}

void SlamWorker::publishStats() { emit statsUpdated(stats()); }

}  // namespace slamr
