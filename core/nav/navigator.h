#pragma once
// Goes to a point, to a tagged object, or explores, on the map the robot is building. A pure state machine:
// each step() takes the data's time, the estimated pose, the latest scan and the latest map snapshot and returns
// the velocity to command; nothing reads a clock, nothing blocks, so a log replays it exactly.
//
//   Idle ──setGoal──▶ Planning ──path──▶ Following ──goal reached──▶ Reached
//                        ▲  │                 │  (map changed, path blocked: replan)
//                        │  └─no path─────────┴─laser stop > stop_before_recovery_s─▶ Recovering ─done─▶ Planning
//   any ──cancel()──▶ Idle          any ──emergencyStop()──▶ Failed ("emergency stop")
//   Failed: "no path: …", "blocked for 10 s", "tag not on the map yet: …"
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/pose2d.h"
#include "core/nav/base_motion.h"
#include "core/nav/cost_map.h"
#include "core/nav/frontier_memory.h"
#include "core/nav/frontier_watch.h"
#include "core/nav/frontiers.h"
#include "core/nav/global_planner.h"
#include "core/nav/path_follower.h"
#include "core/nav/recovery.h"
#include "core/nav/safety_layer.h"
#include "core/nav/tag_goal.h"
#include "core/types/grid_snapshot.h"
#include "core/types/measurements.h"

namespace slamr::nav {

enum class NavState { Idle, Planning, Following, Recovering, Reached, Failed };
std::string_view toString(NavState state);

struct NavGoal {
  enum class Kind { Point, Tag, Explore };
  Kind kind = Kind::Point;
  double x_m = 0.0;  // Point: the target; Tag: the landmark (the tagged object's estimated centre)
  double y_m = 0.0;
  std::optional<double> heading_rad;  // Point: the heading to end with, none for any
  bool tag_known = true;              // Tag: false when the tag has no landmark yet
  std::string label;                  // the tag's name, for messages

  static NavGoal point(double x_m, double y_m, std::optional<double> heading_rad = std::nullopt);
  // landmark: the tag's landmark position when the estimator has one.
  static NavGoal tag(std::string label, std::optional<std::pair<double, double>> landmark_xy_m);
  // Frontier after frontier until none is left, then back to where exploring began.
  static NavGoal explore();
};

struct NavigatorOptions {
  CostMapOptions cost_map;
  PlannerOptions planner;
  PathFollowerOptions follower;
  SafetyOptions safety;
  RecoveryOptions recovery;
  TagGoalOptions tag_goal;
  FrontierOptions frontiers;
  FrontierWatchOptions frontier_watch;
  double map_update_period_s = 1.0;     // a new snapshot rebuilds the cost map at most this often
  double replan_period_s = 2.0;         // and the path is replanned on it at most this often
  double blocked_check_m = 2.5;         // path cells this far ahead are checked against each new cost map
  double stop_before_recovery_s = 2.0;  // stopped by the laser this long: recover
  double blocked_timeout_s = 10.0;      // no progress for this long: fail with "blocked for 10 s"
  double progress_m = 0.3;              // driving this far clears the blocked clock
  double explore_done_radius_m = 0.5;   // a frontier goal with no unknown cell this close is explored
  double return_search_m = 0.6;         // a start inside an inflation is returned to at the nearest cell this close
  double approach_step_back_m = 0.3;    // a kept tag approach the inflation grows over moves this far out, at most
};

struct NavInput {
  double time_s = 0.0;
  Pose2D pose;                                // robot in the map frame (the estimator's pose)
  const LaserScan* scan = nullptr;            // the latest scan, null before the first
  std::shared_ptr<const GridSnapshot> grid;   // the latest map; a different pointer is a changed map
};

struct NavOutput {
  VelocityCommand command;
  NavState state = NavState::Idle;
  std::string reason;          // why it failed (or "cancelled"), else empty
  bool safety_limited = false; // the laser slowed or stopped this command
  double free_distance_m = 0.0;  // the safety layer's free distance along the wanted arc (infinite when clear)
};

class Navigator {
 public:
  explicit Navigator(const NavigatorOptions& options = {});

