#include "core/devices/device_time_filter.h"

#include <algorithm>
#include <cmath>

namespace slamr::devices {

double DeviceTimeFilter::update(double device_s, double arrival_s) {
  const Sample sample{device_s, arrival_s - device_s};
  m_window.push_back(sample);
  while (!m_minima.empty() && m_minima.back().delay_s >= sample.delay_s) m_minima.pop_back();
  m_minima.push_back(sample);
  while (m_window.front().device_s < device_s - m_options.window_s) m_window.pop_front();
  while (m_minima.front().device_s < device_s - m_options.window_s) m_minima.pop_front();
  ++m_samples;
  m_last_host_s = std::max(m_last_host_s, device_s + offset());
  return m_last_host_s;
}

DeviceTimeStats DeviceTimeFilter::stats() const {
  DeviceTimeStats s;
  s.offset_s = offset();
  s.samples = m_samples;
  if (m_window.empty()) return s;
  double sum2 = 0.0;
  for (const Sample& w : m_window) {
    const double jitter_s = w.delay_s - s.offset_s;
    sum2 += jitter_s * jitter_s;
    s.jitter_max_s = std::max(s.jitter_max_s, jitter_s);
  }
  s.jitter_rms_s = std::sqrt(sum2 / static_cast<double>(m_window.size()));
  return s;
}

void DeviceTimeFilter::reset() {
  m_window.clear();
  m_minima.clear();
  m_last_host_s = -1e300;
}

double CycleClock::update(double arrival_s, bool bytes_lost) {
  if (m_cycle < 0) {
    m_cycle = 0;
  } else if (!bytes_lost) {
    ++m_cycle;
  } else {
    // Some SIPs may be gone: the cycle the filtered clock places this arrival in, at least the one after the last.
    // Arrivals are late, never early, so a delay of up to 0.9 cycle still counts as this cycle.
    const double cycles = (arrival_s - m_filter.hostTime(0.0)) / m_cycle_s;
    m_cycle = std::max<std::int64_t>(m_cycle + 1, static_cast<std::int64_t>(std::floor(cycles + 0.1)));
  }
  return m_filter.update(static_cast<double>(m_cycle) * m_cycle_s, arrival_s);
}

void CycleClock::reset() {
  m_filter.reset();
  m_cycle = -1;
}

}  // namespace slamr::devices
