#pragma once
// `slamr live`: the operator's path without the window. The simulator serves its three devices on
// pseudo-terminals, the real drivers read them, and the workstation's own SLAM worker maps what they send, in real
// time (or the simulator's time scale). What comes out is what the workstation would show, export and store, so
// tests and benchmarks measure the live product, not an offline stand-in.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/io/trajectory_io.h"
#include "core/runtime/runtime_types.h"
#include "core/types/grid_snapshot.h"
#include "core/types/landmark.h"
#include "core/types/measurements.h"
#include "core/types/slam_options.h"
#include "app/slamr/tag_outputs.h"

namespace slamr::cli {

struct LiveOptions {
  std::string world;  // a shipped name or a file
  std::string drive;  // a shipped name or a file
  std::uint64_t sim_seed = 1;
  double time_scale = 1.0;      // the simulator's speed; the drivers' clocks follow it
  double max_sim_s = 1200.0;    // give up when the drive has not finished by then (simulated seconds)
  double settle_s = 1.0;        // simulated seconds of data kept after the drive ends
  SlamOptions slam;
};

struct LiveResult {
  std::vector<TimedPose> trajectory;    // the worker's final published trajectory: what the workstation shows
  std::vector<TimedPose> ground_truth;  // the true pose at each trajectory pose, on its clock and in its frame
  GridSnapshot map;
  std::vector<Landmark> landmarks;
  std::vector<Measurement> recorded;    // every measurement as it arrived (what a session stores)
  std::vector<Measurement> paired;      // in the order the estimator took them, scans with their odometry
  TagNames names;                       // the world's tag labels
  WorkerStats worker;                   // dropped > 0 means the run is not comparable offline
  double sim_s = 0.0;
  double wall_s = 0.0;
  bool drive_finished = false;
};

using LiveProgress = std::function<void(double sim_s, const WorkerStats& stats)>;

// Needs a QCoreApplication; runs its event loop until the drive ends.
Result<LiveResult> runLive(const LiveOptions& options, const LiveProgress& progress = {});

// DIR/trajectory.txt, ground_truth.txt, recording.clf, session.slamr, map.pgm/.yaml, a grey map.png, tags.csv.
Result<void> writeLiveOutputs(const std::string& dir, const LiveResult& result, const SlamOptions& options);
// DIR/map.png and map.svg labelled (the renderer needs its own Gui application: call with no Qt application alive).
Result<void> writeLivePictures(const std::string& dir, const LiveResult& result, const std::string& title);

}  // namespace slamr::cli
