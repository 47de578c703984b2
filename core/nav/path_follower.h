#pragma once
// Pure pursuit for a differential-drive base: steer along the arc through a carrot point a lookahead ahead on
// the path, turn on the spot when the carrot is far off the heading, slow down so the base can stop at the goal,
// then turn to the final heading. Speeds and accelerations stay within BaseLimits; time comes from the caller.
#include <numbers>
#include <optional>
#include <vector>

#include "core/common/pose2d.h"
#include "core/nav/base_limits.h"
#include "core/nav/nav_path.h"
#include "core/nav/velocity_command.h"

namespace slamr::nav {

struct PathFollowerOptions {
  BaseLimits limits;
  double min_lookahead_m = 0.35;
  double lookahead_per_mps = 0.8;           // the carrot moves out with speed: lookahead = max(min, k·v)
  double arrive_distance_m = 0.04;          // the follower aims to stop within this of the goal...
  double goal_tolerance_m = 0.15;           // ...and settles for this when it cannot get closer:
  double settle_within_tolerance_s = 4.0;   // after this long inside the tolerance
  double heading_tolerance_rad = 10.0 * std::numbers::pi / 180.0;
  double turn_in_place_above_rad = 0.8;     // carrot bearing beyond which the robot turns before driving
  double heading_gain = 2.0;                // rad/s per rad of heading error when turning
  double progress_window_m = 1.5;           // how far along the path the closest point is searched each step
  double first_step_s = 0.1;                // the step assumed for the first command (no previous time)
  // Bends ahead: the path's curvature at a point is its turn between the chords bend_span_m before and after,
  // over bend_span_m (about the full-speed lookahead: pure pursuit cuts a corner by that much). The speed now
  // lets the base slow to ω_max / κ by each bend within the braking distance; never below min_bend_speed_mps.
  double bend_span_m = 0.45;
  double min_bend_speed_mps = 0.15;
};

enum class FollowStatus { Following, Aligning, Done, NoPath };

struct FollowStep {
  VelocityCommand command;
  FollowStatus status = FollowStatus::NoPath;
  double distance_to_goal_m = 0.0;
};

class PathFollower {
 public:
  explicit PathFollower(const PathFollowerOptions& options = {});

  // A new path keeps the current velocity (the ramp continues from it); final_heading_rad is the heading to
  // turn to at the goal, none to stop as the robot arrives.
  void setPath(const NavPath& path, std::optional<double> final_heading_rad);
  void clear();
  // Another component commanded the base (recovery, teleop): the ramp continues from this.
  void setCurrentVelocity(const VelocityCommand& velocity) { m_last = velocity; }

  FollowStep step(double time_s, const Pose2D& pose);

  const NavPath& path() const { return m_path; }
  std::size_t progressIndex() const { return m_progress; }
  const PathFollowerOptions& options() const { return m_options; }

 private:
  void updateProgress(const Pose2D& pose);
  PathPoint carrot(const Pose2D& pose, double lookahead_m) const;
  VelocityCommand pursue(const Pose2D& pose, double remaining_m) const;
  VelocityCommand align(const Pose2D& pose) const;
  VelocityCommand ramp(const VelocityCommand& target, double dt_s) const;
  double remaining_m(const Pose2D& pose) const;
  void computeCurvature();
  double bendSpeedLimit() const;

  PathFollowerOptions m_options;
  NavPath m_path;
  std::vector<double> m_along_m;  // path length from the start to each point
  std::vector<double> m_curvature;  // |κ| at each point, 1/m (see bend_span_m)
  std::optional<double> m_final_heading_rad;
  std::size_t m_progress = 0;
  bool m_aligning = false;
  std::optional<double> m_within_since_s;
  bool m_done = false;
  VelocityCommand m_last;
  std::optional<double> m_last_time_s;
};

}  // namespace slamr::nav
