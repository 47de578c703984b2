#include "core/slam/read_time_motion.h"

#include <cmath>

namespace slamr {

void ReadTimeMotion::addScan(double time_s, const Pose2D& odometry) {
  m_previous = m_last;
  m_last = Sample{time_s, odometry};
}

Pose2D ReadTimeMotion::sinceLastScan(double time_s) const {
  if (!m_previous || !m_last) return {};
  const double scan_gap_s = m_last->time_s - m_previous->time_s;
  const double since_s = time_s - m_last->time_s;
  if (!(std::abs(scan_gap_s) > 1e-6) || std::abs(scan_gap_s) > m_options.max_scan_gap_s ||
      !(std::abs(since_s) <= m_options.max_extrapolation_s)) {
    return {};
  }
  // Constant twist over a tenth of a second: scaling the last step is exact enough at a few centimetres.
  const Pose2D step = lastStep();
  const double f = since_s / scan_gap_s;
  return {f * step.x_m, f * step.y_m, f * step.heading_rad};
}

Pose2D ReadTimeMotion::lastStep() const {
  if (!m_previous || !m_last) return {};
  return relativePose(m_previous->odometry, m_last->odometry);
}

}  // namespace slamr
