#include "core/runtime/log_replay.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QThread>

#include <algorithm>

#include "core/runtime/slam_worker.h"

namespace slamr {
namespace {
constexpr int kWaitStep_ms = 2;
// A log whose clock jumps back by more than this (a restarted logger, a spliced file) is paced afresh from there:
// held to the old anchor, everything after the jump would be "overdue" and arrive at once. The small backward
// steps of real logs (Intel: up to 0.9 s, from out-of-order ipc timestamps) stay on the old anchor.
constexpr double kBackwardJumpRepace_s = 1.0;
constexpr int kProgressEvery = 200;      // measurements between progress signals...
constexpr qint64 kProgressEvery_ms = 100;  // ...or this much wall time, whichever comes first
}  // namespace

LogReplay::LogReplay(SlamWorker& worker, const ReplayOptions& options, QObject* parent)
    : QObject(parent), m_worker(worker), m_options(options), m_speed(options.speed) {}

LogReplay::~LogReplay() {
  cancel();
  wait();
}

void LogReplay::setOptions(const ReplayOptions& options) {
  m_options = options;
  setSpeed(options.speed);
}

bool LogReplay::start(MeasurementSource source) {
  // A run that has sent `finished` is only returning: wait for it rather than refuse. Play pressed as a replay ended
  // did nothing when the signal reached the GUI before the thread had returned (seen under load in
  // main_window_test's statusBarTimeAgreesWithTheSlider).
  if (isRunning() && !m_ended) return false;
  wait();
  m_ended = false;
  m_cancel = false;
  m_anchor_log_s.reset();
  m_last_log_s.reset();
  m_thread.reset(QThread::create([this, source = std::move(source)]() mutable { run(std::move(source)); }));
  m_thread->setObjectName(QStringLiteral("log-replay"));
  m_thread->start();
  return true;
}

void LogReplay::cancel() { m_cancel = true; }

void LogReplay::wait() {
  if (m_thread) m_thread->wait();
}

bool LogReplay::isRunning() const { return m_thread && m_thread->isRunning(); }

void LogReplay::setPaused(bool paused) { m_paused = paused; }

void LogReplay::setSpeed(double speed) {
  m_speed = std::max(0.0, speed);
  m_reanchor = true;
}

void LogReplay::run(MeasurementSource source) {
  quint64 count = 0;
  std::optional<double> origin_s;
  double elapsed_s = 0.0;
  bool caught_up = false;
  QElapsedTimer since_report;
  since_report.start();
  while (!m_cancel) {
    std::optional<Measurement> measurement = source.next();
    if (!measurement) break;
    const double time_s = measurementTime_s(*measurement);
    if (!origin_s) {
      origin_s = time_s;
      emit originFound(time_s);
    }
    elapsed_s = time_s - *origin_s;
    // Catching up is the start of a run only: a clock that later jumps back must not make it unpaced again.
    caught_up = caught_up || elapsed_s >= m_options.catch_up_to_s;
    if (caught_up && !holdUntilDue(time_s)) break;
    if (!waitForRoom()) break;
    m_worker.submit(std::move(*measurement));
    if (++count % kProgressEvery == 0 || since_report.elapsed() >= kProgressEvery_ms) {
      report(source, elapsed_s);
      since_report.restart();
    }
  }
  // Once what is still queued is processed, every snapshot is published, so the view ends complete.
  QMetaObject::invokeMethod(&m_worker, &SlamWorker::finishWhenIdle, Qt::QueuedConnection);
  report(source, elapsed_s);
  m_ended = true;
  emit finished(count, m_cancel.load());
}

void LogReplay::report(const MeasurementSource& source, double elapsed_s) {
  if (source.fraction) emit progressChanged(source.fraction());
  emit positionChanged(elapsed_s);
}

// Back-pressure: a replay must not lose data to the drop-oldest bound meant for live devices.
bool LogReplay::waitForRoom() {
  const WorkerStats stats = m_worker.stats();
  const auto limit = static_cast<std::size_t>(m_options.max_queue_fraction * static_cast<double>(stats.queue_capacity));
  while (!m_cancel && m_worker.stats().queued >= std::max<std::size_t>(1, limit)) QThread::msleep(kWaitStep_ms);
  return !m_cancel;
}

// Waits while paused and, when pacing, until the measurement is due. False when cancelled.
bool LogReplay::holdUntilDue(double log_time_s) {
  while (!m_cancel) {
    if (m_paused) {
      m_anchor_log_s.reset();  // the pause is not log time: pace again from the next measurement
      QThread::msleep(kWaitStep_ms);
      continue;
    }
    const double speed = m_speed.load();
    if (speed <= 0.0) return true;
    const bool jumped_back = m_last_log_s && log_time_s < *m_last_log_s - kBackwardJumpRepace_s;
    if (!m_last_log_s || jumped_back || log_time_s > *m_last_log_s) m_last_log_s = log_time_s;
    if (!m_anchor_log_s || m_reanchor.exchange(false) || jumped_back) {
      m_anchor_log_s = log_time_s;
      m_anchor_wall_ms = QDateTime::currentMSecsSinceEpoch();
      return true;
    }
    const qint64 due_ms = m_anchor_wall_ms + static_cast<qint64>((log_time_s - *m_anchor_log_s) * 1000.0 / speed);
    const qint64 now_ms = QDateTime::currentMSecsSinceEpoch();
    if (now_ms >= due_ms) return true;
    QThread::msleep(static_cast<unsigned long>(std::min<qint64>(kWaitStep_ms, due_ms - now_ms)));
  }
  return false;
}

}  // namespace slamr
