#include "bench/gui_thread_probe.h"

#include <QMetaEnum>
#include <QThread>

#include <cstdlib>
#include <ctime>

#include <fcntl.h>
#include <unistd.h>

namespace slamr::bench {

ProbeApplication::ProbeApplication(int& argc, char** argv, int heartbeat_interval_ms, double stall_threshold_ms)
    : QApplication(argc, argv), m_threshold_ms(stall_threshold_ms), m_watchdog(stall_threshold_ms) {
  m_heartbeat.setTimerType(Qt::PreciseTimer);
  m_heartbeat.setInterval(heartbeat_interval_ms);
  connect(&m_heartbeat, &QTimer::timeout, this, &ProbeApplication::onHeartbeat);
}

ProbeApplication::~ProbeApplication() {
  if (m_schedstat_fd >= 0) ::close(m_schedstat_fd);
}

bool ProbeApplication::notify(QObject* receiver, QEvent* event) {
  // Other threads' objects (worker, devices) are delivered through here too: only the GUI thread counts.
  if (!m_recording || QThread::currentThread() != thread()) return QApplication::notify(receiver, event);
  // Read before delivery: the receiver may delete the event (deferred delete) or itself.
  const std::string kind = kindOf(receiver, event);
  const bool outermost = m_depth == 0;
  const double wait_begin_ms = outermost ? runQueueWait_ms() : 0.0;
  const double cpu_begin_ms = threadCpu_ms();
  const Clock::time_point begin = Clock::now();
  ++m_depth;
  const bool handled = QApplication::notify(receiver, event);
  --m_depth;
  const double duration_ms = std::chrono::duration<double, std::milli>(Clock::now() - begin).count();
  const double cpu_ms = threadCpu_ms() - cpu_begin_ms;
  const double wait_ms = outermost ? runQueueWait_ms() - wait_begin_ms : 0.0;
  KindStats& stats = m_by_kind[kind];
  ++stats.count;
  stats.total_ms += duration_ms;
  stats.max_ms = std::max(stats.max_ms, duration_ms);
  stats.max_cpu_ms = std::max(stats.max_cpu_ms, cpu_ms);
  if (outermost && m_recording) {
    m_dispatch_ms.push_back(duration_ms);
    m_dispatch_cpu_ms.push_back(cpu_ms);
    m_dispatch_own_ms.push_back(std::max(0.0, duration_ms - wait_ms));
    if (duration_ms > m_threshold_ms)
      m_dispatch_stalls.push_back({sinceStart_s(begin), duration_ms, cpu_ms, wait_ms, kind});
  }
  return handled;
}

void ProbeApplication::startRecording() {
  // Opened here, on the GUI thread: thread-self names the thread that opens it.
  if (m_schedstat_fd < 0) m_schedstat_fd = ::open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
  m_started = m_last_beat = Clock::now();
  m_last_beat_cpu_ms = threadCpu_ms();
  m_last_beat_wait_ms = runQueueWait_ms();
  m_recording = true;
  m_heartbeat.start();
  m_watchdog.start(::gettid());
}

void ProbeApplication::stopRecording() {
  m_recording = false;
  m_heartbeat.stop();
  m_watchdog.stop();
}

std::string ProbeApplication::kindOf(const QObject* receiver, const QEvent* event) {
  static const QMetaEnum types = QMetaEnum::fromType<QEvent::Type>();
  const char* type = types.valueToKey(event->type());
  std::string kind = receiver ? receiver->metaObject()->className() : "null";
  kind += ':';
  kind += type ? type : std::to_string(int(event->type()));
  return kind;
}

double ProbeApplication::threadCpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// schedstat: "time on CPU (ns), time runnable waiting on a run queue (ns), time slices".
double ProbeApplication::runQueueWait_ms() const {
  if (m_schedstat_fd < 0) return 0.0;
  char text[96];
  const ssize_t n = ::pread(m_schedstat_fd, text, sizeof text - 1, 0);
  if (n <= 0) return 0.0;
  text[n] = '\0';
  char* end = nullptr;
  std::strtoull(text, &end, 10);
  return double(std::strtoull(end, nullptr, 10)) * 1e-6;
}

double ProbeApplication::sinceStart_s(Clock::time_point t) const {
  return std::chrono::duration<double>(t - m_started).count();
}

void ProbeApplication::onHeartbeat() {
  if (!m_recording) return;
  m_watchdog.beat();
  const Clock::time_point now = Clock::now();
  const double cpu_ms = threadCpu_ms();
  const double wait_ms = runQueueWait_ms();
  const double gap_ms = std::chrono::duration<double, std::milli>(now - m_last_beat).count();
  const double gap_cpu_ms = cpu_ms - m_last_beat_cpu_ms;
  const double gap_wait_ms = wait_ms - m_last_beat_wait_ms;
  m_last_beat = now;
  m_last_beat_cpu_ms = cpu_ms;
  m_last_beat_wait_ms = wait_ms;
  m_gap_ms.push_back(gap_ms);
  m_gap_own_ms.push_back(std::max(0.0, gap_ms - gap_wait_ms));
  if (gap_ms > m_threshold_ms)
    m_gap_stalls.push_back({sinceStart_s(now), gap_ms, gap_cpu_ms, gap_wait_ms, "heartbeat gap"});
}

}  // namespace slamr::bench
