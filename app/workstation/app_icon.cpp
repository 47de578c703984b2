#include "app/workstation/app_icon.h"

namespace slamr {

QIcon applicationIcon() {
  // The embedded SVG (packaging/org.slamr.workstation.svg) makes a build tree look like the installed program.
  return QIcon::fromTheme(QLatin1String(kAppIconName), QIcon(QStringLiteral(":/icons/org.slamr.workstation.svg")));
}

}  // namespace slamr
