#pragma once
// Looks at a thread while it is late: when its heartbeat is more than `late_ms` overdue, reads once
// what the kernel says it is doing (/proc/self/task/TID/syscall, wchan and, as root, its kernel
// stack), so a stall with little CPU can be told apart: a poll() that slept, a futex (a lock), a
// page fault, a read.
#include <sys/types.h>

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace slamr::bench {

class StallWatchdog {
 public:
  explicit StallWatchdog(double late_ms) : m_late_ms(late_ms) {}
  ~StallWatchdog() { stop(); }
  StallWatchdog(const StallWatchdog&) = delete;
  StallWatchdog& operator=(const StallWatchdog&) = delete;

  void start(pid_t watched_tid);
  void beat();  // from the watched thread
  void stop();
  std::vector<std::string> samples() const;

 private:
  static std::int64_t now_ns();
  void run();
  std::string describeWatched() const;

  double m_late_ms;
  pid_t m_tid = 0;
  std::atomic<std::int64_t> m_last_beat_ns{0};
  std::atomic<bool> m_running{false};
  std::int64_t m_started_ns = 0;
  std::thread m_thread;
  mutable std::mutex m_mutex;
  std::vector<std::string> m_samples;
};

}  // namespace slamr::bench
