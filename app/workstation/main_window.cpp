#include "app/workstation/main_window.h"

#include <numbers>

#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QPushButton>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>

#include "app/workstation/app_icon.h"
#include "app/workstation/device_controller.h"
#include "app/workstation/device_detection.h"
#include "app/workstation/evaluate_controller.h"
#include "app/workstation/export_controller.h"
#include "app/workstation/navigation_ui.h"
#include "app/workstation/preferences_dialog.h"
#include "app/workstation/replay_controller.h"
#include "app/workstation/session_controller.h"
#include "app/workstation/session_menu.h"
#include "app/workstation/status_bar_controller.h"
#include "app/workstation/world_tags.h"
#include "app/workstation/workstation_app.h"
#include "widgets/device_detection_panel.h"
#include "widgets/device_panel.h"
#include "widgets/log_console.h"
#include "widgets/qt_message_forwarder.h"
#include "widgets/map_canvas.h"
#include "widgets/replay_bar.h"
#include "widgets/tag_canvas_controller.h"
#include "widgets/tag_panel.h"
#include "widgets/tag_table_model.h"
#include "widgets/teleop_pad.h"

namespace slamr {

MainWindow::MainWindow(QSettings& settings, QWidget* parent) : QMainWindow(parent), m_settings(settings) {
  setWindowTitle(tr("SLAM-R Workstation"));
  setWindowIcon(applicationIcon());
  QStringList problems;
  const Preferences preferences = loadPreferences(m_settings, deviceChoices(), &problems);
  WorkstationOptions options;
  options.slam = preferences.slam;
  m_app = new Workstation(m_settings, dialogSessionPrompts(*this, m_settings), options, this);
  m_app->setDialogParent(this);
  m_tags = m_app->tags();
  m_devices = m_app->devices();
  m_replay = m_app->replay();
  m_session = m_app->sessions();
  m_export = m_app->exporter();
  m_evaluate = m_app->evaluator();

  m_canvas = new MapCanvas(this);
  setCentralWidget(m_canvas);
  m_status = new StatusBarController(*statusBar(), this);
  createDocks();
  connect(m_app, &Workstation::message, m_log, &LogConsole::appendLine);
  applyPreferences(preferences);
  m_devices->addPanel(*m_device_panels[0], DeviceRole::Laser);
  m_devices->addPanel(*m_device_panels[1], DeviceRole::Rfid);
  m_devices->addPanel(*m_device_panels[2], DeviceRole::Base);
  m_devices->attachTeleop(*m_teleop);
  m_detection = new DeviceDetection(*m_devices, m_app->logSink(), {}, this);
  m_detection->attach(*m_detection_panel);
  m_tag_canvas =
      new TagCanvasController(*m_tags, *m_tag_panel->view()->selectionModel(), *m_canvas, m_tag_panel->view(), this);
  m_navigation = new NavigationUi(*this, *m_app->navigation(), *m_canvas, *m_tag_panel, *m_teleop);
  connectWorker();
  connectDevices();
  connectReplayBar();
  connectSession();
  createMenus();
  restoreLayout();
  m_app->start();
  for (const QString& problem : problems) log(int(LogLevel::Warning), tr("settings: %1").arg(problem));
  log(int(LogLevel::Info), tr("Ready. File → Open CARMEN log… replays a log through the SLAM worker."));
}

MainWindow::~MainWindow() {
  // Its threads (worker, replay, devices, session) stop here, before the widgets they report to are deleted;
  // the port probes first, as they report to the device controller.
  delete m_detection;
  delete m_app;
}

void MainWindow::createDocks() {
  auto* device_box = new QWidget;
  auto* device_layout = new QVBoxLayout(device_box);
  auto* simulate = new QPushButton(tr("Simulate…"));
  simulate->setObjectName(QStringLiteral("simulateButton"));
  simulate->setToolTip(tr("Run the built-in simulator (slamr sim) and connect every device to it"));
  connect(simulate, &QPushButton::clicked, this, &MainWindow::startSimulationWithDialog);
  device_layout->addWidget(simulate);
  m_detection_panel = new DeviceDetectionPanel;
  device_layout->addWidget(m_detection_panel);
  const std::vector<DeviceChoice> choices = deviceChoices();
  for (std::size_t i = 0; i < choices.size(); ++i) {
    m_device_panels[i] = new DevicePanel(choices[i].name, choices[i].baud_rates, choices[i].default_baud_rate);
  }
  for (DevicePanel* panel : m_device_panels) device_layout->addWidget(panel);
  device_layout->addStretch();
  auto* scroll = new QScrollArea;
  scroll->setWidget(device_box);
  scroll->setWidgetResizable(true);
  auto* devices = new QDockWidget(tr("Devices"), this);
  devices->setObjectName(QStringLiteral("devicesDock"));
  devices->setWidget(scroll);
  addDockWidget(Qt::LeftDockWidgetArea, devices);

  auto* teleop_dock = new QDockWidget(tr("Teleop"), this);
  teleop_dock->setObjectName(QStringLiteral("teleopDock"));
  m_teleop = new TeleopPad;
  teleop_dock->setWidget(m_teleop);
  addDockWidget(Qt::LeftDockWidgetArea, teleop_dock);

  m_tag_panel = new TagPanel(*m_tags);
  auto* tags = new QDockWidget(tr("Tags"), this);
  tags->setObjectName(QStringLiteral("tagsDock"));
  tags->setWidget(m_tag_panel);
  addDockWidget(Qt::RightDockWidgetArea, tags);

  m_log = new LogConsole(this);
  addDockWidget(Qt::BottomDockWidgetArea, m_log);
  m_qt_messages = std::make_unique<QtMessageForwarder>(m_log->sink());  // e.g. QSerialPort's, from the device thread
  connect(m_tag_panel, &TagPanel::message, m_log, &LogConsole::appendLine);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  new SessionMenu(*file, *this, *m_session, m_settings, this);
  file->addSeparator();
  file->addAction(tr("&Open CARMEN log…"), QKeySequence::Open, this, &MainWindow::openLogWithDialog);
  file->addAction(tr("&Stop replay"), this, [this] { m_replay->cancel(); });
  file->addSeparator();
  file->addAction(tr("&Import tags…"), m_tag_panel, &TagPanel::importWithDialog);
  file->addAction(tr("&Export tags…"), m_tag_panel, &TagPanel::exportWithDialog);
  m_export->addMenu(*file);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = m_tags->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = m_tags->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  QAction* preferences = edit->addAction(tr("&Preferences…"), QKeySequence::Preferences, this, &MainWindow::editPreferences);
  preferences->setObjectName(QStringLiteral("preferencesAction"));
  preferences->setMenuRole(QAction::PreferencesRole);

  QMenu* devices = menuBar()->addMenu(tr("&Devices"));
  QAction* simulate = devices->addAction(tr("&Simulate…"), this, &MainWindow::startSimulationWithDialog);
  simulate->setObjectName(QStringLiteral("simulateAction"));
  devices->addAction(tr("&Disconnect all"), this, &MainWindow::stopDevices);
  m_navigation->addMenu(*menuBar());
  m_evaluate->addMenu(*menuBar());

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Fit to content"), QKeySequence(Qt::Key_F), m_canvas, &MapCanvas::fitToContent);
  view->addAction(tr("Zoom &in"), QKeySequence::ZoomIn, m_canvas, &MapCanvas::zoomIn);
  view->addAction(tr("Zoom &out"), QKeySequence::ZoomOut, m_canvas, &MapCanvas::zoomOut);
  QAction* follow = view->addAction(tr("Follow the &robot"));
  follow->setShortcut(QKeySequence(Qt::Key_R));
  follow->setCheckable(true);
  connect(follow, &QAction::toggled, m_canvas, &MapCanvas::setFollowRobot);
  connect(m_canvas, &MapCanvas::followRobotChanged, follow, &QAction::setChecked);
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());
  view->addAction(m_replay_bar->toggleViewAction());
}

