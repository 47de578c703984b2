#include "app/workstation/status_bar_controller.h"

#include <QLabel>
#include <QStatusBar>

#include <numbers>

namespace slamr {
namespace {

// A field whose text changes at sensor rate gets a fixed size, wide enough for `widest`: a label of
// fixed size does not ask its parent for a new layout when its text changes, so an update repaints
// that label alone. Sized to its text, every pose relaid the status bar and the window out and
// repainted the whole bar (about 11 times a second, bench/gui_stall).
QLabel* addFixedField(QStatusBar& bar, const QString& widest) {
  auto* label = new QLabel;
  label->setMargin(2);
  label->setText(widest);
  label->setFixedSize(label->sizeHint());
  label->clear();
  bar.addPermanentWidget(label);
  return label;
}

}  // namespace

StatusBarController::StatusBarController(QStatusBar& bar, QObject* parent) : QObject(parent) {
  // The session state changes with the user's actions only: it takes the free width.
  m_session = new QLabel;
  m_session->setMargin(2);
  // It gives up width (clipped) rather than push the fixed fields over each other when navigation's shows.
  m_session->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  bar.addPermanentWidget(m_session, 1);
  m_pose = addFixedField(bar, tr("t %1 s  x %2 m  y %3 m  θ %4°")
                                  .arg(-88888.8, 0, 'f', 1).arg(-888.88, 0, 'f', 2).arg(-888.88, 0, 'f', 2)
                                  .arg(-188.8, 0, 'f', 1));
  m_rate = addFixedField(bar, tr("scans %1 Hz").arg(8888.8, 0, 'f', 1));
  m_map = addFixedField(bar, tr("map %1×%2 cells (%3×%4 m)").arg(88888).arg(88888).arg(8888.8, 0, 'f', 1)
                                 .arg(8888.8, 0, 'f', 1));
  m_queue = addFixedField(bar, tr("queue %1/%2, dropped %3").arg(88888).arg(88888).arg(8888888));
  m_cursor = addFixedField(bar, tr("cursor %1, %2 m").arg(-8888.88, 0, 'f', 2).arg(-8888.88, 0, 'f', 2));
  setSessionState(tr("idle, not recording"));
  onPose(0.0, {});
  m_first_time_s.reset();
  onStats({});
  m_map->setText(tr("map —"));
  m_cursor->setText(tr("cursor —"));
  m_rate_clock.start();
}

void StatusBarController::onPose(double time_s, Pose2D pose) {
  if (!m_first_time_s) m_first_time_s = time_s;
  m_pose_time_s = time_s;
  m_last_pose = pose;
  showPose();
}

void StatusBarController::showPose() {
  const double since_start_s = m_first_time_s ? m_pose_time_s - *m_first_time_s : 0.0;
  m_pose->setText(tr("t %1 s  x %2 m  y %3 m  θ %4°")
                      .arg(since_start_s, 0, 'f', 1)
                      .arg(m_last_pose.x_m, 0, 'f', 2)
                      .arg(m_last_pose.y_m, 0, 'f', 2)
                      .arg(m_last_pose.heading_rad * 180.0 / std::numbers::pi, 0, 'f', 1));
}

void StatusBarController::setTimeOrigin(double first_time_s) {
  m_first_time_s = first_time_s;
  showPose();
}

void StatusBarController::setReplayProgress(double fraction) {
  m_replay_fraction = fraction;
  showReplayState();
}

void StatusBarController::setReplayPaused(bool paused) {
  m_replay_paused = paused;
  showReplayState();
}

void StatusBarController::showReplayState() {
  const int percent = qRound(m_replay_fraction * 100.0);
  setSessionState(m_replay_paused ? tr("paused at %1 %").arg(percent) : tr("replaying %1 %").arg(percent));
}

QString StatusBarController::poseText() const { return m_pose->text(); }
QString StatusBarController::sessionText() const { return m_session->text(); }

void StatusBarController::onStats(WorkerStats stats) {
  // Processing rate in wall time: during a replay it says how fast the estimator keeps up.
  const double elapsed_s = m_rate_clock.isValid() ? m_rate_clock.restart() / 1000.0 : 0.0;
  const double rate_hz = elapsed_s > 0.0 && stats.scans >= m_rate_scans ? (stats.scans - m_rate_scans) / elapsed_s : 0.0;
  m_rate_scans = stats.scans;
  m_rate->setText(tr("scans %1 Hz").arg(rate_hz, 0, 'f', 1));
  m_queue->setText(tr("queue %1/%2, dropped %3").arg(stats.queued).arg(stats.queue_capacity).arg(stats.dropped));
}

void StatusBarController::onMap(GridSnapshotPtr map) {
  if (!map) return;
  m_map->setText(tr("map %1×%2 cells (%3×%4 m)")
                     .arg(map->width_cells)
                     .arg(map->height_cells)
                     .arg(map->width_cells * map->resolution_m, 0, 'f', 1)
                     .arg(map->height_cells * map->resolution_m, 0, 'f', 1));
}

void StatusBarController::onCursor(double x_m, double y_m) {
  m_cursor->setText(tr("cursor %1, %2 m").arg(x_m, 0, 'f', 2).arg(y_m, 0, 'f', 2));
}

void StatusBarController::resetRun() { m_first_time_s.reset(); }

void StatusBarController::setSessionState(const QString& text) { m_session->setText(text); }

}  // namespace slamr
