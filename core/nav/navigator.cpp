#include "core/nav/navigator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace slamr::nav {
namespace {

double distance(const Pose2D& a, double x_m, double y_m) { return std::hypot(a.x_m - x_m, a.y_m - y_m); }

std::string blockedFor(double timeout_s) {
  char text[48];
  std::snprintf(text, sizeof text, "blocked for %g s", timeout_s);
  return text;
}

// Turn towards the side the scan sees more room on (left when there is no scan).
double freerSide(const LaserScan* scan) {
  if (!scan) return 1.0;
  double left = 0.0, right = 0.0;
  for (std::size_t i = 0; i < scan->ranges_m.size(); ++i) {
    const double r = scan->isHit(i) ? scan->ranges_m[i] : scan->range_max_m;
    (scan->bearing_rad(i) >= 0.0 ? left : right) += r;
  }
  return left >= right ? 1.0 : -1.0;
}

}  // namespace

std::string_view toString(NavState state) {
  switch (state) {
    case NavState::Idle: return "idle";
    case NavState::Planning: return "planning";
    case NavState::Following: return "following";
    case NavState::Recovering: return "recovering";
    case NavState::Reached: return "reached";
    case NavState::Failed: return "failed";
  }
  return "unknown";
}

NavGoal NavGoal::point(double x_m, double y_m, std::optional<double> heading_rad) {
  NavGoal goal;
  goal.x_m = x_m;
  goal.y_m = y_m;
  goal.heading_rad = heading_rad;
  return goal;
}

NavGoal NavGoal::tag(std::string label, std::optional<std::pair<double, double>> landmark_xy_m) {
  NavGoal goal;
  goal.kind = Kind::Tag;
  goal.label = std::move(label);
  goal.tag_known = landmark_xy_m.has_value();
  if (landmark_xy_m) std::tie(goal.x_m, goal.y_m) = *landmark_xy_m;
  return goal;
}

NavGoal NavGoal::explore() {
  NavGoal goal;
  goal.kind = Kind::Explore;
  return goal;
}

Navigator::Navigator(const NavigatorOptions& options)
    : m_options(options),
      m_planner(options.planner),
      m_follower(options.follower),
      m_safety(options.safety),
      m_recovery(options.recovery),
      m_base(options.follower.limits),
      m_frontier_watch(options.frontier_watch) {}

void Navigator::setGoal(const NavGoal& goal) {
  m_goal = goal;
  m_state = NavState::Planning;
  m_reason.clear();
  m_target.reset();
  m_follower.setPath({}, std::nullopt);  // the ramp goes on from the current velocity
  m_stopped_since_s.reset();
  m_blocked_since_s.reset();
  m_last_plan_failure.reset();
  m_explore_start.reset();
  m_returning = false;
  m_frontiers.clear();
  m_failed_frontiers.clear();
  m_frontier_watch.clear();
  m_looked_s.reset();
  m_target_centroid.reset();
  m_planned_s = -1e300;
}

void Navigator::cancel() {
  m_goal.reset();
  m_state = NavState::Idle;
  m_reason = "cancelled";
  m_follower.clear();
  m_target.reset();
}

void Navigator::emergencyStop() {
  m_state = NavState::Failed;
  m_reason = "emergency stop";
  m_follower.clear();
}

NavOutput Navigator::step(const NavInput& input) {
  const NavOutput out = decide(input);
  m_base.sent(out.command, input.time_s);
  return out;
}

NavOutput Navigator::decide(const NavInput& input) {
  if (m_state == NavState::Idle || m_state == NavState::Reached || m_state == NavState::Failed) return hold();
  const bool map_changed = updateMap(input);
  if (map_changed) watchFrontiers(input);
  if (!m_cost_map) {
    if (blockedTooLong(input)) return fail("no map to navigate on");
    return hold();
  }
  switch (m_state) {
    case NavState::Planning: return stepPlanning(input);
    case NavState::Following: return stepFollowing(input, map_changed);
    case NavState::Recovering: return stepRecovering(input);
    default: return hold();
  }
}

bool Navigator::updateMap(const NavInput& input) {
  if (!input.grid || input.grid == m_grid) return false;
  if (m_cost_map && input.time_s - m_map_built_s < m_options.map_update_period_s) return false;
  auto built = CostMap::build(*input.grid, m_options.cost_map);
  if (!built) return false;  // a broken snapshot: keep navigating on the last good one
  m_cost_map = std::move(*built);
  m_grid = input.grid;
  m_map_built_s = input.time_s;
  return true;
}

