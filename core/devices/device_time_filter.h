#pragma once
// Host time from a device's own clock. A message's arrival time is its true time plus a latency that is never
// negative and jitters with the port, the USB bus and the machine's load (a device thread scheduled late on a
// busy laptop). Pairing scans with odometry by arrival lets that jitter bend the motion model, so each message is
// given the time of its device clock mapped to the host: host = device + offset, where the offset is the
// smallest (arrival − device) seen over a sliding window (the least delayed message carries the least jitter;
// the window follows a slow drift between the two clocks). Pure, no Qt: the drivers own one each.
#include <cstdint>
#include <deque>

namespace slamr::devices {

struct DeviceTimeFilterOptions {
  double window_s = 10.0;  // device seconds over which the least delay is looked for
};

// What the device panel shows: how far the device's clock sits from the host's, and how much arrival jittered.
struct DeviceTimeStats {
  double offset_s = 0.0;        // host − device clock
  double jitter_rms_s = 0.0;    // arrival − filtered time, root mean square over the window
  double jitter_max_s = 0.0;    // and its largest value over the window
  std::uint64_t samples = 0;
};

class DeviceTimeFilter {
 public:
  explicit DeviceTimeFilter(const DeviceTimeFilterOptions& options = {}) : m_options(options) {}

  // The host time of a message stamped `device_s` by its device that arrived at `arrival_s`. Never decreases.
  double update(double device_s, double arrival_s);
  // The filter's current offset applied to a device time (a message not yet seen, the ground truth of a run).
  double hostTime(double device_s) const { return device_s + offset(); }
  bool started() const { return !m_window.empty(); }
  DeviceTimeStats stats() const;
  void reset();

 private:
  double offset() const { return m_minima.empty() ? 0.0 : m_minima.front().delay_s; }

  struct Sample {
    double device_s = 0.0;
    double delay_s = 0.0;  // arrival − device
  };
  DeviceTimeFilterOptions m_options;
  std::deque<Sample> m_window;  // every sample of the window, for the jitter figures
  std::deque<Sample> m_minima;  // increasing delays: the front is the window's least (a sliding minimum)
  double m_last_host_s = -1e300;
  std::uint64_t m_samples = 0;
};

// The Pioneer's SIPs carry no time, but the robot sends one every SIP cycle (100 ms by default) on its own clock:
// the device time of a SIP is its cycle number times the cycle. A serial port delivers what the robot sent, late
// or in a burst after a stall of the reading thread, but in full: so each SIP is the cycle after the previous one,
// unless bytes were lost since (`bytes_lost`: the decoder skipped or refused some), when the cycles that went
// missing are read off the filtered arrival. Reading every cycle off the arrival instead would give a SIP delayed
// by more than half a cycle (50 ms; 5 ms of wall time against a simulator ten times faster) the next one's time.
class CycleClock {
 public:
  explicit CycleClock(double cycle_s = 0.1, const DeviceTimeFilterOptions& options = {})
      : m_cycle_s(cycle_s), m_filter(options) {}
  double update(double arrival_s, bool bytes_lost = false);
  const DeviceTimeFilter& filter() const { return m_filter; }
  void reset();

 private:
  double m_cycle_s;
  DeviceTimeFilter m_filter;
  std::int64_t m_cycle = -1;
};

}  // namespace slamr::devices
