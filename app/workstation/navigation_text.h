#pragma once
// Navigation's words in the interface language: the status bar's progress line and why a goal failed. core/nav
// words its reasons in English (as `slamr navigate` prints them); the ones a user meets are translated here.
#include <QString>

#include <string>

#include "app/workstation/navigation_status.h"

namespace slamr {

// "no path: the goal is in unknown space", "blocked for 10 s", "tag not on the map yet: planta", ... translated;
// a reason this does not know stays as core/nav wrote it.
QString navigationReasonText(const std::string& reason);
// One line for the status bar: "To planta: 2.3 m left", "Reached planta", "Failed: blocked for 10 s", ...; while
// moving on live scans, their age too ("To planta: 2.3 m left, scan 40 ms").
QString navigationStatusText(const NavigationStatus& status);

}  // namespace slamr
