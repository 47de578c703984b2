#pragma once
// Replays a CARMEN log through the estimator and collects what `slamr map` writes. Qt-free so that the
// workstation's replay and the benchmarks can run the very same job.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/common/log_sink.h"
#include "core/common/result.h"
#include "core/io/carmen_reader.h"
#include "core/io/trajectory_io.h"
#include "core/slam/loop_closure_report.h"
#include "core/types/grid_snapshot.h"
#include "core/types/landmark.h"
#include "core/types/slam_options.h"
#include "app/slamr/tag_outputs.h"

namespace slamr::cli {

struct MapJobResult {
  std::vector<TimedPose> trajectory;  // one pose per scan, in file order
  GridSnapshot map;
  std::vector<Landmark> landmarks;
  CarmenReadStats read_stats;
  double data_duration_s = 0.0;  // last scan time − first scan time
  double wall_s = 0.0;
  std::optional<LoopClosureReport> closures;  // when the estimator has a pose graph
  int keyframes = 0;         // keyframes made, and of those the ones pruned as redundant (history_pruning.h)
  int keyframes_pruned = 0;
  int scans_pruned = 0;      // integrated scans dropped with them
};

// fraction of the file read, scans processed; return false to cancel.
using MapJobProgress = std::function<bool(double fraction, std::size_t scans)>;

struct MapJobOptions {
  SlamOptions slam;
  CarmenReadOptions read;
  bool odometry_only = false;  // the trajectory is the raw odometry: the floor every estimator must beat
};

Result<MapJobResult> runMapJob(const std::string& log_path, const MapJobOptions& options, const LogSink& log,
                               const MapJobProgress& progress);

// Writes DIR/map.pgm, DIR/map.yaml, DIR/trajectory.txt, DIR/trajectory.tum (TUM: t x y z qx qy qz qw) and
// DIR/map.png (creating DIR). With a trajectory map.png is
// the rendered map (cropped, the trajectory, a scale bar, titled title) and DIR/map.svg the same picture; with tags
// (read or named) also DIR/tags.csv, and the pictures label the tags.
Result<void> writeMapOutputs(const std::string& dir, const MapJobResult& result, const TagNames& names = {},
                             const std::string& title = {});

}  // namespace slamr::cli
