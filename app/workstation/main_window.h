#pragma once
// The workstation window: map in the middle, docks for devices, teleop, tags and log, and a status
// bar. It owns a Workstation (the worker, devices, session, replay, Evaluate, Export, tags) and only builds
// the widgets and connects them to it; the behaviour lives in the widgets and controllers.
#include <QMainWindow>

#include <vector>

#include "app/workstation/preferences.h"
#include "app/workstation/sim_launcher.h"

class QSettings;

namespace slamr {

class DeviceController;
class DeviceDetection;
class DeviceDetectionPanel;
class DevicePanel;
class EvaluateController;
class ExportController;
class TeleopPad;
class LogConsole;
class QtMessageForwarder;
class MapCanvas;
class NavigationUi;
class ReplayBar;
class ReplayController;
class SessionController;
class StatusBarController;
class TagCanvasController;
class TagPanel;
class TagTableModel;
class Workstation;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QSettings& settings, QWidget* parent = nullptr);
  ~MainWindow() override;  // the Workstation goes first, while the widgets it logs to are still there

 public slots:
  void openLog(const QString& path);
  void openLogWithDialog();
  void importTags(const QString& path);
  // Workstation::startSimulation: the world's tag names, `slamr sim`, every device connected to it.
  void startSimulation(const slamr::SimulationRequest& request);
  void startSimulationWithDialog();
  void stopDevices();
  // Edit ▸ Preferences: SLAM options (used from the next run), device defaults, language, replay speed.
  void editPreferences();
  // At start-up: offers to recover a session a crash left unclosed.
  void offerSessionRecovery();

 public:
  Workstation* workstation() const { return m_app; }
  DeviceController* devices() const { return m_devices; }
  TagTableModel* tags() const { return m_tags; }
  ExportController* exporter() const { return m_export; }
  EvaluateController* evaluator() const { return m_evaluate; }
  SessionController* sessions() const { return m_session; }
  NavigationUi* navigationUi() const { return m_navigation; }

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createDocks();
  void createMenus();
  void connectReplayBar();
  void applyPreferences(const Preferences& preferences);
  std::vector<DeviceChoice> deviceChoices() const;
  void connectWorker();
  void connectDevices();
  void connectRelocalisation();
  void showRelocalisationState(const QString& state, const QString& banner);
  void connectSession();
  void restoreLayout();
  void log(int level, const QString& message);

  QSettings& m_settings;
  Workstation* m_app = nullptr;  // a child, deleted first by ~MainWindow
  // Borrowed from m_app.
  TagTableModel* m_tags = nullptr;
  DeviceController* m_devices = nullptr;
  ReplayController* m_replay = nullptr;
  ExportController* m_export = nullptr;      // File ▸ Export
  EvaluateController* m_evaluate = nullptr;  // Evaluate ▸ Cycle-closure test
  SessionController* m_session = nullptr;
  MapCanvas* m_canvas = nullptr;
  TagPanel* m_tag_panel = nullptr;
  LogConsole* m_log = nullptr;
  std::unique_ptr<QtMessageForwarder> m_qt_messages;  // Qt's own warnings into m_log, while the window lives
  StatusBarController* m_status = nullptr;
  TagCanvasController* m_tag_canvas = nullptr;
  NavigationUi* m_navigation = nullptr;  // Navigate menu, toolbar, right-click goals, Esc and Space
  DevicePanel* m_device_panels[3] = {nullptr, nullptr, nullptr};
  DeviceDetectionPanel* m_detection_panel = nullptr;
  DeviceDetection* m_detection = nullptr;  // child of this: its probe threads are joined before the panels go
  TeleopPad* m_teleop = nullptr;
  ReplayBar* m_replay_bar = nullptr;
  double m_replay_speed = 0.0;
  quint64 m_reported_drops = 0;
  bool m_zoom_on_next_map = false;  // the first map of a simulation: zoom in on the room
  // "localising…" / "not localised" while a continued run is not placed in the session's map: kept in the status
  // bar when another state (the simulator starting) is shown, so the operator never reads the map as live.
  QString m_relocalisation_state;
};

}  // namespace slamr
