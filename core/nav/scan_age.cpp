#include "core/nav/scan_age.h"

#include <algorithm>
#include <cmath>

namespace slamr::nav {

double scanAge_s(double now_s, double stamp_s) {
  const double age_s = now_s - stamp_s;
  return std::isnan(age_s) ? 0.0 : std::max(0.0, age_s);
}

double agedStepTime_s(const LaserScan& scan, double age_s) { return scan.time_s + age_s; }

double ScanAgeMeter::measure(double now_s, double stamp_s) {
  const double age_s = scanAge_s(now_s, stamp_s);
  m_last_s = age_s;
  m_sum_s += age_s;
  m_max_s = std::max(m_max_s, age_s);
  ++m_count;
  return age_s;
}

}  // namespace slamr::nav
