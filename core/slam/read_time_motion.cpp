#include "core/slam/read_time_motion.h"

#include <cmath>

namespace slamr {
namespace {

// Two scans this far apart give a rate: not the same instant twice (no division by zero), and not a gap.
bool usableScanGap(double gap_s, double max_gap_s) { return std::abs(gap_s) > 1e-6 && std::abs(gap_s) <= max_gap_s; }

}  // namespace

void ReadTimeMotion::addScan(double time_s, const Pose2D& odometry) {
  m_before_previous = m_previous;
  m_previous = m_last;
  m_last = Sample{time_s, odometry};
}

Pose2D ReadTimeMotion::sinceLastScan(double time_s) const {
  if (!m_previous || !m_last) return {};
  const double scan_gap_s = m_last->time_s - m_previous->time_s;
  const double since_s = time_s - m_last->time_s;
  if (!usableScanGap(scan_gap_s, m_options.max_scan_gap_s) || !(std::abs(since_s) <= m_options.max_extrapolation_s)) {
    return {};
  }
  // Constant twist over a tenth of a second: scaling the last step is exact enough at a few centimetres.
  const Pose2D step = lastStep();
  const double f = since_s / scan_gap_s;
  return {f * step.x_m, f * step.y_m, f * step.heading_rad};
}

namespace {

struct StepSpeed {
  double mid_s = 0.0;
  double speed_mps = 0.0;
};

std::optional<StepSpeed> stepSpeed(double from_s, const Pose2D& from, double to_s, const Pose2D& to, double max_gap_s) {
  const double gap_s = to_s - from_s;
  if (!usableScanGap(gap_s, max_gap_s)) return std::nullopt;
  return StepSpeed{0.5 * (from_s + to_s), relativePose(from, to).x_m / gap_s};
}

}  // namespace

double ReadTimeMotion::forwardSpeedAt_mps(double time_s) const {
  if (!m_previous || !m_last) return 0.0;
  const auto last =
      stepSpeed(m_previous->time_s, m_previous->odometry, m_last->time_s, m_last->odometry, m_options.max_scan_gap_s);
  if (!last) return 0.0;
  if (!(std::abs(time_s - m_last->time_s) <= m_options.max_extrapolation_s)) return last->speed_mps;
  if (!m_before_previous) return last->speed_mps;
  const auto before = stepSpeed(m_before_previous->time_s, m_before_previous->odometry, m_previous->time_s,
                                m_previous->odometry, m_options.max_scan_gap_s);
  if (!before || !(std::abs(last->mid_s - before->mid_s) > 1e-6)) return last->speed_mps;
  const double rate = (last->speed_mps - before->speed_mps) / (last->mid_s - before->mid_s);
  const double at = last->speed_mps + rate * (time_s - last->mid_s);
  return at * last->speed_mps > 0.0 ? at : 0.0;
}

Pose2D ReadTimeMotion::lastStep() const {
  if (!m_previous || !m_last) return {};
  return relativePose(m_previous->odometry, m_last->odometry);
}

}  // namespace slamr
