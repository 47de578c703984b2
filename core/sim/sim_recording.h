#pragma once
// Runs a world with a drive script to the end and keeps what the devices produced as slamr
// measurements (the same types CARMEN logs and live devices give), plus the true path for evaluation.
#include <vector>

#include "core/types/measurements.h"
#include "core/sim/drive_script.h"
#include "core/sim/sim_world_runner.h"

namespace slamr::sim {

struct TimedPose {
  double time_s = 0.0;
  Pose2D pose;
};

struct SimRecording {
  std::vector<Measurement> measurements;  // time order
  std::vector<TimedPose> true_path;        // the true pose at every scan
  std::vector<SimTagOutput> tag_reads;
  std::size_t scan_count = 0;
  double duration_s = 0.0;  // sim time when the script finished (or the time limit)
  bool finished = false;    // false when max_time_s ran out first
  Pose2D start_pose;
  Pose2D end_pose;          // true pose at the end
};

// The LaserScan carries the odometry pose taken with it (has_odometry = true).
Measurement toMeasurement(const SimOutput& output, const UrgOptions& laser);

SimRecording recordDrive(const World& world, const DriveScript& script, const SimRunnerOptions& options,
                         double max_time_s = 1200.0);

}  // namespace slamr::sim