NavOutput Navigator::stepPlanning(const NavInput& input) {
  const std::optional<Target> target = resolveTarget(input);
  if (m_state != NavState::Planning || !target) return hold();
  m_target = target->pose;
  m_target_has_heading = target->has_heading;
  const auto plan = planFor(input, target->pose);
  m_planned_s = input.time_s;
  if (plan) {
    m_last_plan_failure.reset();
    m_follower.setPath(*plan, target->has_heading ? std::optional(target->pose.heading_rad) : std::nullopt);
    m_state = NavState::Following;
    return stepFollowing(input, false);
  }
  m_last_plan_failure = plan.error();
  if (m_returning && plan.error() == PlanFailure::GoalInObstacle &&
      distance(input.pose, target->pose.x_m, target->pose.y_m) <= m_options.follower.goal_tolerance_m) {
    m_state = NavState::Reached;  // back at the start already, and no path could get closer
    return hold();
  }
  if (m_goal->kind == NavGoal::Kind::Explore && !m_returning) {
    giveUpFrontier();  // try the next one at the next step
    return hold();
  }
  if (plan.error() == PlanFailure::GoalInUnknownSpace || plan.error() == PlanFailure::GoalInObstacle)
    return fail(std::string(describe(plan.error())));
  // No way through yet: the map may open up (a door seen, a person gone). Recover while the clock runs.
  if (blockedTooLong(input)) return giveUp(input, std::string(describe(plan.error())));
  startRecovery(input);
  return stepRecovering(input);
}

// Back to where exploring began: the robot stood there, yet the start may lie inside the inflation of an object
// beside it (the inflation keeps a margin beyond the body). Then the path is planned the other way round, from the
// start (which may escape the inflation as any start may) to the robot, and driven reversed; when the robot is in
// the inflation too but within the goal tolerance of the start, stepPlanning counts it as back.
std::expected<NavPath, PlanFailure> Navigator::planFor(const NavInput& input, const Pose2D& target) {
  auto plan = m_planner.plan(*m_cost_map, input.pose.x_m, input.pose.y_m, target.x_m, target.y_m);
  if (plan || plan.error() != PlanFailure::GoalInObstacle || !m_returning) return plan;
  auto reversed = m_planner.plan(*m_cost_map, target.x_m, target.y_m, input.pose.x_m, input.pose.y_m);
  if (!reversed) return plan;
  std::reverse(reversed->points.begin(), reversed->points.end());
  return reversed;
}

std::optional<Navigator::Target> Navigator::resolveTarget(const NavInput& input) {
  const NavGoal& goal = *m_goal;
  switch (goal.kind) {
    case NavGoal::Kind::Point:
      return Target{{goal.x_m, goal.y_m, goal.heading_rad.value_or(0.0)}, goal.heading_rad.has_value()};
    case NavGoal::Kind::Tag: {
      if (!goal.tag_known) {
        fail("tag not on the map yet: " + goal.label);
        return std::nullopt;
      }
      // Chosen once and kept while the robot can still stand there: a map that fills in moves the best
      // approach about, and chasing it would never arrive.
      if (m_target && m_cost_map->traversableAt(m_target->x_m, m_target->y_m)) return Target{*m_target, true};
      // The object's outline filled in and its inflation now covers the approach: the same side a little further
      // out. Choosing afresh can pick the far side once the near one narrows, and the robot, already there,
      // turns back round the object into the inflation it just drove beside (square_8_objects' tag 4).
      if (m_target)
        if (const auto back = steppedBack(*m_target)) return Target{*back, true};
      auto pose = tagApproachPose(*m_cost_map, goal.x_m, goal.y_m, &input.pose, m_options.tag_goal);
      if (!pose) {
        fail(pose.error().message);
        return std::nullopt;
      }
      return Target{*pose, true};
    }
    case NavGoal::Kind::Explore: return nextFrontier(input);
  }
  return std::nullopt;
}

// The approach moved out along its own line of sight (it faces the object), to the first traversable cell.
std::optional<Pose2D> Navigator::steppedBack(const Pose2D& approach) const {
  const double step_m = m_cost_map->resolution_m();
  const double c = std::cos(approach.heading_rad), s = std::sin(approach.heading_rad);
  for (double d = step_m; d <= m_options.approach_step_back_m + 1e-9; d += step_m) {
    const Pose2D back{approach.x_m - d * c, approach.y_m - d * s, approach.heading_rad};
    if (m_cost_map->traversableAt(back.x_m, back.y_m)) return back;
  }
  return std::nullopt;
}

// Each new map while exploring: what the laser has in view counts towards retiring the frontier cells it cannot
// map (frontier_watch.h).
void Navigator::watchFrontiers(const NavInput& input) {
  if (!m_goal || m_goal->kind != NavGoal::Kind::Explore || m_returning) return;
  if (m_looked_s) m_frontier_watch.look(*m_cost_map, input.pose, input.time_s - *m_looked_s);
  m_looked_s = input.time_s;
}