  void setGoal(const NavGoal& goal);
  void cancel();          // stop and forget the goal: Idle
  void emergencyStop();   // stop at once and stay stopped until the next goal: Failed, "emergency stop"

  NavOutput step(const NavInput& input);

  NavState state() const { return m_state; }
  const std::string& reason() const { return m_reason; }
  const std::optional<NavGoal>& goal() const { return m_goal; }
  // For display: the path being followed, the resolved target pose (the tag's approach pose, the frontier),
  // the frontiers of the last explore choice.
  const NavPath& path() const { return m_follower.path(); }
  std::optional<Pose2D> target() const { return m_target; }
  const std::vector<Frontier>& frontiers() const { return m_frontiers; }
  const CostMap* costMap() const { return m_cost_map ? &*m_cost_map : nullptr; }

 private:
  struct Target {
    Pose2D pose;
    bool has_heading = false;
  };
  NavOutput decide(const NavInput& input);
  bool updateMap(const NavInput& input);
  NavOutput stepPlanning(const NavInput& input);
  NavOutput stepFollowing(const NavInput& input, bool map_changed);
  NavOutput stepRecovering(const NavInput& input);
  std::optional<Target> resolveTarget(const NavInput& input);
  std::optional<Pose2D> steppedBack(const Pose2D& approach) const;
  std::optional<Target> nextFrontier(const NavInput& input);
  Pose2D returnPoint(const Pose2D& start) const;
  std::optional<Pose2D> nearestTraversable(const Pose2D& pose, double radius_m) const;
  bool planTo(const NavInput& input, const Target& target);
  std::expected<NavPath, PlanFailure> planFor(const NavInput& input, const Pose2D& target);
  bool pathBlocked() const;
  bool frontierExplored(const Pose2D& target) const;
  void startRecovery(const NavInput& input);
  bool clearBehind(const Pose2D& pose) const;
  NavOutput fail(std::string reason);
  // Blocked too long: a frontier is given up (exploring goes on), any other goal fails with reason.
  NavOutput giveUp(const NavInput& input, std::string reason);
  NavOutput hold() const;
  NavOutput output(const NavInput& input, const VelocityCommand& wanted);
  void notBlocked(const NavInput& input);
  bool blockedTooLong(const NavInput& input);

  NavigatorOptions m_options;
  GlobalPlanner m_planner;
  PathFollower m_follower;
  SafetyLayer m_safety;
  Recovery m_recovery;
  BaseMotion m_base;  // what the base executes, from the commands step() returned

  NavState m_state = NavState::Idle;
  std::string m_reason;
  std::optional<NavGoal> m_goal;
  std::optional<Pose2D> m_target;
  bool m_target_has_heading = false;

  std::shared_ptr<const GridSnapshot> m_grid;  // the snapshot m_cost_map was built from
  std::optional<CostMap> m_cost_map;
  double m_map_built_s = -1e300;
  double m_planned_s = -1e300;

  std::optional<double> m_stopped_since_s;  // the laser has been stopping the robot since
  std::optional<double> m_blocked_since_s;  // no progress since
  Pose2D m_blocked_pose;
  std::optional<PlanFailure> m_last_plan_failure;

  // Explore
  std::optional<Pose2D> m_explore_start;
  bool m_returning = false;
  std::vector<Frontier> m_frontiers;
  FrontierMemory m_failed_frontiers;
  FrontierWatch m_frontier_watch;    // frontier cells the laser looked at and could not map
  std::optional<double> m_looked_s;  // when the watch last looked
  void watchFrontiers(const NavInput& input);
  std::optional<std::pair<double, double>> m_target_centroid;  // the frontier driven to now
  void giveUpFrontier();
};

}  // namespace slamr::nav
