#pragma once
// Exhaustive-but-pruned correlative search of a scan over a likelihood field (multi-resolution branch and bound,
// after Hess et al. 2016): finds the best discretised pose in a window around an initial guess, and measures how
// ambiguous it is (the best score clearly away from the winner).
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/likelihood_field.h"
#include "core/slam/scan_points.h"

namespace slamr {

struct BranchAndBoundOptions {
  double window_xy_m = 1.0;          // search ±this around the guess in x and y
  double window_heading_rad = 0.35;  // and ±this in heading
  double min_score = 0.5;            // mean field value a match needs at all
  double exclusion_xy_m = 0.3;       // a rival must lie farther than this from the winner...
  double exclusion_heading_rad = 0.06;  // ...or turned more than this
};

struct ScoredPose {
  Pose2D pose;
  double score = 0.0;  // mean field value, in [0, 1]
};

struct BranchAndBoundResult {
  bool found = false;
  Pose2D pose;
  double score = 0.0;        // mean field value, in [0, 1]
  double rival_score = 0.0;  // best score away from the winner (0 when none reaches the ambiguity threshold)
  // The distinct rivals found, best first (rivals[0] scores rival_score): each lies apart from the winner and
  // from every rival before it.
  std::vector<ScoredPose> rivals;
};

class BranchAndBoundMatcher {
 public:
  // Precomputes the max-pyramid of the field; the field must outlive the matcher. pyramid_storage, when given,
  // holds the levels (its buffers are reused from an earlier search, see loop_search_scratch.h) and must outlive
  // the matcher too; otherwise the matcher keeps its own.
  BranchAndBoundMatcher(const LikelihoodField& field, const BranchAndBoundOptions& options,
                        std::vector<std::vector<float>>* pyramid_storage = nullptr);

  // rival_ratio: a second search looks for rivals scoring at least rival_ratio × best (0 = skip that search).
  // max_rivals > 1 goes on looking, each time apart from every place found so far, for rivals scoring at least
  // more_rivals_ratio × best (a symmetric room has three at once), until none is left or max_rivals are found.
  BranchAndBoundResult match(const std::vector<Point2f>& hits_robot, const Pose2D& guess, double rival_ratio,
                             int max_rivals = 1, double more_rivals_ratio = 0.0) const;

 private:
  struct Candidate {
    int rotation;
    int dx;
    int dy;
    float score;
  };
  struct Exclusion {
    int rotation = 0, dx = 0, dy = 0, rotation_cells = 0, xy_cells = 0;
  };
  static constexpr int kMaxExclusions = 8;
  struct Exclusions {
    int count = 0;
    Exclusion items[kMaxExclusions];
    // Rotations per full turn when the window wraps round (a whole-map search): the first and last rotations are
    // then neighbours. 0 when it does not.
    double wrap_rotations = 0.0;
    bool excludes(int rotation, int dx, int dy) const;
  };
  struct RotatedPoints {
    std::vector<int> cells;   // flat (col, row) pairs in padded cells
    std::vector<int> linear;  // row · padded width + col of each pair
    bool inside = true;       // every point lies on the field, so no shift in the window leaves the padding
  };
  using CellPoints = std::vector<RotatedPoints>;  // per rotation

  void buildLevel(int level);
  float levelScore(int level, const RotatedPoints& points, int dx, int dy) const;
  void search(const CellPoints& points, Candidate candidate, int level, const Exclusions& exclusions,
              Candidate& best) const;
  Candidate run(const CellPoints& points, float min_total, const Exclusions& exclusions) const;

  const LikelihoodField& m_field;
  BranchAndBoundOptions m_options;
  int m_levels = 1;
  int m_pad = 0;           // cells of zero padding around the field at every level
  int m_padded_width = 0;
  int m_padded_height = 0;
  int m_window_cells = 0;
  std::vector<std::vector<float>> m_own_pyramid;
  std::vector<std::vector<float>>& m_pyramid;  // level h: max over the 2^h × 2^h block starting at each cell
};

}  // namespace slamr