// Keeps the frontier being driven to until it is explored; then the best one not given up on; when none is
// left, back to where exploring began. A kept goal that the map has since put inside an inflation (the frontier
// lay beside a wall that filled in) moves to the traversable cell nearest it: planning to it would fail "inside
// an obstacle", and giving the frontier up for that dropped half of office_loop's frontiers while the robot was on
// its way to them; choosing afresh instead sent the robot to and fro between goals on either side of a long
// frontier (gen_mixed_3).
std::optional<Navigator::Target> Navigator::nextFrontier(const NavInput& input) {
  if (!m_explore_start) m_explore_start = input.pose;
  if (m_returning) return Target{returnPoint(*m_explore_start), false};
  if (m_target && !frontierExplored(*m_target)) {
    const auto kept = nearestTraversable(*m_target, m_options.return_search_m);
    if (kept) return Target{*m_target = *kept, false};
  }
  m_frontiers = findFrontiers(*m_cost_map, input.pose, m_options.frontiers, &m_frontier_watch);
  for (const Frontier& f : m_frontiers) {
    if (m_failed_frontiers.givenUp(f)) continue;
    m_target_centroid = {f.centroid_x_m, f.centroid_y_m};
    return Target{{f.goal_x_m, f.goal_y_m, 0.0}, false};
  }
  m_returning = true;
  return Target{returnPoint(*m_explore_start), false};
}

// The frontier being driven to is not worth another visit (frontier_memory.h): its goal and the frontier itself.
void Navigator::giveUpFrontier() {
  if (m_target) m_failed_frontiers.giveUp(m_target->x_m, m_target->y_m, m_target_centroid);
  m_target.reset();
  m_target_centroid.reset();
}

// Where to go back to: the start itself, or, when the map now puts it inside an object's inflation (the robot
// stood there, yet the inflation keeps a margin beyond the body), the traversable cell nearest it. Driving into
// the inflation to reach the start exactly failed "the goal is inside an obstacle" or never got within tolerance.
Pose2D Navigator::returnPoint(const Pose2D& start) const {
  return nearestTraversable(start, m_options.return_search_m).value_or(start);
}

// The pose itself when traversable, else the traversable cell nearest it within radius_m; none when there is none
// (or the pose is off the map).
std::optional<Pose2D> Navigator::nearestTraversable(const Pose2D& pose, double radius_m) const {
  const CostMap& map = *m_cost_map;
  int col = 0, row = 0;
  if (!map.worldToCell(pose.x_m, pose.y_m, col, row)) return std::nullopt;
  if (map.traversable(col, row)) return pose;
  const int reach = static_cast<int>(std::ceil(radius_m / map.resolution_m()));
  std::optional<Pose2D> best;
  double best_d = 1e300;
  for (int r = row - reach; r <= row + reach; ++r)
    for (int c = col - reach; c <= col + reach; ++c) {
      const double d = std::hypot(c - col, r - row);
      if (d > reach || d >= best_d || !map.traversable(c, r)) continue;
      best_d = d;
      best = pose;
      map.cellCentre(c, r, best->x_m, best->y_m);
    }
  return best;
}

NavOutput Navigator::stepFollowing(const NavInput& input, bool map_changed) {
  const bool explore = m_goal->kind == NavGoal::Kind::Explore;
  if (map_changed) {
    const bool explored = explore && !m_returning && m_target && frontierExplored(*m_target);
    if (explored) m_target.reset(), m_target_centroid.reset();
    // The map grew: replan now when the path ahead is blocked, or the frontier explored, else now and then.
    if (explored || pathBlocked() || input.time_s - m_planned_s >= m_options.replan_period_s) {
      m_state = NavState::Planning;
      return stepPlanning(input);
    }
  }
  const FollowStep follow = m_follower.step(input.time_s, input.pose);
  if (follow.status == FollowStatus::Done) {
    m_blocked_since_s.reset();
    if (explore && !m_returning) {
      // Done with this frontier, whether or not it is explored: if standing at its goal has not revealed it, what
      // lies beyond cannot be seen from the floor (the free band the laser leaves behind a wall), and choosing it
      // again would send the robot back to the same spot for ever.
      giveUpFrontier();
      m_state = NavState::Planning;
      return hold();
    }
    m_state = NavState::Reached;
    return hold();
  }
  NavOutput out = output(input, follow.command);
  const bool stopped = follow.command.linear_mps != 0.0 && out.command.linear_mps == 0.0;
  if (!stopped) {
    m_stopped_since_s.reset();
    notBlocked(input);
    return out;
  }
  if (!m_stopped_since_s) m_stopped_since_s = input.time_s;
  if (blockedTooLong(input)) return giveUp(input, blockedFor(m_options.blocked_timeout_s));
  // Stopped short of a goal right beside an obstacle (a tag's standoff) is arriving, not being stuck: the
  // follower settles for its tolerance there.
  const bool at_goal = follow.distance_to_goal_m <= m_options.follower.goal_tolerance_m;
  if (!at_goal && input.time_s - *m_stopped_since_s >= m_options.stop_before_recovery_s) startRecovery(input);
  return out;
}

