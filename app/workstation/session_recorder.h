#pragma once
// The live end of a session: the device threads hand every measurement here and a thread of its own
// appends it to the current session file, so a device thread never waits for the disk (a Save, which
// copies the whole file, would otherwise stall the serial ports). The queue is bounded: beyond it
// measurements are dropped and counted rather than growing without limit.
// The GUI thread posts its own writes (tags, map, trajectory, Save) into the same queue as tasks, so
// they run on this thread in order with the measurements: a Save copies exactly what was recorded
// before it was posted, and measurements arriving meanwhile wait in the queue for the live file.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <stop_token>
#include <thread>
#include <variant>

#include "core/common/log_sink.h"
#include "core/io/session/session_writer.h"
#include "core/types/measurements.h"

namespace slamr {

class SessionRecorder {
 public:
  // `on_new_data` runs on a device thread at the first measurement since the last markSaved():
  // the controller's cue to show the session as modified.
  explicit SessionRecorder(LogSink log = {}, std::function<void()> on_new_data = {}, std::size_t capacity = 20000);
  ~SessionRecorder();  // writes what is queued, then stops its thread

  using Task = std::function<void()>;

  // Any thread; returns at once. Without a writer the measurement is not recorded.
  void record(const Measurement& measurement);
  // Any thread; returns at once. Runs `task` on the recorder's thread after everything queued before it.
  // Tasks are never dropped; they bring their own writer (the current one may have changed by then).
  void post(Task task);
  // Writes what is queued to the current file, then swaps it; returns the previous one (the caller closes it).
  std::shared_ptr<SessionWriter> setWriter(std::shared_ptr<SessionWriter> writer);
  // Waits until every measurement recorded and every task posted so far is done.
  void drain();

  void markSaved();
  bool hasNewSinceSave() const;  // a measurement was recorded since the last markSaved()
  std::uint64_t recorded() const;  // accepted for the current writer
  std::uint64_t dropped() const;   // the queue was full

 private:
  void run(std::stop_token stop);
  using Item = std::variant<Measurement, Task>;
  void writeBatch(std::deque<Item>& batch, const std::shared_ptr<SessionWriter>& writer);
  bool idleLocked() const { return m_queue.empty() && !m_writing; }

  LogSink m_log;
  std::function<void()> m_on_new_data;
  std::size_t m_capacity;
  mutable std::mutex m_mutex;
  std::condition_variable_any m_wake;
  std::condition_variable_any m_idle;
  std::deque<Item> m_queue;
  std::size_t m_queued_measurements = 0;  // of m_queue: the capacity bounds these, not the tasks
  std::shared_ptr<SessionWriter> m_writer;
  bool m_writing = false;
  bool m_new_since_save = false;
  std::uint64_t m_recorded = 0;
  std::uint64_t m_dropped = 0;
  std::uint64_t m_failures = 0;  // thread only
  std::jthread m_thread;         // last: stops and joins before the members it uses go away
};

}  // namespace slamr
