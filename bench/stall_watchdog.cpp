#include "bench/stall_watchdog.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace slamr::bench {
namespace {

std::string readFirstLines(const std::string& path, int lines) {
  std::ifstream in(path);
  std::string line, text;
  for (int i = 0; i < lines && std::getline(in, line); ++i) text += (i ? " < " : "") + line;
  return text;
}

// The few system calls a GUI thread blocks in (x86-64 numbers).
std::string syscallName(const std::string& syscall_line) {
  const std::string nr = syscall_line.substr(0, syscall_line.find(' '));
  if (nr == "0") return "read";
  if (nr == "1") return "write";
  if (nr == "7") return "poll";
  if (nr == "202") return "futex";
  if (nr == "230") return "clock_nanosleep";
  if (nr == "232") return "epoll_wait";
  if (nr == "271") return "ppoll";
  return nr.empty() ? "?" : nr;  // "running" when it is on a CPU
}

}  // namespace

std::int64_t StallWatchdog::now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void StallWatchdog::start(pid_t watched_tid) {
  stop();
  m_tid = watched_tid;
  m_started_ns = now_ns();
  m_last_beat_ns = m_started_ns;
  m_running = true;
  m_thread = std::thread([this] { run(); });
}

void StallWatchdog::beat() { m_last_beat_ns.store(now_ns(), std::memory_order_relaxed); }

void StallWatchdog::stop() {
  m_running = false;
  if (m_thread.joinable()) m_thread.join();
}

std::vector<std::string> StallWatchdog::samples() const {
  std::lock_guard lock(m_mutex);
  return m_samples;
}

std::string StallWatchdog::describeWatched() const {
  const std::string task = "/proc/self/task/" + std::to_string(m_tid) + "/";
  const std::string syscall = readFirstLines(task + "syscall", 1);
  return "in " + syscallName(syscall) + ", wchan " + readFirstLines(task + "wchan", 1) + ", kernel stack " +
         readFirstLines(task + "stack", 4);
}

void StallWatchdog::run() {
  std::int64_t sampled_beat_ns = -1;  // one sample per late beat
  while (m_running) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const std::int64_t beat_ns = m_last_beat_ns.load(std::memory_order_relaxed);
    const double late_ms = double(now_ns() - beat_ns) * 1e-6;
    if (late_ms < m_late_ms || beat_ns == sampled_beat_ns) continue;
    sampled_beat_ns = beat_ns;
    char head[64];
    std::snprintf(head, sizeof head, "t=%7.2f s, %5.1f ms late: ", double(beat_ns - m_started_ns) * 1e-9, late_ms);
    const std::string sample = head + describeWatched();
    std::lock_guard lock(m_mutex);
    m_samples.push_back(sample);
  }
}

}  // namespace slamr::bench