NavOutput Navigator::stepRecovering(const NavInput& input) {
  if (blockedTooLong(input)) {
    const bool no_path = m_last_plan_failure.has_value();
    return giveUp(input, no_path ? std::string(describe(*m_last_plan_failure))
                                 : blockedFor(m_options.blocked_timeout_s));
  }
  VelocityCommand command = m_recovery.step(input.time_s, input.pose);
  if (command.linear_mps < 0.0 && !clearBehind(input.pose)) {
    m_recovery.skipBackOff();  // the turn may have opened a way ahead: replan now, not after the phase's 5 s
    command = {};
  }
  if (m_recovery.finished()) {
    m_state = NavState::Planning;
    return stepPlanning(input);
  }
  return output(input, command);
}

// Backing off is blind (the URG covers ±120°): the map at least must show room for the body a little behind.
bool Navigator::clearBehind(const Pose2D& pose) const {
  constexpr double kLook_m = 0.1, kMargin_m = 0.03;
  const double x = pose.x_m - kLook_m * std::cos(pose.heading_rad), y = pose.y_m - kLook_m * std::sin(pose.heading_rad);
  return m_cost_map && m_cost_map->clearanceAt_m(x, y) >= m_options.cost_map.robot_radius_m + kMargin_m;
}

void Navigator::startRecovery(const NavInput& input) {
  m_state = NavState::Recovering;
  m_stopped_since_s.reset();
  blockedTooLong(input);  // starts the clock if it is not running
  m_recovery.start(input.time_s, input.pose, freerSide(input.scan));
}

// Path cells a little ahead of the robot (from 0.3 m: nearer is the laser's business) that the newest cost map
// has made lethal.
bool Navigator::pathBlocked() const {
  const NavPath& path = m_follower.path();
  double along_m = 0.0;
  for (std::size_t i = m_follower.progressIndex() + 1; i < path.points.size(); ++i) {
    along_m += std::hypot(path.points[i].x_m - path.points[i - 1].x_m, path.points[i].y_m - path.points[i - 1].y_m);
    if (along_m > m_options.blocked_check_m) break;
    if (along_m >= 0.3 && !m_cost_map->traversableAt(path.points[i].x_m, path.points[i].y_m)) return true;
  }
  return false;
}

bool Navigator::frontierExplored(const Pose2D& target) const {
  const CostMap& map = *m_cost_map;
  int col = 0, row = 0;
  if (!map.worldToCell(target.x_m, target.y_m, col, row)) return true;
  const int reach = static_cast<int>(std::ceil(m_options.explore_done_radius_m / map.resolution_m()));
  for (int r = row - reach; r <= row + reach; ++r)
    for (int c = col - reach; c <= col + reach; ++c)
      if (map.contains(c, r) && map.cellClass(c, r) == CellClass::Unknown) return false;
  return true;
}

NavOutput Navigator::output(const NavInput& input, const VelocityCommand& wanted) {
  // The base may still coast faster than the follower believes (a stop by the laser is not one by the base).
  const SafetyVerdict verdict = m_safety.apply(wanted, input.scan, input.time_s, m_base.velocityAt(input.time_s));
  m_follower.setCurrentVelocity(verdict.command);  // the ramp goes on from what the base was really told
  return {verdict.command, m_state, m_reason, verdict.limited, verdict.free_distance_m};
}

void Navigator::notBlocked(const NavInput& input) {
  if (m_blocked_since_s && distance(input.pose, m_blocked_pose.x_m, m_blocked_pose.y_m) >= m_options.progress_m)
    m_blocked_since_s.reset();
}

bool Navigator::blockedTooLong(const NavInput& input) {
  if (!m_blocked_since_s) {
    m_blocked_since_s = input.time_s;
    m_blocked_pose = input.pose;
  }
  return input.time_s - *m_blocked_since_s >= m_options.blocked_timeout_s;
}

NavOutput Navigator::giveUp(const NavInput& input, std::string reason) {
  if (m_goal->kind == NavGoal::Kind::Explore && !m_returning && m_target) {
    giveUpFrontier();
    m_blocked_since_s.reset();
    m_last_plan_failure.reset();
    m_state = NavState::Planning;
    return output(input, {});
  }
  return fail(std::move(reason));
}

NavOutput Navigator::fail(std::string reason) {
  m_state = NavState::Failed;
  m_reason = std::move(reason);
  m_follower.clear();
  return hold();
}

NavOutput Navigator::hold() const { return {{}, m_state, m_reason, false}; }

}  // namespace slamr::nav
