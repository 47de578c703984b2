#include "core/slam/odometry_track.h"

#include <algorithm>
#include <cmath>

namespace slamr {

Pose2D interpolatePose(const Pose2D& a, const Pose2D& b, double u) {
  return {a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m),
          normalizeAngle(a.heading_rad + u * normalizeAngle(b.heading_rad - a.heading_rad))};
}

bool OdometryTrack::add(double key, const OdometryReading& reading) {
  if (!m_readings.empty() && key < m_readings.back().key) return false;
  m_readings.push_back({key, reading});
  return true;
}

std::optional<Pose2D> OdometryTrack::poseAt(double key) const {
  if (m_readings.empty()) return std::nullopt;
  const auto after = std::lower_bound(m_readings.begin(), m_readings.end(), key,
                                      [](const Entry& e, double k) { return e.key < k; });
  if (after != m_readings.end() && after->key == key) return after->reading.pose;
  if (after == m_readings.begin()) {
    // Before the first reading: the robot is taken to be where that reading says (the base starts streaming
    // a moment after the laser), within the extrapolation bound.
    if (after->key - key > m_options.max_extrapolation_s) return std::nullopt;
    return after->reading.pose;
  }
  const Entry& before = *std::prev(after);
  if (after == m_readings.end()) {
    // Past the newest reading: only where the wait for the next one was given up (a base that stopped).
    if (key - before.key > m_options.max_extrapolation_s) return std::nullopt;
    return before.reading.pose;
  }
  const double span = after->key - before.key;
  const double u = span > 0.0 ? (key - before.key) / span : 0.0;
  return interpolatePose(before.reading.pose, after->reading.pose, u);
}

void OdometryTrack::forgetBefore(double key) {
  while (m_readings.size() > 2 && m_readings[1].key < key - m_options.keep_s) m_readings.pop_front();
}

}  // namespace slamr
