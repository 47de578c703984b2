#pragma once
// The odometry a scan is paired with. Live, a scan and the base's readings come from different devices at
// different rates: "the newest reading" is up to a SIP cycle (100 ms) older or newer than the scan, which is
// 11 degrees in a 2 rad/s turn. The track keeps the recent readings so the odometry pose at the scan's own
// time can be interpolated between the readings on either side of it. Keys are times, or times negated when
// the data runs backwards (the cycle-closure test's return pass), so "after" always means "later in the data".
#include <cstddef>
#include <deque>
#include <optional>

#include "core/common/pose2d.h"
#include "core/types/measurements.h"

namespace slamr {

struct OdometryTrackOptions {
  double max_extrapolation_s = 0.25;  // past the newest reading (or before the first) a pose is carried this far
  double keep_s = 2.0;                // readings older than the newest scan by more than this are forgotten
};

class OdometryTrack {
 public:
  explicit OdometryTrack(const OdometryTrackOptions& options = {}) : m_options(options) {}

  // False when the reading is out of key order (a clock running back): it is left out.
  bool add(double key, const OdometryReading& reading);
  bool empty() const { return m_readings.empty(); }
  // A reading at or after `key` is there, so the pose at `key` is an interpolation.
  bool covers(double key) const { return !m_readings.empty() && m_readings.back().key >= key; }
  // The odometry pose at `key`: interpolated between the readings around it, or carried from the nearest
  // reading within max_extrapolation_s; none when no reading is that close.
  std::optional<Pose2D> poseAt(double key) const;
  // Forgets readings no scan after `key` can need (keeps the one before it).
  void forgetBefore(double key);

 private:
  struct Entry {
    double key = 0.0;
    OdometryReading reading;
  };
  OdometryTrackOptions m_options;
  std::deque<Entry> m_readings;
};

// Component-wise interpolation at fraction u in [0, 1], the heading along the shorter way round.
Pose2D interpolatePose(const Pose2D& a, const Pose2D& b, double u);

}  // namespace slamr
