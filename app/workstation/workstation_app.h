#pragma once
// The workstation without its window, assembled in one place (as Kate's KateApp owns its managers): the SLAM
// worker and its thread, the devices, the session, the replay, Evaluate, Export, navigation and the tag table, and the
// connections between them that involve no widget. The window builds widgets and connects them to it; the session
// tests and the load benchmark use it as it is.
#include <QObject>
#include <QString>

#include <memory>

#include "app/workstation/session_controller.h"
#include "app/workstation/sim_launcher.h"
#include "core/common/log_sink.h"
#include "core/runtime/slam_worker.h"
#include "core/types/slam_options.h"

class QSettings;
class QWidget;

namespace slamr {

class DeviceController;
class EvaluateController;
class ExportController;
class NavigationController;
class ReplayController;
class SlamWorkerHost;
class TagTableModel;

struct WorkstationOptions {
  SlamOptions slam;  // what a replay, a device session and a new session start with (setSlamOptions changes it)
  SlamWorkerConfig worker;
  SessionControllerOptions session;
};

class Workstation : public QObject {
  Q_OBJECT

 public:
  // `settings` (Export's last folder and picture options) must outlive it; `prompts` are the session's questions
  // to the user (the window's dialogs, a test's answers, or none).
  Workstation(QSettings& settings, SessionPrompts prompts, WorkstationOptions options = {}, QObject* parent = nullptr);
  ~Workstation() override;  // stops what feeds the worker (replay, devices, rebuild) before the worker

  // The worker's thread, then the first, empty live session. Call once, after connecting to the signals.
  void start();

  // Thread-safe: each line comes out of message() on this object's thread, queued. The controllers log here.
  LogSink logSink();
  // Evaluate's and Export's dialogs open over `window` (null: none).
  void setDialogParent(QWidget* window);

  // Used from the next replay, device session or new session (a running one keeps its own).
  void setSlamOptions(const SlamOptions& options);
  const SlamOptions& slamOptions() const { return m_options; }

  // Pre-loads the world's tag names, points Evaluate at this run's ground truth and starts `slamr sim`
  // (a session that has measurements is replaced first: the simulated robot starts over).
  void startSimulation(const SimulationRequest& request);

  SlamWorkerHost& host() const { return *m_host; }
  SlamWorker& worker() const;
  TagTableModel* tags() const { return m_tags; }
  DeviceController* devices() const { return m_devices; }
  ReplayController* replay() const { return m_replay; }
  SessionController* sessions() const { return m_session; }
  ExportController* exporter() const { return m_export; }
  EvaluateController* evaluator() const { return m_evaluate; }
  NavigationController* navigation() const { return m_navigation; }

 signals:
  void message(int level, const QString& text);  // level is a slamr::LogLevel
  // The devices start a live session: the replay has ended and, unless `continues` (the open session's map
  // goes on), the worker is reset. Emitted before the first live measurement is queued.
  void liveSessionStarting(const QString& description, bool continues);
  // A continuing live session first finds the robot in the session's map (SlamWorker::beginRelocalisation);
  // nothing of the run is mapped until it is localised. Refused, the prompt offers Retry or Start a new map.
  void relocalisationStarted();
  void relocalisationFinished(bool localised, const QString& text, double score);
  // Not localised, the operator chose Start a new map but kept the old session (cancelled the unsaved prompt):
  // nothing of the run maps until the devices are started again.
  void relocalisationAbandoned();

 private:
  void connectControllers();
  void connectNavigation();
  void onDeviceSessionStarting(const QString& description);
  void onRelocalised(bool localised, const QString& text, double score, const Pose2D& start_map, double start_time_s);
  void beginRelocalisation();

  SlamOptions m_options;
  std::function<RelocalisationChoice(const QString&)> m_not_localised;  // the session prompts' question
  std::uint64_t m_run_first_measurement = 0;  // the session's row where the run being localised begins (or after)
  std::uint64_t m_run_start_measurement = 0;  // where the run itself began: before the above after a Retry
  std::unique_ptr<SlamWorkerHost> m_host;
  // Children of this object, deleted in ~Workstation in the order that keeps the worker fed by none of them.
  TagTableModel* m_tags = nullptr;
  DeviceController* m_devices = nullptr;
  ReplayController* m_replay = nullptr;
  SessionController* m_session = nullptr;
  ExportController* m_export = nullptr;      // File ▸ Export
  EvaluateController* m_evaluate = nullptr;  // Evaluate ▸ Cycle-closure test
  NavigationController* m_navigation = nullptr;  // Go to a tag, go here, explore: drives the base as teleop does
};

}  // namespace slamr
