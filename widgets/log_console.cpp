#include "widgets/log_console.h"

#include <QPlainTextEdit>
#include <QPointer>
#include <QTime>
#include <QTimer>

namespace slamr {
namespace {
constexpr int kFlushInterval_ms = 150;

QString levelTag(int level) {
  switch (static_cast<LogLevel>(level)) {
    case LogLevel::Debug: return QStringLiteral("debug");
    case LogLevel::Info: return QStringLiteral("info");
    case LogLevel::Warning: return QStringLiteral("warning");
    case LogLevel::Error: return QStringLiteral("error");
  }
  return QStringLiteral("?");
}
}  // namespace

LogConsole::LogConsole(QWidget* parent) : QDockWidget(tr("Log"), parent) {
  setObjectName(QStringLiteral("logDock"));
  m_text = new QPlainTextEdit(this);
  m_text->setReadOnly(true);
  m_text->setMaximumBlockCount(kMaxLines);
  m_text->setFont(QFont(QStringLiteral("Monospace"), 9));
  setWidget(m_text);
  m_timer = new QTimer(this);
  m_timer->setInterval(kFlushInterval_ms);
  m_timer->setSingleShot(true);
  connect(m_timer, &QTimer::timeout, this, &LogConsole::flush);
}

QString LogConsole::text() const { return m_text->toPlainText(); }

LogSink LogConsole::sink() {
  QPointer<LogConsole> self(this);
  return [self](LogLevel level, const std::string& message) {
    if (!self) return;
    QMetaObject::invokeMethod(self, "appendLine", Qt::QueuedConnection, Q_ARG(int, static_cast<int>(level)),
                              Q_ARG(QString, QString::fromStdString(message)));
  };
}

void LogConsole::appendLine(int level, const QString& message) {
  // Drop the oldest pending lines too, so a flood cannot grow the buffer without bound.
  if (m_pending.size() >= kMaxLines) m_pending.removeFirst();
  m_pending.append(QStringLiteral("%1 [%2] %3")
                       .arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz")), levelTag(level), message));
  if (!m_timer->isActive()) m_timer->start();
}

void LogConsole::flush() {
  if (m_pending.isEmpty()) return;
  m_text->appendPlainText(m_pending.join(u'\n'));
  m_pending.clear();
}

}  // namespace slamr
