#include "core/nav/path_follower.h"

#include <algorithm>
#include <cmath>

#include "core/nav/velocity_ramp.h"

namespace slamr::nav {
namespace {

double distance(const Pose2D& pose, const PathPoint& p) { return std::hypot(p.x_m - pose.x_m, p.y_m - pose.y_m); }

double clampAbs(double value, double limit) { return std::clamp(value, -limit, limit); }

// The speed from which the base can still stop within distance_m.
double stoppingSpeed(double distance_m, double decel_mps2) { return std::sqrt(2.0 * decel_mps2 * std::max(distance_m, 0.0)); }

}  // namespace

PathFollower::PathFollower(const PathFollowerOptions& options) : m_options(options) {}

void PathFollower::setPath(const NavPath& path, std::optional<double> final_heading_rad) {
  m_path = path;
  m_final_heading_rad = final_heading_rad;
  m_along_m.assign(m_path.points.size(), 0.0);
  for (std::size_t i = 1; i < m_path.points.size(); ++i)
    m_along_m[i] = m_along_m[i - 1] + std::hypot(m_path.points[i].x_m - m_path.points[i - 1].x_m,
                                                 m_path.points[i].y_m - m_path.points[i - 1].y_m);
  computeCurvature();
  m_progress = 0;
  m_aligning = false;
  m_done = false;
  m_within_since_s.reset();
}

void PathFollower::clear() {
  setPath({}, std::nullopt);
  m_last = {};
  m_last_time_s.reset();
}

FollowStep PathFollower::step(double time_s, const Pose2D& pose) {
  const double dt_s =
      m_last_time_s ? std::clamp(time_s - *m_last_time_s, 0.0, 0.5) : m_options.first_step_s;
  m_last_time_s = time_s;
  FollowStep out;
  if (m_path.empty()) {
    m_last = ramp({}, dt_s);
    out.command = m_last;
    return out;
  }
  updateProgress(pose);
  out.distance_to_goal_m = distance(pose, m_path.points.back());
  if (!m_aligning && !m_done) {
    // Reached within the aim, or on passing the goal close by; a robot that circles inside the tolerance
    // without getting closer (a goal abeam of it) settles for the tolerance after a while.
    const PathPoint& goal = m_path.points.back();
    const double ahead_m = std::cos(pose.heading_rad) * (goal.x_m - pose.x_m) + std::sin(pose.heading_rad) * (goal.y_m - pose.y_m);
    const bool within = out.distance_to_goal_m <= m_options.goal_tolerance_m;
    if (!within) m_within_since_s.reset();
    else if (!m_within_since_s) m_within_since_s = time_s;
    m_aligning = out.distance_to_goal_m <= m_options.arrive_distance_m ||
                 (out.distance_to_goal_m <= 2.0 * m_options.arrive_distance_m && ahead_m <= 0.0) ||
                 (within && time_s - *m_within_since_s >= m_options.settle_within_tolerance_s);
  }
  VelocityCommand target;
  if (m_aligning && !m_done) {
    target = align(pose);
    m_done = target.isStop();
  } else if (!m_done) {
    target = pursue(pose, remaining_m(pose));
  }
  m_last = ramp(target, dt_s);
  out.command = m_last;
  out.status = m_done ? FollowStatus::Done : m_aligning ? FollowStatus::Aligning : FollowStatus::Following;
  return out;
}

// The closest path point, searched forwards from the last one over a window: the follower never jumps back to
// an earlier part of a path that passes close to itself.
void PathFollower::updateProgress(const Pose2D& pose) {
  std::size_t best = m_progress;
  double best_d = distance(pose, m_path.points[m_progress]);
  const double window_end_m = m_along_m[m_progress] + m_options.progress_window_m;
  for (std::size_t i = m_progress + 1; i < m_path.points.size() && m_along_m[i] <= window_end_m; ++i) {
    const double d = distance(pose, m_path.points[i]);
    if (d < best_d) best = i, best_d = d;
  }
  m_progress = best;
}

double PathFollower::remaining_m(const Pose2D& pose) const {
  return m_along_m.back() - m_along_m[m_progress] + distance(pose, m_path.points[m_progress]);
}

// The turn of the path over ±bend_span_m round each point; 0 within a span of either end (the goal is the
// stopping ramp's business, the start the turn on the spot's).
void PathFollower::computeCurvature() {
  const std::size_t n = m_path.points.size();
  m_curvature.assign(n, 0.0);
  const double span_m = m_options.bend_span_m;
  std::size_t back = 0, ahead = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (back + 1 < i && m_along_m[i] - m_along_m[back + 1] >= span_m) ++back;
    while (ahead < n && m_along_m[ahead] - m_along_m[i] < span_m) ++ahead;
    if (ahead >= n || m_along_m[i] - m_along_m[back] < span_m) continue;
    const PathPoint &a = m_path.points[back], &p = m_path.points[i], &b = m_path.points[ahead];
    const double turn_rad =
        normalizeAngle(std::atan2(b.y_m - p.y_m, b.x_m - p.x_m) - std::atan2(p.y_m - a.y_m, p.x_m - a.x_m));
    m_curvature[i] = std::abs(turn_rad) / span_m;
  }
}

