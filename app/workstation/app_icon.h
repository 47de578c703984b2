#pragma once
// The application's icon: the desktop theme's (installed by the package) or the copy embedded in the binary.
#include <QIcon>

namespace slamr {

inline constexpr const char* kAppIconName = "org.slamr.workstation";

QIcon applicationIcon();

}  // namespace slamr
