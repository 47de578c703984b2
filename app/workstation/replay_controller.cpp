#include "app/workstation/replay_controller.h"

#include <QThread>

#include <algorithm>

#include "core/io/carmen_reader.h"

namespace slamr {
namespace {

// Reopens the log for every run; a file gone since open() replays as empty, with the reason logged.
// Only the first reading reports bad lines: a seek or the length probe would repeat them.
MeasurementSourceFactory carmenFactory(const std::string& path, const LogSink& log) {
  auto readings = std::make_shared<std::atomic<int>>(0);
  return [path, log, readings]() -> MeasurementSource {
    const LogSink line_log = readings->fetch_add(1) == 0 ? log : LogSink{};
    auto reader = CarmenReader::open(path, CarmenReadOptions{}, line_log);
    if (!reader) {
      logTo(log, LogLevel::Error, reader.error().message);
      return {[] { return std::optional<Measurement>{}; }, [] { return 1.0; }};
    }
    auto shared = std::make_shared<CarmenReader>(std::move(*reader));
    return {[shared] { return shared->next(); }, [shared] { return shared->progressFraction(); }};
  };
}

}  // namespace

ReplayController::ReplayController(SlamWorkerHost& host, LogSink log, QObject* parent)
    : QObject(parent), m_host(host), m_log(std::move(log)), m_replay(*host.worker(), ReplayOptions{}) {
  connect(&m_replay, &LogReplay::progressChanged, this, [this](double fraction) {
    if (isLatestRun()) emit progressChanged(fraction);
  });
  connect(&m_replay, &LogReplay::positionChanged, this, [this](double elapsed_s) {
    if (isLatestRun()) emit positionChanged(elapsed_s);
  });
  connect(&m_replay, &LogReplay::originFound, this, [this](double first_time_s) {
    if (isLatestRun()) emit originKnown(first_time_s);
  });
  connect(&m_replay, &LogReplay::finished, this, [this](quint64 n, bool cancelled) {
    const bool latest = isLatestRun();
    ++m_runs_finished;
    if (latest) emit finished(m_name, n, cancelled);
  });
}

ReplayController::~ReplayController() {
  m_probe_cancel = true;
  if (m_probe) m_probe->wait();
}

bool ReplayController::checkLog(const QString& path) const {
  auto reader = CarmenReader::open(path.toStdString(), CarmenReadOptions{}, LogSink{});
  if (!reader) logTo(m_log, LogLevel::Error, reader.error().message);
  return reader.has_value();
}

bool ReplayController::open(const QString& path, const SlamOptions& options, double speed) {
  // Refuse a file that is not a log before anything is stopped or reset.
  if (!checkLog(path)) return false;
  return openSource(path, carmenFactory(path.toStdString(), m_log), options, speed);
}

bool ReplayController::openSource(const QString& name, MeasurementSourceFactory factory, const SlamOptions& options,
                                  double speed) {
  if (!factory) return false;
  cancelAndWait();
  m_name = name;
  m_factory = std::move(factory);
  m_options = options;
  m_replay.setSpeed(speed);
  setPaused(false);  // a new replay plays
  resetWorker();
  startRun(0.0);
  measureDuration();
  emit started(name);
  return true;
}

void ReplayController::cancel() { m_replay.cancel(); }

void ReplayController::setPaused(bool paused) {
  if (paused == m_replay.isPaused()) return;
  m_replay.setPaused(paused);
  emit pausedChanged(paused);
}

void ReplayController::setSpeed(double speed) { m_replay.setSpeed(speed); }

void ReplayController::seek(double target_s) {
  if (!m_factory) return;
  cancelAndWait();
  resetWorker();
  startRun(std::max(0.0, target_s));
  emit seekStarted(target_s);
}

void ReplayController::cancelAndWait() {
  m_replay.cancel();
  m_replay.wait();  // the replay thread notices the cancel within a wait step
}

// Before the first measurement is queued, or the reset would throw it away.
void ReplayController::resetWorker() { m_host.worker()->resetAndWait(m_options); }

void ReplayController::startRun(double catch_up_to_s) {
  ReplayOptions replay_options;
  replay_options.speed = m_replay.speed();
  replay_options.catch_up_to_s = catch_up_to_s;
  m_replay.setOptions(replay_options);
  if (m_replay.start(m_factory())) ++m_runs_started;
}

// Reads the stream once without the estimator: first to last measurement time.
void ReplayController::measureDuration() {
  m_probe_cancel = true;
  if (m_probe) m_probe->wait();
  m_probe_cancel = false;
  m_duration_s = 0.0;
  const quint64 generation = ++m_probe_generation;
  m_probe.reset(QThread::create([this, generation, factory = m_factory] {
    MeasurementSource source = factory();
    std::optional<double> first_s;
    double last_s = 0.0;
    while (!m_probe_cancel) {
      const std::optional<Measurement> m = source.next();
      if (!m) break;
      const double t = measurementTime_s(*m);
      if (!first_s) first_s = last_s = t;
      last_s = std::max(last_s, t);
    }
    if (m_probe_cancel || !first_s) return;
    const double duration_s = last_s - *first_s;
    QMetaObject::invokeMethod(this, [this, generation, duration_s] {
      if (generation != m_probe_generation) return;
      m_duration_s = duration_s;
      emit durationKnown(duration_s);
    }, Qt::QueuedConnection);
  }));
  m_probe->setObjectName(QStringLiteral("replay-length"));
  m_probe->start();
}

}  // namespace slamr
