#pragma once
// Qt's own messages (QSerialPort's and QFile's warnings, a plugin that fails to load) reach the log console: while
// a forwarder lives, a qInstallMessageHandler handler sends each message to a LogSink (LogConsole::sink() queues
// it to the GUI thread, so a message from any thread is safe) and still to the previous handler (stderr).
#include <QtGlobal>

#include "core/common/log_sink.h"

namespace slamr {

class QtMessageForwarder {
 public:
  explicit QtMessageForwarder(LogSink sink);
  ~QtMessageForwarder();  // the previous handler and sink again
  QtMessageForwarder(const QtMessageForwarder&) = delete;
  QtMessageForwarder& operator=(const QtMessageForwarder&) = delete;

 private:
  QtMessageHandler m_previous_handler = nullptr;
  LogSink m_previous_sink;
};

}  // namespace slamr
