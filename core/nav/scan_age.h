#pragma once
// How old the scan a navigator step stands on is, measured at the step. The age runs from the scan's own stamp
// to now on the clock that made the stamp (the host's device clock for the workstation's live scans, the
// sensor's clock against the simulator's in `slamr navigate --ptys`), never from when the step's caller got the
// scan: a scan that waited behind a busy SLAM worker or a full queue is that much older. The step then runs at
// the scan's host time plus its age, so the safety layer, which compares the step's time with the scan's, adds
// the age to its latency and refuses to translate on a scan older than max_scan_age_s (safety_layer.h).
#include <optional>

#include "core/types/measurements.h"

namespace slamr::nav {

// now_s − stamp_s, both on one clock; never negative (two threads reading one clock may cross by microseconds).
// An unknown stamp (NaN) has no measurable age: 0, the step's own time stands.
double scanAge_s(double now_s, double stamp_s);

// The navigator step's data time for `scan` measured age_s old.
double agedStepTime_s(const LaserScan& scan, double age_s);

// The ages measured over a run: the last one (for the operator), the mean and the largest (for the result line).
class ScanAgeMeter {
 public:
  // Measures the age of a scan stamped stamp_s at now_s (scanAge_s), keeps it and returns it.
  double measure(double now_s, double stamp_s);
  void reset() { *this = {}; }

  std::optional<double> last_s() const { return m_last_s; }
  int count() const { return m_count; }
  double mean_s() const { return m_count > 0 ? m_sum_s / m_count : 0.0; }
  double max_s() const { return m_max_s; }

 private:
  std::optional<double> m_last_s;
  double m_sum_s = 0.0;
  double m_max_s = 0.0;
  int m_count = 0;
};

}  // namespace slamr::nav
