#pragma once
// What navigation reports to the window, by value through queued signals: the navigator's state and why it
// stopped, the goal, the planned path, the target pose and the frontiers, in the map frame (metres).
#include <QMetaType>
#include <QPointF>
#include <QString>

#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2d.h"
#include "core/nav/navigator.h"

namespace slamr {

struct NavigationStatus {
  nav::NavState state = nav::NavState::Idle;
  std::optional<nav::NavGoal::Kind> goal;  // none before the first goal
  QString label;                           // a tag goal's name
  std::string reason;                      // core/nav's words (English): why it failed or stopped
  std::vector<QPointF> path_m;             // the path being followed, start first
  std::optional<Pose2D> target;            // the resolved target: the tag's approach pose, the point, the frontier
  bool target_has_heading = false;
  std::vector<QPointF> frontiers_m;  // the frontier goals of the last explore choice
  double remaining_m = 0.0;          // along the path from the robot
  bool safety_limited = false;       // the laser slowed or stopped the last command
  std::optional<double> scan_age_s;  // how old the last step's scan was (live devices only: scan_clock.h)

  bool active() const {
    return state == nav::NavState::Planning || state == nav::NavState::Following || state == nav::NavState::Recovering;
  }
};

// The reasons the workstation itself stops navigation with (beside core/nav's "cancelled", "emergency stop").
inline constexpr const char* kOperatorTookOver = "operator took over";

void registerNavigationMetaTypes();  // idempotent

}  // namespace slamr

Q_DECLARE_METATYPE(slamr::NavigationStatus)
