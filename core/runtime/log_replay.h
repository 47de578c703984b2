#pragma once
// Replays a recorded measurement stream into a SlamWorker on a thread of its own, so live and
// replayed runs share one path. Unlike a live device it never lets the worker's queue overflow:
// it waits while the queue is nearly full. Optional pacing replays at k × the log's own speed;
// pause and speed may change while it runs. A start can first catch up, as fast as the worker
// goes, to a point in the log (a seek: the SLAM state depends on the whole path before it).
#include <QObject>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "core/types/measurements.h"

class QThread;

namespace slamr {

class SlamWorker;

struct ReplayOptions {
  double speed = 0.0;              // 0: as fast as the worker keeps up; k > 0: k × real time
  double max_queue_fraction = 0.5; // wait while the worker's queue is fuller than this
  double catch_up_to_s = 0.0;      // log time (since the first measurement) fed unpaced before pacing starts
};

// The stream to replay: next() until nullopt; fraction() in [0, 1] for progress.
struct MeasurementSource {
  std::function<std::optional<Measurement>()> next;
  std::function<double()> fraction;
};
// Makes the same stream again from its start (a seek replays from the start).
using MeasurementSourceFactory = std::function<MeasurementSource()>;

class LogReplay : public QObject {
  Q_OBJECT

 public:
  LogReplay(SlamWorker& worker, const ReplayOptions& options, QObject* parent = nullptr);
  ~LogReplay() override;  // cancels and waits for the thread

  // Call while no replay runs (the replay thread reads them); the speed also changes with setSpeed().
  void setOptions(const ReplayOptions& options);
  // Starts replaying on a new thread; false if a replay is already running.
  bool start(MeasurementSource source);
  void cancel();
  void wait();  // until the replay thread has ended (after cancel() it ends within a few ms)
  bool isRunning() const;

  // Thread-safe, also while running. A pause holds the next measurement back (not during a catch-up)
  // and lasts across start(); pacing restarts from the measurement after a pause or a new speed.
  void setPaused(bool paused);
  bool isPaused() const { return m_paused.load(); }
  void setSpeed(double speed);
  double speed() const { return m_speed.load(); }

 signals:
  // Emitted from the replay thread; connect with Qt::QueuedConnection (automatic for QObjects elsewhere).
  void progressChanged(double fraction);
  void positionChanged(double elapsed_s);  // log time since the first measurement
  // Once per run, before the first measurement reaches the worker: the time positions count from, so a
  // pose's time reads as the same position (the status bar's clock agrees with the seek slider).
  void originFound(double first_time_s);
  void finished(quint64 measurements, bool cancelled);

 private:
  void run(MeasurementSource source);
  bool waitForRoom();
  bool holdUntilDue(double log_time_s);
  void report(const MeasurementSource& source, double elapsed_s);

  SlamWorker& m_worker;
  ReplayOptions m_options;
  std::unique_ptr<QThread> m_thread;
  std::atomic<bool> m_cancel{false};
  std::atomic<bool> m_ended{false};  // the run sent `finished` and is returning
  std::atomic<bool> m_paused{false};
  std::atomic<double> m_speed{0.0};
  std::atomic<bool> m_reanchor{false};  // the speed changed: pace from the next measurement
  // Pacing state, replay thread only: the log time and wall time pacing counts from.
  std::optional<double> m_anchor_log_s;
  qint64 m_anchor_wall_ms = 0;
  std::optional<double> m_last_log_s;  // the latest log time paced so far, to see a backward jump
};

}  // namespace slamr
