#pragma once
// The navigator on its own thread: it takes every posed scan and each map snapshot the SLAM worker publishes
// (queued), steps the navigator on the newest scan (a backlog is coalesced: planning may take tens of
// milliseconds, and an old scan is worth nothing), and sends the velocity and its status back, queued. Each goal
// carries a generation number the controller gave it; everything sent back carries it too, so the controller can
// drop what a cancelled goal still had in flight. With a scan clock, each step measures how old its scan is (from
// the scan's own stamp to now, core/nav/scan_age.h): a scan that waited behind a busy SLAM worker counts as old,
// and one older than the safety layer's max_scan_age_s lets the robot turn but not translate.
#include <QObject>

#include <optional>

#include "app/workstation/navigation_status.h"
#include "app/workstation/scan_clock.h"
#include "core/nav/navigator.h"
#include "core/nav/scan_age.h"
#include "core/runtime/runtime_types.h"

namespace slamr {

class NavigationWorker : public QObject {
  Q_OBJECT

 public:
  explicit NavigationWorker(const nav::NavigatorOptions& options = {}, QObject* parent = nullptr);

  // On the worker's thread (the controller invokes them queued).
  void setGoal(const nav::NavGoal& goal, quint64 generation);
  void cancel(quint64 generation);
  void emergencyStop(quint64 generation);
  // The clock the scans are stamped on (the laser's), or none: see scan_clock.h.
  void setScanClock(ScanClock clock) { m_clock = std::move(clock); }

 public slots:
  void onScan(slamr::LaserScanPtr scan, slamr::ScanUpdate update);
  void onMap(slamr::GridSnapshotPtr map);

 signals:
  void velocityCommanded(quint64 generation, double linear_mps, double angular_radps);
  void statusChanged(quint64 generation, const slamr::NavigationStatus& status);

 private:
  void step();
  double stepTime_s();
  void publish(const nav::NavOutput& output, bool force);
  NavigationStatus status(const nav::NavOutput& output) const;
  double remaining_m() const;

  nav::Navigator m_navigator;
  quint64 m_generation = 0;
  LaserScanPtr m_scan;
  Pose2D m_pose;
  GridSnapshotPtr m_map;
  ScanClock m_clock;
  nav::ScanAgeMeter m_scan_age;  // this goal's scans, at their steps
  bool m_step_posted = false;
  std::optional<nav::VelocityCommand> m_sent;  // the last command sent for this goal
  // What the last status said, to send a new one only when something a user sees changed.
  nav::NavState m_published_state = nav::NavState::Idle;
  std::size_t m_published_path_points = 0;
  double m_published_s = -1e300;
};

}  // namespace slamr
