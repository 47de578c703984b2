#include "core/slam/input_guard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace slamr {

namespace {

bool finite(const Pose2D& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.heading_rad); }

// 1, 10, 100, ...: the first occurrence says what is wrong, the later ones how often.
bool isPowerOfTen(std::uint64_t n) {
  while (n >= 10 && n % 10 == 0) n /= 10;
  return n == 1;
}

std::string seconds(double time_s) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3f s", time_s);
  return buffer;
}

}  // namespace

void InputGuard::report(std::uint64_t& counter, const std::string& what) {
  ++counter;
  if (!isPowerOfTen(counter)) return;
  logTo(m_log, LogLevel::Warning, "SLAM input: " + what + " (" + std::to_string(counter) + " so far)");
}

bool InputGuard::acceptOdometry(const OdometryReading& odometry) {
  if (std::isfinite(odometry.time_s) && finite(odometry.pose)) return true;
  report(m_stats.non_finite_odometry, "odometry at " + seconds(odometry.time_s) + " is not finite, ignored");
  return false;
}

bool InputGuard::acceptScan(const LaserScan& scan) {
  const bool geometry_ok = std::isfinite(scan.time_s) && std::isfinite(scan.angle_min_rad) &&
                           std::isfinite(scan.angle_increment_rad) && std::isfinite(scan.range_min_m) &&
                           std::isfinite(scan.range_max_m) && finite(scan.laser_offset) &&
                           (!scan.has_odometry || finite(scan.odometry_pose));
  if (!geometry_ok) {
    report(m_stats.non_finite_scans,
           "scan at " + seconds(scan.time_s) + " has a non-finite time, angle, offset or odometry, dropped");
    return false;
  }
  if (std::any_of(scan.ranges_m.begin(), scan.ranges_m.end(), [](float r) { return !std::isfinite(r); }))
    report(m_stats.non_finite_ranges, "scan at " + seconds(scan.time_s) + " has NaN/inf ranges, those beams ignored");
  if (m_have_scan_time && scan.time_s < m_last_scan_time_s)
    report(m_stats.time_backwards, "scan time goes back from " + seconds(m_last_scan_time_s) + " to " +
                                       seconds(scan.time_s) + "; pose from odometry as usual");
  m_have_scan_time = true;
  m_last_scan_time_s = scan.time_s;
  return true;
}

void InputGuard::noteEmptyScan(double time_s) {
  report(m_stats.empty_scans, "scan at " + seconds(time_s) + " has no valid beam, map not updated");
}

void InputGuard::noteOdometryJump(double jump_m, double limit_m, double time_s) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "odometry jumps %.1f m (limit %.1f m) before the scan at %.3f s", jump_m,
                limit_m, time_s);
  report(m_stats.odometry_jumps, std::string(buffer) + ": treated as a discontinuity, odometry re-anchored");
}

}  // namespace slamr
