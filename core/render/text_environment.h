#pragma once
// Text needs a QGuiApplication: QFont, QFontMetrics and QPainter's text go through the font database the
// platform plugin provides, and without an application they abort. The workstation has one. The command line
// has none (nor a display), so while it exports it holds a TextEnvironment, which makes a QGuiApplication on
// the offscreen platform and drops it afterwards. Make one on the main thread, before any other thread draws.
#include <memory>

#include "core/common/result.h"

class QGuiApplication;

namespace slamr::render {

class TextEnvironment {
 public:
  TextEnvironment();
  ~TextEnvironment();
  TextEnvironment(const TextEnvironment&) = delete;
  TextEnvironment& operator=(const TextEnvironment&) = delete;

  // An error when a plain QCoreApplication runs: fonts cannot be had then, and a second application cannot be made.
  Result<void> ready() const;

 private:
  std::unique_ptr<QGuiApplication> m_app;
  bool m_ready = false;
};

}  // namespace slamr::render
