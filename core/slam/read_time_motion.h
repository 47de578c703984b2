#pragma once
// A tag read arrives between two scans, but the estimator's pose is the pose at the last scan: at 0.6 m/s the
// robot has moved up to 6 cm since, which is the size of the whole disagreement between two reads of one tag.
// The odometry of the last two scans gives the rate of motion, and the pose at the read is the scan's pose moved
// on by that rate. Works in either time direction (the cycle-closure test replays the readings reversed).
#include <optional>

#include "core/common/pose2d.h"

namespace slamr {

struct ReadTimeMotionOptions {
  double max_extrapolation_s = 0.3;  // a read further from the last scan is not moved (a gap, not a lag)
  double max_scan_gap_s = 0.5;       // two scans further apart than this give no rate
};

class ReadTimeMotion {
 public:
  explicit ReadTimeMotion(const ReadTimeMotionOptions& options = {}) : m_options(options) {}

  // The odometry pose sampled with each processed scan, in processing order.
  void addScan(double time_s, const Pose2D& odometry);

  // The robot's motion from the last scan to time_s, in the robot frame at the last scan; identity when the rate
  // is unknown (fewer than two scans with odometry, a gap, or a read too far from the scan).
  Pose2D sinceLastScan(double time_s) const;
  // The step between the last two scans (robot frame), identity when unknown: which way the robot is moving.
  Pose2D lastStep() const;
  // The robot's speed along its heading at time_s, in physical time (a reversed replay's steps run backwards in
  // time too, so a robot that drove forwards is positive in both): the last step's speed, carried on by the
  // change from the step before (a reversed replay reaches the run's standing start while still "braking").
  // 0 when unknown, and when the carried-on speed has stopped or turned.
  double forwardSpeedAt_mps(double time_s) const;

 private:
  struct Sample {
    double time_s = 0.0;
    Pose2D odometry;
  };
  ReadTimeMotionOptions m_options;
  std::optional<Sample> m_before_previous;
  std::optional<Sample> m_previous;
  std::optional<Sample> m_last;
};

}  // namespace slamr
