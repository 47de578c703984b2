#pragma once
// Sends the robot to a tag, to a point, or exploring, on the map SLAM builds: owns the navigator's thread and
// worker (navigation_worker.h), feeds it the SLAM worker's posed scans and maps (queued, never through the GUI
// thread) and passes its velocity on to whoever drives the base (velocityCommanded: the device controller, as
// teleop does). Cancel, emergency stop and an operator taking over act here at once: a zero velocity goes out
// before this returns, and whatever the worker still had in flight for the old goal is dropped (each goal has a
// generation number). Lives on the GUI thread; owned by the Workstation.
#include <QObject>
#include <QThread>

#include <functional>
#include <memory>

#include "app/workstation/navigation_status.h"
#include "app/workstation/scan_clock.h"
#include "core/common/log_sink.h"
#include "core/runtime/runtime_types.h"

namespace slamr {

class NavigationWorker;
class SlamWorker;
class TagTableModel;

class NavigationController : public QObject {
  Q_OBJECT

 public:
  // `tags` (may be null) names and places tag goals.
  NavigationController(const TagTableModel* tags, LogSink log, QObject* parent = nullptr);
  ~NavigationController() override;  // stops the navigator's thread

  // The SLAM worker's posed scans and maps go straight to the navigator's thread.
  void connectWorker(SlamWorker& worker);
  // Whether a base can be driven now; a goal without one is refused with a message. Unset: always.
  void setBaseCheck(std::function<bool()> base_ready) { m_base_ready = std::move(base_ready); }
  // The clock the laser stamps its scans on (empty: none, scans are taken as of their own time): the navigator
  // then measures each scan's age at its step, and the safety layer counts it (scan_clock.h).
  void setScanClock(const ScanClock& clock);

  // Blocks until the navigator's thread has handled what was posted to it, and the steps that posted in turn;
  // what it sent back is then queued here, not yet delivered. For tests that need a command in flight.
  void waitForWorker();

  const NavigationStatus& status() const { return m_status; }
  bool isActive() const { return m_status.active(); }

 public slots:
  void goToTag(const QString& tag_id);  // the tag table's row: its name and, once read, its landmark
  void goTo(double x_m, double y_m);
  void explore();
  void cancel();
  // Zero velocity, navigation stopped, and the base's own emergency stop (emergencyStopRequested).
  void emergencyStop();
  // The base's emergency stop was sent already (the teleop pad's STOP): only stop navigating.
  void stopForEmergency();
  // A teleop key: the operator drives now. No zero is sent (teleop's command is the one that counts).
  void operatorTookOver();
  // For tests, and for the worker's signals when connectWorker is not used.
  void onScan(slamr::LaserScanPtr scan, slamr::ScanUpdate update);
  void onMap(slamr::GridSnapshotPtr map);

 signals:
  void velocityCommanded(double linear_mps, double angular_radps);
  void emergencyStopRequested();
  void statusChanged(const slamr::NavigationStatus& status);

 private:
  bool start(const nav::NavGoal& goal);
  // Stops the current goal locally: a new generation, the state and reason shown at once.
  void halt(nav::NavState state, const char* reason);
  void onWorkerVelocity(quint64 generation, double linear_mps, double angular_radps);
  void onWorkerStatus(quint64 generation, const NavigationStatus& status);

  const TagTableModel* m_tags;
  LogSink m_log;
  std::function<bool()> m_base_ready;
  QThread m_thread;
  std::unique_ptr<NavigationWorker> m_worker;  // lives on m_thread
  quint64 m_generation = 0;
  NavigationStatus m_status;
};

}  // namespace slamr
