#include "app/workstation/navigation_text.h"

#include <QCoreApplication>

#include <cmath>
#include <string_view>

namespace slamr {
namespace {

// The translation context of these words (lupdate sees NavigationText::tr).
class NavigationText {
  Q_DECLARE_TR_FUNCTIONS(NavigationText)
};

bool startsWith(const std::string& text, std::string_view prefix) { return text.rfind(prefix, 0) == 0; }

QString goalText(const NavigationStatus& status) {
  if (!status.goal) return NavigationText::tr("the goal");
  switch (*status.goal) {
    case nav::NavGoal::Kind::Tag: return status.label;
    case nav::NavGoal::Kind::Point: return NavigationText::tr("the point");
    case nav::NavGoal::Kind::Explore: return NavigationText::tr("exploring");
  }
  return {};
}

// How old the scan the last step stood on was (live only): a large one explains a robot that slows or only turns.
QString scanAgeText(const NavigationStatus& status) {
  if (!status.scan_age_s) return {};
  return NavigationText::tr(", scan %1 ms").arg(std::lround(*status.scan_age_s * 1000.0));
}

QString movingText(const NavigationStatus& status) {
  const bool exploring = status.goal == nav::NavGoal::Kind::Explore;
  const QString notes =
      (status.safety_limited ? NavigationText::tr(" (slowed by the laser)") : QString()) + scanAgeText(status);
  if (exploring)
    return NavigationText::tr("Exploring, %n frontier(s): %1 m to go", nullptr,
                              static_cast<int>(status.frontiers_m.size()))
               .arg(status.remaining_m, 0, 'f', 1) +
           notes;
  return NavigationText::tr("To %1: %2 m left").arg(goalText(status)).arg(status.remaining_m, 0, 'f', 1) + notes;
}

}  // namespace

QString navigationReasonText(const std::string& reason) {
  if (reason == "no path: the goal is in unknown space")
    return NavigationText::tr("no path: the goal is in unknown space");
  if (reason == "no path: the goal is inside an obstacle")
    return NavigationText::tr("no path: the goal is inside an obstacle");
  if (reason == "no path: the robot is inside an obstacle")
    return NavigationText::tr("no path: the robot is inside an obstacle");
  if (reason == "no path: unreachable") return NavigationText::tr("no path: unreachable");
  if (reason == "no map to navigate on") return NavigationText::tr("no map to navigate on yet");
  if (reason == "cancelled") return NavigationText::tr("cancelled");
  if (reason == "emergency stop") return NavigationText::tr("emergency stop");
  if (reason == kOperatorTookOver) return NavigationText::tr("the operator took over");
  constexpr std::string_view kTagUnknown = "tag not on the map yet: ";
  if (startsWith(reason, kTagUnknown))
    return NavigationText::tr("tag not on the map yet: %1")
        .arg(QString::fromStdString(reason.substr(kTagUnknown.size())));
  constexpr std::string_view kBlocked = "blocked for ";
  if (startsWith(reason, kBlocked) && reason.ends_with(" s"))
    return NavigationText::tr("blocked for %1 s")
        .arg(QString::fromStdString(reason.substr(kBlocked.size(), reason.size() - kBlocked.size() - 2)));
  if (startsWith(reason, "tag goal: no free side"))
    return NavigationText::tr("no free side to stand on beside the tagged object");
  return QString::fromStdString(reason);
}

QString navigationStatusText(const NavigationStatus& status) {
  switch (status.state) {
    case nav::NavState::Idle:
      return status.reason.empty() ? QString()
                                   : NavigationText::tr("Navigation: %1").arg(navigationReasonText(status.reason));
    case nav::NavState::Planning: return NavigationText::tr("Planning a path to %1…").arg(goalText(status));
    case nav::NavState::Following: return movingText(status);
    case nav::NavState::Recovering: return NavigationText::tr("Backing off and turning (to %1)").arg(goalText(status));
    case nav::NavState::Reached:
      return status.goal == nav::NavGoal::Kind::Explore ? NavigationText::tr("Explored: back at the start")
                                                        : NavigationText::tr("Reached %1").arg(goalText(status));
    case nav::NavState::Failed: return NavigationText::tr("Failed: %1").arg(navigationReasonText(status.reason));
  }
  return {};
}

}  // namespace slamr
