#include "widgets/qt_message_forwarder.h"

#include <QString>
#include <cstdio>
#include <mutex>
#include <utility>

namespace slamr {
namespace {

// Qt's handler is a plain function, so what it forwards to is process-wide state, guarded for calls from any thread.
std::mutex g_mutex;
LogSink g_sink;
QtMessageHandler g_previous = nullptr;
thread_local bool t_forwarding = false;  // a message raised while forwarding one is not forwarded again

LogLevel levelOf(QtMsgType type) {
  switch (type) {
    case QtDebugMsg: return LogLevel::Debug;
    case QtInfoMsg: return LogLevel::Info;
    case QtWarningMsg: return LogLevel::Warning;
    case QtCriticalMsg:
    case QtFatalMsg: return LogLevel::Error;
  }
  return LogLevel::Warning;
}

std::string lineOf(const QMessageLogContext& context, const QString& message) {
  const QString category = QString::fromLatin1(context.category ? context.category : "");
  const bool named = !category.isEmpty() && category != QLatin1String("default");
  return (QStringLiteral("Qt") + (named ? QStringLiteral(" (%1)").arg(category) : QString()) + QStringLiteral(": ") +
          message).toStdString();
}

void forward(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  LogSink sink;
  QtMessageHandler previous = nullptr;
  {
    const std::lock_guard lock(g_mutex);
    sink = g_sink;
    previous = g_previous;
  }
  // Debug lines stay on stderr: Qt's own are off unless asked for, and ours go to the sink directly.
  if (sink && type != QtDebugMsg && !t_forwarding) {
    t_forwarding = true;
    sink(levelOf(type), lineOf(context, message));
    t_forwarding = false;
  }
  if (previous) previous(type, context, message);
  else std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, context, message)));
}

}  // namespace

QtMessageForwarder::QtMessageForwarder(LogSink sink) {
  const std::lock_guard lock(g_mutex);
  m_previous_sink = std::exchange(g_sink, std::move(sink));
  m_previous_handler = qInstallMessageHandler(forward);
  if (m_previous_handler != forward) g_previous = m_previous_handler;  // nested forwarders keep the outermost
}

QtMessageForwarder::~QtMessageForwarder() {
  const std::lock_guard lock(g_mutex);
  g_sink = std::move(m_previous_sink);
  qInstallMessageHandler(m_previous_handler);
}

}  // namespace slamr
