#include "app/workstation/navigation_worker.h"

#include <cmath>

namespace slamr {
namespace {
constexpr double kStatusPeriod_s = 0.25;  // data time between progress reports while nothing else changes

std::vector<QPointF> toPoints(const nav::NavPath& path) {
  std::vector<QPointF> points;
  points.reserve(path.points.size());
  for (const nav::PathPoint& p : path.points) points.emplace_back(p.x_m, p.y_m);
  return points;
}
}  // namespace

NavigationWorker::NavigationWorker(const nav::NavigatorOptions& options, QObject* parent)
    : QObject(parent), m_navigator(options) {}

void NavigationWorker::setGoal(const nav::NavGoal& goal, quint64 generation) {
  m_generation = generation;
  m_navigator.setGoal(goal);
  m_sent.reset();
  m_scan_age.reset();
  publish({{}, m_navigator.state(), m_navigator.reason(), false}, true);
}

void NavigationWorker::cancel(quint64 generation) {
  m_generation = generation;
  m_navigator.cancel();
  m_sent.reset();
}

void NavigationWorker::emergencyStop(quint64 generation) {
  m_generation = generation;
  m_navigator.emergencyStop();
  m_sent.reset();
}

void NavigationWorker::onScan(LaserScanPtr scan, ScanUpdate update) {
  if (!scan || update.rejected) return;
  m_scan = std::move(scan);
  m_pose = update.pose;
  // Scans queued behind this one are taken first; the step then runs once, on the newest.
  if (m_step_posted) return;
  m_step_posted = true;
  QMetaObject::invokeMethod(this, &NavigationWorker::step, Qt::QueuedConnection);
}

void NavigationWorker::onMap(GridSnapshotPtr map) {
  if (map) m_map = std::move(map);
}

void NavigationWorker::step() {
  m_step_posted = false;
  const nav::NavState before = m_navigator.state();
  const bool was_active =
      before == nav::NavState::Planning || before == nav::NavState::Following || before == nav::NavState::Recovering;
  if (!was_active || !m_scan) return;  // no goal: the base is the operator's
  const nav::NavOutput out = m_navigator.step({stepTime_s(), m_pose, m_scan.get(), m_map});
  // A command goes out when it changes (the base keeps the last one; the driver's pulse keeps it alive).
  const bool changed =
      !m_sent || m_sent->linear_mps != out.command.linear_mps || m_sent->angular_radps != out.command.angular_radps;
  if (changed) {
    m_sent = out.command;
    emit velocityCommanded(m_generation, out.command.linear_mps, out.command.angular_radps);
  }
  publish(out, out.state != before);
}

// The scan's stamp plus its age read off the scan clock now, not when onScan ran: the age then holds the serial
// link, the SLAM worker's queue and matching, and this thread's own backlog. Without a clock, the scan's own time.
double NavigationWorker::stepTime_s() {
  if (!m_clock) return m_scan->time_s;
  return nav::agedStepTime_s(*m_scan, m_scan_age.measure(m_clock(), m_scan->time_s));
}

void NavigationWorker::publish(const nav::NavOutput& output, bool force) {
  const double now_s = m_scan ? m_scan->time_s : 0.0;
  const std::size_t points = m_navigator.path().points.size();
  const bool changed = output.state != m_published_state || points != m_published_path_points;
  if (!force && !changed && now_s - m_published_s < kStatusPeriod_s) return;
  m_published_state = output.state;
  m_published_path_points = points;
  m_published_s = now_s;
  emit statusChanged(m_generation, status(output));
}

NavigationStatus NavigationWorker::status(const nav::NavOutput& output) const {
  NavigationStatus s;
  s.state = output.state;
  s.reason = output.reason;
  s.safety_limited = output.safety_limited;
  if (const auto& goal = m_navigator.goal()) {
    s.goal = goal->kind;
    s.label = QString::fromStdString(goal->label);
  }
  s.path_m = toPoints(m_navigator.path());
  s.target = m_navigator.target();
  s.target_has_heading = s.goal == nav::NavGoal::Kind::Tag ||
                         (s.goal == nav::NavGoal::Kind::Point && m_navigator.goal()->heading_rad.has_value());
  for (const nav::Frontier& f : m_navigator.frontiers()) s.frontiers_m.emplace_back(f.goal_x_m, f.goal_y_m);
  s.remaining_m = remaining_m();
  s.scan_age_s = m_scan_age.last_s();
  return s;
}

// From the robot to the path's nearest point, then along the path to its end.
double NavigationWorker::remaining_m() const {
  const auto& points = m_navigator.path().points;
  if (points.empty()) return 0.0;
  std::size_t nearest = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = std::hypot(points[i].x_m - m_pose.x_m, points[i].y_m - m_pose.y_m);
    if (d < best) best = d, nearest = i;
  }
  double along = best;
  for (std::size_t i = nearest + 1; i < points.size(); ++i)
    along += std::hypot(points[i].x_m - points[i - 1].x_m, points[i].y_m - points[i - 1].y_m);
  return along;
}

}  // namespace slamr
