#pragma once
// How many loop closures the back end accepted, and how many of them hold up: against the optimised graph
// (a closure the robust kernel had to override is not consistent with the map) and, where a ground-truth
// trajectory exists (the simulator), against the true relative pose of the two keyframes.
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/keyframe.h"
#include "core/slam/pose_graph.h"

namespace slamr {

struct LoopClosureTolerance {
  double translation_m = 0.10;
  double rotation_rad = 2.0 * std::numbers::pi / 180.0;
};

struct LoopClosureReport {
  int accepted = 0;      // loop-closure edges in the graph
  int consistent = 0;    // of those, residual within tolerance at the optimised node poses
  int truth_checked = 0; // of those, both keyframes had a ground-truth pose
  int truth_correct = 0; // of those, the edge matches the true relative pose within tolerance
  // The searches behind them (the back end's tally): how many ran and why the others were refused.
  int searches = 0;
  int low_score = 0;  // no pose fit the old map well enough
  int ambiguous = 0;  // a different pose fitted almost as well
  int seen_through = 0;  // the fit put walls on floor the old scans saw through (view_free_space.h)
};

// Ground-truth robot pose at a time, when known.
using TruthAt = std::function<std::optional<Pose2D>(double time_s)>;

// `keyframes[i].node` maps keyframes to graph nodes; edges join nodes.
LoopClosureReport reportLoopClosures(const PoseGraph& graph, const std::vector<Keyframe>& keyframes,
                             const LoopClosureTolerance& tolerance = {}, const TruthAt& truth = {});

}  // namespace slamr