// The fastest speed from which the base, braking, reaches each bend within the braking distance ahead slowly
// enough to turn it at ω_max (v ≤ ω_max / κ there): the carrot alone sees a bend only a lookahead ahead, too late
// to brake from full speed, and the robot ran wide.
double PathFollower::bendSpeedLimit() const {
  const BaseLimits& limits = m_options.limits;
  const double horizon_m =
      limits.max_linear_mps * limits.max_linear_mps / (2.0 * limits.linear_decel_mps2) + m_options.bend_span_m;
  double limit = limits.max_linear_mps;
  for (std::size_t i = m_progress; i < m_path.points.size() && m_along_m[i] - m_along_m[m_progress] <= horizon_m; ++i) {
    if (m_curvature[i] <= 1e-9) continue;
    const double bend_mps = std::max(limits.max_angular_radps / m_curvature[i], m_options.min_bend_speed_mps);
    const double s_m = std::max(0.0, m_along_m[i] - m_along_m[m_progress] - m_options.bend_span_m);
    limit = std::min(limit, std::sqrt(bend_mps * bend_mps + 2.0 * limits.linear_decel_mps2 * s_m));
  }
  return limit;
}

// The first point at least lookahead_m from the robot past the closest one; the goal when none is that far.
PathPoint PathFollower::carrot(const Pose2D& pose, double lookahead_m) const {
  for (std::size_t i = m_progress; i < m_path.points.size(); ++i)
    if (distance(pose, m_path.points[i]) >= lookahead_m) return m_path.points[i];
  return m_path.points.back();
}

VelocityCommand PathFollower::pursue(const Pose2D& pose, double remaining_m) const {
  const BaseLimits& limits = m_options.limits;
  const double lookahead_m = std::max(m_options.min_lookahead_m, m_options.lookahead_per_mps * std::abs(m_last.linear_mps));
  const PathPoint c = carrot(pose, lookahead_m);
  const double dx = c.x_m - pose.x_m, dy = c.y_m - pose.y_m;
  const double bearing_rad = normalizeAngle(std::atan2(dy, dx) - pose.heading_rad);
  if (std::abs(bearing_rad) > m_options.turn_in_place_above_rad)
    return {0.0, clampAbs(m_options.heading_gain * bearing_rad, limits.max_angular_radps)};
  // Pure pursuit: the arc through the robot and the carrot, tangent to the heading, has curvature 2 sin(a) / d.
  const double d_m = std::max(std::hypot(dx, dy), 1e-6);
  const double curvature = 2.0 * std::sin(bearing_rad) / d_m;
  double v = limits.max_linear_mps;
  v = std::min(v, stoppingSpeed(remaining_m - 0.5 * m_options.arrive_distance_m, limits.linear_decel_mps2));
  if (std::abs(curvature) > 1e-9) v = std::min(v, limits.max_angular_radps / std::abs(curvature));
  v = std::min(v, bendSpeedLimit());
  v *= std::max(0.0, std::cos(bearing_rad));  // slower while the heading is still swinging round
  return {v, clampAbs(v * curvature, limits.max_angular_radps)};
}

VelocityCommand PathFollower::align(const Pose2D& pose) const {
  if (!m_final_heading_rad) return {};
  const double error_rad = normalizeAngle(*m_final_heading_rad - pose.heading_rad);
  // Stop turning well inside the tolerance: the base still coasts while it decelerates.
  if (std::abs(error_rad) <= 0.5 * m_options.heading_tolerance_rad) return {};
  const BaseLimits& limits = m_options.limits;
  const double w = std::min({m_options.heading_gain * std::abs(error_rad), limits.max_angular_radps,
                             stoppingSpeed(std::abs(error_rad), limits.angular_decel_radps2)});
  return {0.0, std::copysign(std::max(w, 0.1), error_rad)};
}

// Accelerations within the limits, from the last command.
VelocityCommand PathFollower::ramp(const VelocityCommand& target, double dt_s) const {
  const BaseLimits& limits = m_options.limits;
  return {rampTowards(m_last.linear_mps, clampAbs(target.linear_mps, limits.max_linear_mps), limits.linear_accel_mps2,
                      limits.linear_decel_mps2, dt_s),
          rampTowards(m_last.angular_radps, clampAbs(target.angular_radps, limits.max_angular_radps),
                      limits.angular_accel_radps2, limits.angular_decel_radps2, dt_s)};
}

}  // namespace slamr::nav
