#include "core/render/text_environment.h"

#include <QGuiApplication>

namespace slamr::render {

namespace {

// QGuiApplication keeps references to argc and argv for its lifetime, and removes the options it read from them,
// so both are set again before each application is made.
int g_argc = 0;
char g_name[] = "slamr";
char g_platform_flag[] = "-platform";
char g_platform[] = "offscreen";  // no display needed, and fonts still come from fontconfig
char* g_argv[4] = {};

}  // namespace

TextEnvironment::TextEnvironment() {
  if (qobject_cast<QGuiApplication*>(QCoreApplication::instance())) {
    m_ready = true;
    return;
  }
  if (QCoreApplication::instance()) return;
  g_argc = 3;
  g_argv[0] = g_name;
  g_argv[1] = g_platform_flag;
  g_argv[2] = g_platform;
  g_argv[3] = nullptr;
  m_app = std::make_unique<QGuiApplication>(g_argc, g_argv);
  m_ready = true;
}

TextEnvironment::~TextEnvironment() = default;

Result<void> TextEnvironment::ready() const {
  if (m_ready) return {};
  return makeError("rendering text needs a QGuiApplication, and a non-GUI application is already running");
}

}  // namespace slamr::render