// The laser, the RFID reader and the base: the panels offer these rates, the preferences their defaults.
std::vector<DeviceChoice> MainWindow::deviceChoices() const {
  return {{QStringLiteral("laser"), tr("Laser (URG, SCIP 2.0)"), {19200, 57600, 115200, 250000, 500000, 750000}, 115200},
          {QStringLiteral("rfid"), tr("RFID reader (ID-12)"), {9600}, 9600},
          {QStringLiteral("base"), tr("Base (P2OS)"), {9600, 19200, 38400, 57600, 115200}, 9600}};
}

void MainWindow::editPreferences() {
  PreferencesDialog dialog(m_settings, deviceChoices(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  applyPreferences(dialog.preferences());
  log(int(LogLevel::Info), tr("Preferences saved; SLAM options apply from the next replay or session."));
}

// The worker keeps the options it runs with: new ones reach it at the next replay or device session (a seek
// keeps the options of the run it seeks in, so its map stays comparable).
void MainWindow::applyPreferences(const Preferences& preferences) {
  m_app->setSlamOptions(preferences.slam);
  m_replay_speed = preferences.replay_speed;
  for (std::size_t i = 0; i < preferences.devices.size() && i < std::size(m_device_panels); ++i) {
    DevicePanel* panel = m_device_panels[i];
    if (panel->state() == DeviceState::Connected || panel->state() == DeviceState::Connecting) continue;
    if (!preferences.devices[i].port.isEmpty()) panel->setPort(preferences.devices[i].port);
    panel->setBaudRate(preferences.devices[i].baud_rate);
  }
}

void MainWindow::connectReplayBar() {
  m_replay_bar = new ReplayBar(this);
  addToolBar(Qt::BottomToolBarArea, m_replay_bar);
  m_replay_bar->hide();
  connect(m_replay_bar, &ReplayBar::pauseToggled, this, [this](bool paused) {
    // Play after the end replays from the start, as a media player does.
    if (!paused && !m_replay->isRunning() && m_replay->hasSource()) m_replay->seek(0.0);
    else m_replay->setPaused(paused);
  });
  connect(m_replay, &ReplayController::finished, m_replay_bar, [this](const QString&, quint64, bool) {
    if (!m_replay->isRunning()) m_replay_bar->setPaused(true);  // shows Play
  });
  connect(m_replay_bar, &ReplayBar::speedChosen, m_replay, &ReplayController::setSpeed);
  connect(m_replay_bar, &ReplayBar::seekRequested, m_replay, &ReplayController::seek);
  connect(m_replay, &ReplayController::pausedChanged, m_replay_bar, &ReplayBar::setPaused);
  connect(m_replay, &ReplayController::positionChanged, m_replay_bar, &ReplayBar::setPosition);
  connect(m_replay, &ReplayController::durationKnown, m_replay_bar, &ReplayBar::setDuration);
  connect(m_replay, &ReplayController::started, m_replay_bar, [this] {
    m_replay_bar->reset();
    m_replay_bar->setSpeed(m_replay->speed());
    m_replay_bar->setPaused(m_replay->isPaused());
    m_replay_bar->show();
  });
  connect(m_replay, &ReplayController::seekStarted, this, [this](double target_s) {
    m_replay_bar->setPaused(m_replay->isPaused());
    m_canvas->clear();  // the map is rebuilt from the start of the log
    m_status->resetRun();
    m_reported_drops = 0;
    m_status->setSessionState(tr("seeking to %1 s").arg(target_s, 0, 'f', 1));
  });
}

void MainWindow::connectWorker() {
  SlamWorker* worker = &m_app->worker();
  constexpr auto queued = Qt::QueuedConnection;  // the worker lives on its own thread
  // While a session's stored map is shown (its measurements being replayed), the worker's partial maps wait.
  connect(worker, &SlamWorker::mapUpdated, m_canvas, [this](GridSnapshotPtr map) {
    if (!m_session->holdsStoredView()) m_canvas->setMap(std::move(map));
  }, queued);
  connect(worker, &SlamWorker::poseUpdated, m_canvas, &MapCanvas::setRobotPose, queued);
  connect(worker, &SlamWorker::trajectoryUpdated, m_canvas, [this](TrajectoryPtr trajectory) {
    if (!m_session->holdsStoredView()) m_canvas->setTrajectory(std::move(trajectory));
  }, queued);
  connect(worker, &SlamWorker::laserScanUpdated, m_canvas, &MapCanvas::setLaserScan, queued);
  connect(worker, &SlamWorker::poseUpdated, m_status, &StatusBarController::onPose, queued);
  connect(worker, &SlamWorker::mapUpdated, m_status, &StatusBarController::onMap, queued);
  connect(worker, &SlamWorker::statsUpdated, m_status, &StatusBarController::onStats, queued);
  connect(worker, &SlamWorker::statsUpdated, this, [this](WorkerStats stats) {
    if (stats.dropped <= m_reported_drops) return;
    log(int(LogLevel::Warning), tr("SLAM input queue full: %1 measurement(s) dropped so far").arg(stats.dropped));
    m_reported_drops = stats.dropped;
  }, queued);
  // Bad SLAM input (NaN, odometry jumps, time going back): the estimator words and rate-limits it.
  connect(worker, &SlamWorker::warning, this, [this](const QString& message) { log(int(LogLevel::Warning), message); },
          queued);
  connect(m_canvas, &MapCanvas::cursorWorldPositionChanged, m_status, &StatusBarController::onCursor);
  connect(m_export, &ExportController::message, m_log, &LogConsole::appendLine);
  connect(m_evaluate, &EvaluateController::message, m_log, &LogConsole::appendLine);
  connect(m_replay, &ReplayController::started, this, [this](const QString& path) {
    m_canvas->clear();
    m_status->resetRun();
    m_status->setReplayPaused(m_replay->isPaused());
    m_reported_drops = 0;
    m_status->setSessionState(tr("replaying %1").arg(QFileInfo(path).fileName()));
    log(int(LogLevel::Info), tr("Replaying %1").arg(path));
  });
  connect(m_replay, &ReplayController::progressChanged, m_status, &StatusBarController::setReplayProgress);
  connect(m_replay, &ReplayController::pausedChanged, m_status, &StatusBarController::setReplayPaused);
  connect(m_replay, &ReplayController::originKnown, m_status, &StatusBarController::setTimeOrigin);
  connect(m_replay, &ReplayController::finished, this, [this](const QString& path, quint64 n, bool cancelled) {
    const QString name = QFileInfo(path).fileName();
    m_status->setSessionState(cancelled ? tr("replay of %1 stopped").arg(name) : tr("replayed %1").arg(name));
    log(int(LogLevel::Info), tr("%1: %2 measurements replayed%3").arg(name).arg(n).arg(cancelled ? tr(" (stopped)") : QString()));
  });
}

// A continued run is first placed in the session's map (Workstation::relocalisationStarted): the status bar and a
// banner over the map say so until it is, and what was decided.
void MainWindow::connectRelocalisation() {
  connect(m_app, &Workstation::relocalisationStarted, this, [this] {
    showRelocalisationState(tr("localising…"),
                            tr("localising… (the robot is being placed in %1's map)").arg(m_session->displayName()));
    log(int(LogLevel::Info),
        tr("Localising the robot in session %1 before mapping goes on").arg(m_session->displayName()));
  });
  connect(m_app, &Workstation::relocalisationFinished, this, [this](bool localised, const QString& text, double score) {
    log(int(localised ? LogLevel::Info : LogLevel::Warning), text);
    if (!localised)
      return showRelocalisationState(tr("not localised"), tr("not localised: nothing of this run is mapped"));
    const QString state = tr("localised (score %1)").arg(score, 0, 'f', 2);
    m_relocalisation_state.clear();
    m_status->setSessionState(state);
    m_canvas->setBanner(state);
    // Said for a moment over the map, then the map is the live one again.
    QTimer::singleShot(5000, m_canvas, [canvas = m_canvas, state] {
      if (canvas->banner() == state) canvas->setBanner(QString());
    });
  });
  connect(m_app, &Workstation::relocalisationAbandoned, this, [this] {
    showRelocalisationState(tr("not localised"),
                            tr("not localised: nothing is mapped (start the robot again, or File ▸ New session)"));
  });
  connect(m_session, &SessionController::cleared, this, [this] { showRelocalisationState(QString(), QString()); });
}

void MainWindow::showRelocalisationState(const QString& state, const QString& banner) {
  m_relocalisation_state = state;
  if (!state.isEmpty()) m_status->setSessionState(state);
  m_canvas->setBanner(banner);
}

void MainWindow::connectDevices() {
  // The replay has ended and the worker is reset (or goes on with the open session) by now.
  connect(m_app, &Workstation::liveSessionStarting, this, [this](const QString& description, bool continues) {
    m_replay_bar->hide();  // its seek would reset the worker under the live session
    m_status->setSessionState(description);
    if (continues) {
      log(int(LogLevel::Info), tr("Mapping continues in session %1 (File → New session starts a fresh map)")
                                   .arg(m_session->displayName()));
      return;
    }
    m_canvas->clear();
    m_status->resetRun();
    m_reported_drops = 0;
  });
  connectRelocalisation();
  // A simulated room is a few metres wide in a 20 m grid: Fit frames the known cells, so once the first map
  // with any is drawn the view fits the room and keeps fitting as it grows (the first map is often empty).
  connect(
      &m_app->worker(), &SlamWorker::mapUpdated, this,
      [this] {
        if (!m_zoom_on_next_map || !m_canvas->contentBounds()) return;
        m_zoom_on_next_map = false;
        m_canvas->fitToContent();
      },
      Qt::QueuedConnection);
  connect(m_devices, &DeviceController::simulationStarted, this, [this](const QString& world) {
    m_zoom_on_next_map = true;
    const QString simulating = tr("simulating %1").arg(world);
    m_status->setSessionState(m_relocalisation_state.isEmpty() ? simulating
                                                               : m_relocalisation_state);  // being placed: that first
    log(int(LogLevel::Info), tr("Simulator running: world %1").arg(world));
  });
}

void MainWindow::connectSession() {
  connect(m_session, &SessionController::openStarted, this, [this](const QString& path) {
    m_status->setSessionState(tr("opening %1…").arg(QFileInfo(path).fileName()));
  });
  connect(m_session, &SessionController::openFinished, this, [this](const QString& path, bool ok) {
    if (!ok) m_status->setSessionState(tr("could not open %1").arg(QFileInfo(path).fileName()));
  });
  connect(m_session, &SessionController::cleared, this, [this] {
    m_canvas->clear();
    m_status->resetRun();
    m_status->setSessionState(tr("new session"));
  });
  connect(m_session, &SessionController::restored, this, [this](GridSnapshotPtr map, TrajectoryPtr trajectory) {
    m_canvas->clear();
    m_status->resetRun();
    if (map) m_canvas->setMap(map);
    m_canvas->setTrajectory(trajectory);
    if (!trajectory->empty()) m_canvas->setRobotPose(trajectory->back().time_s, trajectory->back().pose);
    m_canvas->fitToContent();
    m_status->setSessionState(tr("session %1").arg(m_session->displayName()));
  });
  connect(m_session, &SessionController::saveStarted, this, [this](const QString& path) {
    m_status->setSessionState(tr("saving %1…").arg(QFileInfo(path).fileName()));
  });
  connect(m_session, &SessionController::saveFinished, this, [this](const QString& path, bool ok) {
    const QString name = QFileInfo(path).fileName();
    m_status->setSessionState(ok ? tr("saved %1").arg(name) : tr("could not save %1").arg(name));
  });
  connect(m_session, &SessionController::rebuildProgress, this, [this](double fraction) {
    m_status->setSessionState(tr("rebuilding the session %1%").arg(qRound(fraction * 100.0)));
  });
  connect(m_session, &SessionController::rebuildChecked, this,
          [this](bool same, double max_m, double max_heading_rad, quint64 poses) {
            if (same) {
              log(int(LogLevel::Info), tr("Session rebuilt: the same map and trajectory as saved (%1 poses)").arg(poses));
              return;
            }
            const QString text =
                tr("The rebuild of this session differs from the saved map by up to %1 mm and %2° (%3 poses compared). "
                   "The saved map stays on screen; connecting the devices continues from the rebuilt estimate.")
                    .arg(max_m * 1000.0, 0, 'f', 1)
                    .arg(max_heading_rad * 180.0 / std::numbers::pi, 0, 'f', 2)
                    .arg(poses);
            log(int(LogLevel::Warning), text);
            m_status->setSessionState(tr("session %1: saved map shown (rebuild differs)").arg(m_session->displayName()));
          });
  connect(m_session, &SessionController::rebuildFinished, this, [this](quint64 n, bool cancelled) {
    m_status->setSessionState(tr("session %1").arg(m_session->displayName()));
    log(int(LogLevel::Info), tr("Session rebuilt from %1 measurement(s)%2").arg(n).arg(cancelled ? tr(" (stopped)") : QString()));
  });
}

void MainWindow::offerSessionRecovery() { m_session->offerRecovery(); }

void MainWindow::startSimulation(const SimulationRequest& request) { m_app->startSimulation(request); }

void MainWindow::startSimulationWithDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Simulate"));
  auto* form = new QFormLayout(&dialog);
  auto* world = new QComboBox;
  world->addItems(shippedWorlds());
  world->setCurrentText(m_settings.value(QStringLiteral("sim/world"), QStringLiteral("square_8_objects")).toString());
  auto* drive = new QCheckBox(tr("The robot follows the world's drive script"));
  drive->setChecked(m_settings.value(QStringLiteral("sim/drive"), false).toBool());
  auto* speed = new QDoubleSpinBox;
  speed->setRange(0.25, 8.0);
  speed->setSingleStep(0.5);
  speed->setSuffix(QStringLiteral(" ×"));
  speed->setValue(m_settings.value(QStringLiteral("sim/speed"), 1.0).toDouble());
  form->addRow(tr("World"), world);
  form->addRow(drive);
  form->addRow(tr("Speed"), speed);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;
  m_settings.setValue(QStringLiteral("sim/world"), world->currentText());
  m_settings.setValue(QStringLiteral("sim/drive"), drive->isChecked());
  m_settings.setValue(QStringLiteral("sim/speed"), speed->value());
  SimulationRequest request;
  request.world = world->currentText();
  if (drive->isChecked()) {
    if (hasShippedDrive(request.world)) request.drive = request.world;
    else log(int(LogLevel::Warning), tr("World %1 ships no drive script: drive it with the teleop pad").arg(request.world));
  }
  request.speed = speed->value();
  startSimulation(request);
}

void MainWindow::stopDevices() {
  m_devices->disconnectAll();
  m_status->setSessionState(tr("devices disconnected"));
}

// A log is a new document: a file that is no log changes nothing; otherwise unsaved changes are asked
// about, then a new session starts (the old session's tags and map go with it) and the log replays into it.
void MainWindow::openLog(const QString& path) {
  if (!m_replay->checkLog(path)) {
    statusBar()->showMessage(tr("Could not open %1 (see the log)").arg(path), 5000);
    return;
  }
  if (!m_session->newSession()) return;
  m_session->yieldWorker();
  if (!m_replay->open(path, m_app->slamOptions(), m_replay_speed)) {
    statusBar()->showMessage(tr("Could not open %1 (see the log)").arg(path), 5000);
  }
}

void MainWindow::openLogWithDialog() {
  const QString dir = m_settings.value(QStringLiteral("replay/last_dir")).toString();
  const QString path = QFileDialog::getOpenFileName(this, tr("Open CARMEN log"), dir,
                                                    tr("CARMEN logs (*.clf *.log *.carmen);;All files (*)"));
  if (path.isEmpty()) return;
  m_settings.setValue(QStringLiteral("replay/last_dir"), QFileInfo(path).absolutePath());
  openLog(path);
}

void MainWindow::importTags(const QString& path) { m_tag_panel->importFile(path); }

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!m_session->closeSession()) {
    event->ignore();
    return;
  }
  m_replay->cancel();
  m_devices->disconnectAll();
  m_settings.setValue(QStringLiteral("ui/geometry"), saveGeometry());
  m_settings.setValue(QStringLiteral("ui/state"), saveState());
  QMainWindow::closeEvent(event);
}

void MainWindow::restoreLayout() {
  if (!restoreGeometry(m_settings.value(QStringLiteral("ui/geometry")).toByteArray())) resize(1360, 860);
  restoreState(m_settings.value(QStringLiteral("ui/state")).toByteArray());
  m_replay_bar->hide();  // its place is remembered; it shows again with the next replay
}

void MainWindow::log(int level, const QString& message) { m_log->appendLine(level, message); }

}  // namespace slamr
