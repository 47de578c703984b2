#pragma once
// Replays a recorded stream through the SLAM worker on a thread so the map grows live: File → Open
// CARMEN log, or any re-creatable MeasurementSource (a saved session). Play/pause and speed apply
// while running; a seek resets the worker and replays from the start, as fast as it goes, up to the
// target (the SLAM state depends on the whole path), then goes on at the chosen speed. The log's
// length is measured on a thread of its own so the seek bar can show it.
#include <QObject>

#include <atomic>
#include <memory>

#include "core/common/log_sink.h"
#include "core/runtime/log_replay.h"
#include "core/runtime/slam_worker_host.h"

class QThread;

namespace slamr {

class ReplayController : public QObject {
  Q_OBJECT

 public:
  ReplayController(SlamWorkerHost& host, LogSink log, QObject* parent = nullptr);
  ~ReplayController() override;

  // A CARMEN log. Stops any running replay first. False (with the reason logged) when the file is refused.
  bool open(const QString& path, const SlamOptions& options, double speed);
  // Whether open() would take the file, without stopping anything; the reason is logged when not.
  bool checkLog(const QString& path) const;
  // Any stream, named for the status bar and the log; `factory` is called again for every seek and once
  // to measure the length. A new replay starts playing (not paused).
  bool openSource(const QString& name, MeasurementSourceFactory factory, const SlamOptions& options, double speed);
  void cancel();
  // cancel(), then joins the replay thread, so that whoever takes the worker next (the devices, a new session)
  // is not fed by it. It may block the caller for one wait step of the replay (a few ms): the replay thread
  // never waits on the GUI thread, so this cannot deadlock.
  void cancelAndWait();
  bool isRunning() const { return m_replay.isRunning(); }
  bool hasSource() const { return static_cast<bool>(m_factory); }

  bool isPaused() const { return m_replay.isPaused(); }
  double speed() const { return m_replay.speed(); }
  double duration_s() const { return m_duration_s; }  // 0 until measured

 public slots:
  void setPaused(bool paused);
  void setSpeed(double speed);
  // `target_s`: log time since the first measurement. Works after the end too (replays again).
  void seek(double target_s);

 signals:
  void started(const QString& name);
  void progressChanged(double fraction);
  void positionChanged(double elapsed_s);
  void originKnown(double first_time_s);  // the log time positions count from (each run, before its poses)
  void durationKnown(double duration_s);
  void seekStarted(double target_s);
  void pausedChanged(bool paused);
  void finished(const QString& name, quint64 measurements, bool cancelled);

 private:
  void resetWorker();
  void startRun(double catch_up_to_s);
  void measureDuration();
  bool isLatestRun() const { return m_runs_finished + 1 == m_runs_started; }

  SlamWorkerHost& m_host;
  LogSink m_log;
  LogReplay m_replay;
  QString m_name;
  MeasurementSourceFactory m_factory;
  SlamOptions m_options;
  // Each run ends with one finished(); signals of a run a seek cut short are not passed on.
  quint64 m_runs_started = 0;
  quint64 m_runs_finished = 0;
  double m_duration_s = 0.0;
  std::unique_ptr<QThread> m_probe;
  std::atomic<bool> m_probe_cancel{false};
  quint64 m_probe_generation = 0;
};

}  // namespace slamr
