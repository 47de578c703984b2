#include "app/workstation/workstation_app.h"

#include <QPointer>

#include "app/workstation/closure_source.h"
#include "app/workstation/device_controller.h"
#include "app/workstation/evaluate_controller.h"
#include "app/workstation/export_controller.h"
#include "app/workstation/navigation_controller.h"
#include "app/workstation/replay_controller.h"
#include "app/workstation/world_tags.h"
#include "core/runtime/slam_worker_host.h"
#include "core/slam/estimator_factory.h"
#include "widgets/tag_table_model.h"

namespace slamr {

Workstation::Workstation(QSettings& settings, SessionPrompts prompts, WorkstationOptions options, QObject* parent)
    : QObject(parent), m_options(options.slam), m_not_localised(prompts.notLocalised) {
  registerRuntimeMetaTypes();
  m_host = std::make_unique<SlamWorkerHost>(&createSlamEstimator, m_options, options.worker);
  m_tags = new TagTableModel(this);
  m_devices = new DeviceController(worker(), logSink(), this);
  m_replay = new ReplayController(*m_host, logSink(), this);
  m_session = new SessionController(worker(), *m_tags, std::move(prompts), logSink(), std::move(options.session), this);
  m_session->setSlamOptions(m_options);
  m_devices->setMeasurementTap(m_session->measurementTap());
  m_export = new ExportController(*m_tags, settings, nullptr);
  m_export->setParent(this);
  m_evaluate = new EvaluateController([this] { return m_options; }, logSink(), nullptr);
  m_evaluate->setParent(this);
  m_navigation = new NavigationController(m_tags, logSink(), this);
  connectControllers();
}

Workstation::~Workstation() {
  // The replay thread and the device threads submit straight into the worker: join them first. Then the
  // session (it joins its rebuild, which feeds the worker too, and writes the tags), then the jobs. Navigation
  // goes first: it drives the base through the devices.
  delete m_navigation;
  delete m_replay;
  delete m_devices;
  // The worker stops before anything that takes its signals goes: deleting a receiver on this thread while the
  // worker thread emits to it races on the connection (ThreadSanitizer saw it for the tag table and the session).
  // Only the session's rebuild still feeds it: it is joined while the worker runs, since its hand-over to a
  // continued run (SlamWorker::continueAtAndWait) waits for the worker.
  m_session->cancelRebuild();
  m_host->stop();
  delete m_session;
  delete m_evaluate;
  delete m_export;
  delete m_tags;
  m_host.reset();
}

void Workstation::start() {
  m_host->start();
  m_session->start();
}

LogSink Workstation::logSink() {
  QPointer<Workstation> self(this);
  return [self](LogLevel level, const std::string& text) {
    if (!self) return;
    // Queued with this object as context: a line still posted when it goes is dropped with it.
    QMetaObject::invokeMethod(
        self.data(),
        [self, level, line = QString::fromStdString(text)] { emit self->message(static_cast<int>(level), line); },
        Qt::QueuedConnection);
  };
}

void Workstation::setDialogParent(QWidget* window) {
  m_export->setWindow(window);
  m_evaluate->setWindow(window);
}

void Workstation::setSlamOptions(const SlamOptions& options) {
  m_options = options;
  m_session->setSlamOptions(options);  // a session records the options its run used
}

SlamWorker& Workstation::worker() const { return *m_host->worker(); }

void Workstation::connectControllers() {
  // Tags the estimator saw join the table (names the user gave are kept).
  connect(
      &worker(), &SlamWorker::landmarksUpdated, m_tags,
      [this](LandmarksPtr landmarks) {
        if (landmarks) m_tags->mergeLandmarks(*landmarks);
      },
      Qt::QueuedConnection);
  m_export->connectWorker(worker());
  // The worker's decision comes back queued: the prompt and the session are the GUI thread's.
  connect(&worker(), &SlamWorker::relocalisationFinished, this, &Workstation::onRelocalised, Qt::QueuedConnection);
  // Evaluate ▸ Cycle-closure test re-runs what was last fed to the worker: a replayed log, an opened session.
  connect(m_replay, &ReplayController::started, m_evaluate,
          [this](const QString& path) { m_evaluate->setSource(ClosureSource::carmenLog(path.toStdString())); });
  connect(m_session, &SessionController::openFinished, m_evaluate, [this](const QString&, bool ok) {
    if (ok) m_evaluate->setSource(ClosureSource::session(m_session->livePath().toStdString()));
  });
  // The worker is about to be reset for another session: nothing may feed it meanwhile.
  connect(m_session, &SessionController::aboutToReplace, this, [this] {
    m_replay->cancelAndWait();
    m_devices->disconnectAll();
  });
  connect(m_devices, &DeviceController::sessionStarting, this, &Workstation::onDeviceSessionStarting);
  connectNavigation();
}

// Navigation drives the base where teleop does; it stops with the session or the base it runs on.
void Workstation::connectNavigation() {
  m_navigation->connectWorker(worker());
  m_navigation->setBaseCheck([this] { return m_devices->isConnected(DeviceRole::Base); });
  // Each step measures its scan's age on the laser's clock (the safety layer refuses to translate on an old one).
  connect(m_devices, &DeviceController::laserClockChanged, m_navigation, &NavigationController::setScanClock);
  connect(m_navigation, &NavigationController::velocityCommanded, m_devices, &DeviceController::setVelocity);
  connect(m_navigation, &NavigationController::emergencyStopRequested, m_devices, &DeviceController::emergencyStop);
  connect(m_session, &SessionController::aboutToReplace, m_navigation, &NavigationController::cancel);
  connect(m_devices, &DeviceController::statusChanged, m_navigation,
          [this](DeviceRole role, const DeviceStatus& status) {
            if (role == DeviceRole::Base && status.state != DeviceState::Connected) m_navigation->cancel();
          });
}

// Emitted (direct) before the first device of the session starts streaming.
void Workstation::onDeviceSessionStarting(const QString& description) {
  m_replay->cancelAndWait();
  // A live run is evaluated from its own recording (the session's autosave file); a simulation is re-run.
  if (!m_devices->isSimulating()) m_evaluate->setSource(ClosureSource::session(m_session->livePath().toStdString()));
  // A session with measurements (opened, recovered or recorded) keeps its map: mapping continues.
  const bool continues = m_session->continueMapping();
  // Reset before the first live measurement is queued, or the reset would throw it away.
  if (!continues) worker().resetAndWait(m_options);
  // Where the robot stands in the session's map is found before anything maps: never a second copy.
  if (continues) {
    m_run_first_measurement = m_session->measurementCount();
    m_run_start_measurement = m_run_first_measurement;
    worker().beginRelocalisationAndWait();
  }
  emit liveSessionStarting(description, continues);
  if (continues) emit relocalisationStarted();
}

// Retry: the worker looks again from the measurements that come next (it never blocks the GUI thread for it).
void Workstation::beginRelocalisation() {
  m_run_first_measurement = m_session->measurementCount();
  QMetaObject::invokeMethod(&worker(), &SlamWorker::beginRelocalisation, Qt::QueuedConnection);
  emit relocalisationStarted();
}

void Workstation::onRelocalised(bool localised, const QString& text, double score, const Pose2D& start_map,
                                double start_time_s) {
  emit relocalisationFinished(localised, text, score);
  if (localised) {
    // The session keeps where the run joined its map, so the continued run can be placed again (session format v3),
    // and where the run began (v4): a rebuild skips what it recorded before a Retry, as the worker dropped it.
    m_session->recordRelocalisation(
        RelocalisationRecord{m_run_first_measurement, start_time_s, start_map, score, m_run_start_measurement});
    return;
  }
  if (!m_not_localised) return;
  if (m_not_localised(text) == RelocalisationChoice::Retry) return beginRelocalisation();
  // A new session stops the devices (aboutToReplace): the operator starts the robot again on an empty map.
  if (!m_session->newSession()) emit relocalisationAbandoned();
}

void Workstation::startSimulation(const SimulationRequest& request) {
  // In a session this window recorded, a simulated robot starts over at the world's start pose: a new session. In
  // one opened from a file it is placed like a real robot, by relocalisation in the session's map.
  if (m_session->hasMeasurements() && !m_session->continuesStoredRun() && !m_session->newSession()) return;
  QString error;
  const int named = preloadWorldTagNames(*m_tags, request.world, &error);
  if (named < 0) {
    emit message(static_cast<int>(LogLevel::Error), tr("Simulate: %1").arg(error));
    return;
  }
  if (named > 0) {
    emit message(static_cast<int>(LogLevel::Info),
                 tr("%1 tag name(s) suggested by world %2").arg(named).arg(request.world));
  }
  // Evaluate scores this very run: its live recording against the simulator's truth of it.
  SimulationRequest with_truth = request;
  with_truth.ground_truth_path = m_session->livePath() + QStringLiteral(".truth.txt");
  m_evaluate->setSource(request.drive.isEmpty()
                            ? ClosureSource{}
                            : ClosureSource::simulation(m_session->livePath().toStdString(),
                                                        request.world.toStdString(),
                                                        with_truth.ground_truth_path.toStdString()));
  m_devices->startSimulation(with_truth);
}

}  // namespace slamr
