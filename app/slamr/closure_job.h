#pragma once
// The paper's cycle-closure test: run the readings forward, then the same readings in reverse order through the
// same algorithm; the reversed run must come back to where the forward run started. Against a simulator's ground
// truth it also scores the absolute trajectory error and the tag positions, which the paper could not measure.
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/eval/trajectory_error.h"
#include "core/io/trajectory_io.h"
#include "core/render/path_plot.h"
#include "core/slam/loop_closure_report.h"
#include "core/types/grid_snapshot.h"
#include "core/types/landmark.h"
#include "core/types/measurements.h"
#include "core/types/slam_options.h"

namespace slamr::cli {

struct TrueTag {
  std::string tag_id;
  std::string label;
  double x_m = 0.0;  // the tagged object's centre
  double y_m = 0.0;
};

struct ClosureInput {
  std::vector<Measurement> measurements;  // time order
  std::vector<Pose2D> true_path;          // one per scan, when ground truth is known
  std::vector<TrueTag> true_tags;
};

struct TagError {
  std::string tag_id;
  std::string label;
  double error_m = 0.0;
  int reads = 0;
};

struct ClosureResult {
  std::size_t readings = 0;             // laser scans
  std::vector<TimedPose> forward;
  std::vector<TimedPose> backward;      // in forward order, expressed in the forward run's frame
  double closure_error_m = 0.0;         // backward run's end vs the forward run's start (Table 2)
  double forward_loop_gap_m = 0.0;      // forward end vs forward start (a closed circuit returns to its start)
  double closure_heading_error_rad = 0.0;  // backward run's end vs the forward run's start, in heading
  // Against ground truth, after each run's ATE alignment: the forward run's last pose and the backward run's
  // last pose (scan 0), in heading.
  std::optional<double> forward_final_heading_error_rad;
  std::optional<double> backward_final_heading_error_rad;
  std::optional<AbsoluteTrajectoryError> forward_ate;
  std::optional<AbsoluteTrajectoryError> backward_ate;
  std::optional<AbsoluteTrajectoryError> odometry_ate;  // the scans' raw odometry: the floor SLAM must beat
  std::vector<TagError> tag_errors;
  std::vector<Landmark> landmarks;      // from the forward run
  GridSnapshot map;                     // from the forward run
  std::optional<LoopClosureReport> forward_closures;  // the forward run's pose graph (checked against truth if known)
};

// progress goes from 0 to 1 over both replays (forward first); returning false cancels with an error.
Result<ClosureResult> runClosure(const ClosureInput& input, const SlamOptions& options,
                                 const ProgressFn& progress = {});

// The paper's Figure 9 as PNG bytes: forward solid, backward dotted, the closure error in the heading.
Result<std::string> plotClosurePng(const ClosureResult& result, const std::string& title, int size_px = 800);
// The same plot with the caller's words (a translated heading and legend): `options` gives them and the size.
Result<std::string> plotClosurePng(const ClosureResult& result, const render::PathPlotOptions& options);

// A multi-line human summary (mm, as the paper reports).
std::string describeClosure(const ClosureResult& result);

}  // namespace slamr::cli
