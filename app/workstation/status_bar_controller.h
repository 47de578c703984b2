#pragma once
// Fills the status bar: pose, scan rate, map size, queue health, cursor and session state.
#include <QElapsedTimer>
#include <QObject>

#include <optional>

#include "core/runtime/runtime_types.h"

class QLabel;
class QStatusBar;

namespace slamr {

class StatusBarController : public QObject {
  Q_OBJECT

 public:
  explicit StatusBarController(QStatusBar& bar, QObject* parent = nullptr);

 public slots:
  void onPose(double time_s, slamr::Pose2D pose);
  void onStats(slamr::WorkerStats stats);
  void onMap(slamr::GridSnapshotPtr map);
  void onCursor(double x_m, double y_m);
  void setSessionState(const QString& text);
  void resetRun();  // a new run starts: time counts from its first pose, or from setTimeOrigin()
  // A replay's clock: time counts from the log's first measurement, as the replay bar's does. Poses of a run
  // cut short that arrive after a seek then read as their own (positive) place in the log.
  void setTimeOrigin(double first_time_s);
  // A replay's progress in the session field: "replaying 60 %", or "paused at 60 %" while paused.
  void setReplayProgress(double fraction);
  void setReplayPaused(bool paused);

  QString poseText() const;
  QString sessionText() const;

 private:
  void showPose();
  void showReplayState();

  QLabel* m_session = nullptr;
  QLabel* m_pose = nullptr;
  QLabel* m_rate = nullptr;
  QLabel* m_map = nullptr;
  QLabel* m_queue = nullptr;
  QLabel* m_cursor = nullptr;
  QElapsedTimer m_rate_clock;
  std::uint64_t m_rate_scans = 0;
  std::optional<double> m_first_time_s;  // logs carry epoch times; the bar shows time into the run
  double m_pose_time_s = 0.0;
  Pose2D m_last_pose;
  double m_replay_fraction = 0.0;
  bool m_replay_paused = false;
};

}  // namespace slamr
