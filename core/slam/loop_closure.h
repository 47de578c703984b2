#pragma once
// Loop-closure detection: the newest keyframe (with the last few before it, as one local scan) is searched by
// branch and bound over a likelihood field rendered from old keyframes near its estimated pose. A match becomes a
// pose-graph edge only when it scores well and no clearly different pose scores nearly as well.
#include <vector>

#include "core/slam/branch_and_bound_matcher.h"
#include "core/slam/keyframe.h"
#include "core/slam/loop_search_scratch.h"
#include "core/slam/pose_graph.h"
#include "core/slam/view_free_space.h"

namespace slamr {

struct LoopClosureOptions {
  double search_radius_m = 4.0;     // old keyframes whose estimated position lies this close are candidates
  double min_travel_gap_m = 10.0;   // ...and that were driven past at least this much path ago
  int max_render_keyframes = 60;    // nearest candidates rendered into the local field
  double query_travel_m = 1.5;      // keyframes this far back along the path join the query scan
  double max_point_range_m = 10.0;  // hits farther away are left out of field and query (angular lever arm)
  double resolution_m = 0.05;       // field lattice
  double field_sigma_m = 0.05;      // Gaussian spread of each hit in the field
  BranchAndBoundOptions search;     // window, minimum score, rival exclusion zone
  double rival_ratio = 0.9;         // reject when a rival scores at least this fraction of the winner
  // Reject when the match puts more than this fraction of the query on floor an old scan saw through
  // (view_free_space.h) than the estimate does: a pose the field scores well can still lay a wall across a room
  // no candidate saw hits in.
  double max_seen_through_fraction = 0.05;
  double seen_through_field_below = 0.01;  // ...and lies this far from every old hit (field 0.01: about 3 sigma)
  ViewFreeSpaceOptions free_space;
  int refine_iterations = 10;       // Gauss-Newton polish on the field after the discrete search
  double sigma_xy_m = 0.05;         // the edge's assumed standard deviations
  double sigma_heading_rad = 0.02;
};

enum class LoopVerdict { kAccepted, kNoCandidates, kLowScore, kAmbiguous, kSeenThrough };

struct LoopClosureResult {
  LoopVerdict verdict = LoopVerdict::kNoCandidates;
  PoseGraphEdge edge;        // valid when accepted: from = nearest old keyframe's node, to = current's
  double score = 0.0;
  double rival_score = 0.0;
  int seen_through = 0;      // query points on floor an old scan saw through (when the score and rivals passed)
  int seen_through_at_guess = 0;  // the same at the estimate the search started from
  Pose2D matched_pose;       // the current keyframe's pose as the old map sees it
};

// Query points: the current keyframe's hits plus those of the keyframes just before it, in its frame,
// one per cell of `resolution_m`.
std::vector<Point2f> buildQueryPoints(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int current,
                                      const LoopClosureOptions& options);

// Everything one search reads, copied out of the keyframes and the graph, so that it can run on another thread
// while they change (pose_graph_back_end.h's background search).
struct LoopSearchInput {
  struct View {
    int node = 0;
    Pose2D pose;                // the old keyframe's estimated pose when the search was prepared
    std::vector<Point2f> hits;  // its hits within max_point_range_m
    Pose2D laser_offset;        // the rays' origin in its robot frame
  };
  int current_node = -1;
  Pose2D guess;                  // the current keyframe's estimated pose
  std::vector<Point2f> query;    // buildQueryPoints
  std::vector<View> candidates;  // nearest first; empty: no candidates
};

LoopSearchInput prepareLoopSearch(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int current,
                                  const LoopClosureOptions& options);
// How many query points `pose` puts on open floor one of the candidates saw through (view_free_space.h), well away
// from every old hit (`field`: the candidates' hits as solveLoopSearch renders them).
int seenThroughPoints(const LikelihoodField& field, const LoopSearchInput& input, const Pose2D& pose,
                      const LoopClosureOptions& options);

// scratch (optional) lends buffers from the previous search; the result does not depend on it.
LoopClosureResult solveLoopSearch(const LoopSearchInput& input, const LoopClosureOptions& options,
                                  LoopSearchScratch* scratch = nullptr);

// prepareLoopSearch and solveLoopSearch in one.
LoopClosureResult findLoopClosure(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int current,
                                  const LoopClosureOptions& options, LoopSearchScratch* scratch = nullptr);

}  // namespace slamr
