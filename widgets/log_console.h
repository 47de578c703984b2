#pragma once
// A dock showing log lines. Lines arrive from any thread (queued) and are appended in batches by a
// timer, so a burst of warnings costs one repaint, and old lines fall off past a bound.
#include <QDockWidget>
#include <QStringList>

#include "core/common/log_sink.h"

class QPlainTextEdit;
class QTimer;

namespace slamr {

class LogConsole : public QDockWidget {
  Q_OBJECT

 public:
  explicit LogConsole(QWidget* parent = nullptr);

  static constexpr int kMaxLines = 5000;
  QString text() const;  // what the console shows (flushed lines only)
  int pendingLines() const { return static_cast<int>(m_pending.size()); }

  // A LogSink for core code; safe to call from any thread.
  LogSink sink();

 public slots:
  void appendLine(int level, const QString& message);  // level is a slamr::LogLevel
  void flush();

 private:
  QPlainTextEdit* m_text = nullptr;
  QTimer* m_timer = nullptr;
  QStringList m_pending;
};

}  // namespace slamr
