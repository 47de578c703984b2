#pragma once
// Watches the GUI thread from inside the application: how long each event dispatch takes (the
// outermost notify(), so a queued slot, a paint or a timer counts once with everything it calls)
// and how late a high-rate heartbeat timer fires. Either being long means the user sees a stall.
// Each is split with the kernel's own accounting (Linux /proc/thread-self/schedstat): the part the
// GUI thread spent runnable but waiting for a CPU (other processes' load, not our code), and the rest
// (our CPU work, or blocking).
#include <QApplication>
#include <QTimer>

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "bench/stall_watchdog.h"

namespace slamr::bench {

class ProbeApplication : public QApplication {
  Q_OBJECT

 public:
  struct KindStats {
    std::size_t count = 0;
    double total_ms = 0.0;
    double max_ms = 0.0;
    double max_cpu_ms = 0.0;  // GUI-thread CPU time of the longest-CPU dispatch of this kind
  };
  struct Stall {
    double at_s = 0.0;  // since startRecording()
    double duration_ms = 0.0;
    double cpu_ms = -1.0;   // the GUI thread's CPU time within it; -1 unknown
    double wait_ms = -1.0;  // of which runnable, waiting for a CPU (preempted); -1 unknown
    std::string kind;       // receiver class : event type
  };

  ProbeApplication(int& argc, char** argv, int heartbeat_interval_ms, double stall_threshold_ms);
  ~ProbeApplication() override;

  bool notify(QObject* receiver, QEvent* event) override;

  void startRecording();
  void stopRecording();

  const std::vector<double>& dispatchDurations_ms() const { return m_dispatch_ms; }
  const std::vector<double>& dispatchCpu_ms() const { return m_dispatch_cpu_ms; }  // the GUI thread's CPU in each
  const std::vector<double>& heartbeatGaps_ms() const { return m_gap_ms; }
  // The same, less the time the GUI thread waited for a CPU: what our own code (work or blocking)
  // took, which is what an idle machine would show.
  const std::vector<double>& dispatchOwn_ms() const { return m_dispatch_own_ms; }
  const std::vector<double>& heartbeatGapsOwn_ms() const { return m_gap_own_ms; }
  // Every dispatch on the GUI thread, nested ones included, by kind.
  const std::map<std::string, KindStats>& byKind() const { return m_by_kind; }
  const std::vector<Stall>& dispatchStalls() const { return m_dispatch_stalls; }
  const std::vector<Stall>& heartbeatStalls() const { return m_gap_stalls; }
  int heartbeatInterval_ms() const { return m_heartbeat.interval(); }
  // What the kernel said the GUI thread was doing while a heartbeat was late.
  std::vector<std::string> lateSamples() const { return m_watchdog.samples(); }

 private:
  using Clock = std::chrono::steady_clock;
  static double threadCpu_ms();
  double runQueueWait_ms() const;  // of the GUI thread, cumulative; 0 when the kernel does not say
  static std::string kindOf(const QObject* receiver, const QEvent* event);
  double sinceStart_s(Clock::time_point t) const;
  void onHeartbeat();

  double m_threshold_ms;
  bool m_recording = false;
  int m_depth = 0;
  Clock::time_point m_started;
  std::vector<double> m_dispatch_ms;
  std::vector<double> m_dispatch_cpu_ms;
  std::vector<double> m_dispatch_own_ms;
  std::map<std::string, KindStats> m_by_kind;
  std::vector<Stall> m_dispatch_stalls;
  QTimer m_heartbeat;
  Clock::time_point m_last_beat;
  double m_last_beat_cpu_ms = 0.0;
  double m_last_beat_wait_ms = 0.0;
  int m_schedstat_fd = -1;
  std::vector<double> m_gap_ms;
  std::vector<double> m_gap_own_ms;
  std::vector<Stall> m_gap_stalls;
  StallWatchdog m_watchdog;
};

}  // namespace slamr::bench
