#pragma once
// The live end of a session: the device threads hand every measurement here and a thread of its own
// appends it to the current session file, so a device thread never waits for the disk (a Save, which
// copies the whole file, would otherwise stall the serial ports). The queue is bounded: beyond it
// measurements are dropped and counted rather than growing without limit.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <stop_token>
#include <thread>

#include "core/common/log_sink.h"
#include "core/io/session/session_writer.h"
#include "core/slam/measurements.h"

namespace slamr {

class SessionRecorder {
 public:
  // `on_new_data` runs on a device thread at the first measurement since the last markSaved():
  // the controller's cue to show the session as modified.
  explicit SessionRecorder(LogSink log = {}, std::function<void()> on_new_data = {}, std::size_t capacity = 20000);
  ~SessionRecorder();  // writes what is queued, then stops its thread

  // Any thread; returns at once. Without a writer the measurement is not recorded.
  void record(const Measurement& measurement);
  // Writes what is queued to the current file, then swaps it; returns the previous one (the caller closes it).
  std::shared_ptr<SessionWriter> setWriter(std::shared_ptr<SessionWriter> writer);
  // Waits until every measurement recorded so far is in the file (before a Save).
  void drain();

  void markSaved();
  std::uint64_t recorded() const;  // accepted for the current writer
  std::uint64_t dropped() const;   // the queue was full

 private:
  void run(std::stop_token stop);
  void writeBatch(std::deque<Measurement>& batch, const std::shared_ptr<SessionWriter>& writer);
  bool idleLocked() const { return m_queue.empty() && !m_writing; }

  LogSink m_log;
  std::function<void()> m_on_new_data;
  std::size_t m_capacity;
  mutable std::mutex m_mutex;
  std::condition_variable_any m_wake;
  std::condition_variable_any m_idle;
  std::deque<Measurement> m_queue;
  std::shared_ptr<SessionWriter> m_writer;
  bool m_writing = false;
  bool m_new_since_save = false;
  std::uint64_t m_recorded = 0;
  std::uint64_t m_dropped = 0;
  std::uint64_t m_failures = 0;  // thread only
  std::jthread m_thread;         // last: stops and joins before the members it uses go away
};

}  // namespace slamr
