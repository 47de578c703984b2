#pragma once
// `slamr navigate`: the robot goes to a tag, to a point, or explores, on the map it builds, and the run is scored
// against the simulator's true world. The mapping lap (a drive script, as an operator's lap would) comes first
// when the goal needs a map; then core/nav's navigator drives, fed only what a real robot has: the estimator's pose
// and map, and the latest scan. In-process by default (flat out, deterministic); over the simulator's
// pseudo-terminals with the real drivers and the workstation's SLAM worker with `ptys` (navigate_pty.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/slamr/navigate_measure.h"
#include "app/slamr/tag_outputs.h"
#include "core/common/result.h"
#include "core/io/trajectory_io.h"
#include "core/sim/noise_profile.h"
#include "core/types/grid_snapshot.h"
#include "core/types/landmark.h"
#include "core/types/slam_options.h"

namespace slamr::cli {

struct NavigateOptions {
  std::string world;  // a shipped name or a file
  std::string to;     // a tag's label or ID, "X,Y" (world frame, metres) or "explore"
  std::string drive;  // the mapping lap: a drive, "none", or empty for the default (navigate_goal.h lapDrive)
  std::uint64_t sim_seed = 1;
  sim::NoiseProfile noise = sim::NoiseProfile::Ideal;  // the simulator's sensor and odometry noise
  std::optional<double> timeout_s;                     // simulated seconds for the goal; none: scaled to the world
  bool ptys = false;
  double time_scale = 1.0;  // ptys: the simulator's speed
  bool trace = false;       // in-process: keep a line per navigator step (navigate_trace.h)
  SlamOptions slam;
};

struct NavigateResult {
  NavigateMeasures measures;
  std::vector<TimedPose> trajectory;    // the estimator's, map frame, lap included
  std::vector<TimedPose> ground_truth;  // the true pose at each trajectory pose, same clock, in the map frame
  GridSnapshot map;
  std::vector<Landmark> landmarks;
  TagNames names;
  std::optional<std::string> lap;  // the drive mapped first
  double lap_s = 0.0;              // simulated seconds of the lap
  double timeout_s = 0.0;
  double wall_s = 0.0;
  std::string trace;                                    // the trace's text when asked for, else empty
  std::optional<std::pair<double, double>> scan_age_s;  // ptys: mean and max age of the scan at a step (sim s)
};

// Checks the world and the goal before running: an unknown world or tag is an error, no run.
Result<NavigateResult> runNavigate(const NavigateOptions& options);
// The pty path: needs a QCoreApplication (navigate_pty.cpp).
Result<NavigateResult> runNavigateOverPtys(const NavigateOptions& options);

// DIR/trajectory.txt, ground_truth.txt, map.pgm/.yaml, tags.csv, map.png/.svg and result.txt (the result line);
// DIR/trace.txt when the run kept a trace.
Result<void> writeNavigateOutputs(const std::string& dir, const NavigateResult& result, const std::string& title);

}  // namespace slamr::cli
