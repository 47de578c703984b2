#pragma once
// What the TSan happens-before shim for Qt (tsan_qt_shim.cpp) has done so far: lets a test show the
// shim is linked and its hooks run. Declared weak so a binary without the shim can ask.

struct SlamrTsanQtShimCounts {
  bool registered = false;         // the event-delivery callback is installed
  long releases_posted = 0;        // postEvent / deleteLater / invokeMethod to another object
  long releases_emitted = 0;       // emissions on a queued (or auto) connection
  long acquires_delivered = 0;     // events delivered (any thread)
  long hooks_connected = 0;        // queued (or auto) connections given a release hook
  long thread_ends = 0;            // QThread::finished seen on the finishing thread
  long thread_joins = 0;           // wait() true / isFinished() true / isRunning() false
  long blocking_returns = 0;       // BlockingQueuedConnection calls returned
  long wait_timeouts = 0;          // deliveries that stopped waiting for a post's release (should be 0)
};

__attribute__((weak)) SlamrTsanQtShimCounts slamr_tsan_qt_shim_counts();
