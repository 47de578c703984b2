#include "core/render/text_environment.h"

#include <QGuiApplication>

namespace slamr::render {

namespace {

// QGuiApplication keeps references to argc and argv for its lifetime.
int g_argc = 3;
char g_name[] = "slamr";
char g_platform_flag[] = "-platform";
char g_platform[] = "offscreen";  // no display needed, and fonts still come from fontconfig
char* g_argv[] = {g_name, g_platform_flag, g_platform, nullptr};

}  // namespace

TextEnvironment::TextEnvironment() {
  if (qobject_cast<QGuiApplication*>(QCoreApplication::instance())) {
    m_ready = true;
    return;
  }
  if (QCoreApplication::instance()) return;
  g_argc = 3;
  m_app = std::make_unique<QGuiApplication>(g_argc, g_argv);
  m_ready = true;
}

TextEnvironment::~TextEnvironment() = default;

Result<void> TextEnvironment::ready() const {
  if (m_ready) return {};
  return makeError("rendering text needs a QGuiApplication, and a non-GUI application is already running");
}

}  // namespace slamr::render
