#pragma once
// Scan-to-map matching: tinySLAM's random-mutation hill climbing around the odometry prediction, followed by a
// Gauss-Newton refinement on the bilinearly interpolated map (the smoother likelihood; see docs/algorithm.md).
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/occupancy_grid.h"
#include "core/slam/scan_points.h"

namespace slamr {

struct ScanMatchOptions {
  double sigma_xy_m = 0.10;         // first mutation step, translation
  double sigma_heading_rad = 0.15;  // first mutation step, rotation
  int max_failures = 200;           // consecutive failed mutations before the search stops
  int halve_after = 20;             // consecutive failures before the steps are halved
  int max_halvings = 1000;          // stop once the steps were halved this often
  int refine_iterations = 8;        // Gauss-Newton iterations after the random search (0 = off)
  bool refine_first = false;        // also descend from the prediction first, so the mutations start in the basin
};

struct MatchResult {
  Pose2D pose;
  double distance = 0.0;  // tinySLAM distance: mean map value under the hits (0 = on walls, 65535 = free)
  int evaluations = 0;
};

// Mean map value under the hits placed at robot_pose. Lower is better.
double scanDistance(const OccupancyGrid& grid, const std::vector<Point2f>& hits_robot, const Pose2D& robot_pose);

// The same when it is below `bound` (bit for bit); otherwise some value >= bound, found without summing every
// hit. The search only asks "is this candidate better than the best so far?", and most candidates are not.
double scanDistanceBelow(const OccupancyGrid& grid, const std::vector<Point2f>& hits_robot, const Pose2D& robot_pose,
                         double bound);

// The mean Gauss-Newton curvature J·Jᵀ per hit of the scan distance at robot_pose (x, y in 1/m², heading in
// 1/rad²; the residual is the map value over kFree). A direction with little curvature is one the scan does not
// pin down: a corridor's axis.
Eigen::Matrix3d scanCurvature(const OccupancyGrid& grid, const std::vector<Point2f>& hits_robot,
                              const Pose2D& robot_pose);

// A scan in a featureless corridor pins the robot across the corridor but hardly along it: there the match's
// cost is nearly flat, so any small bias in it moves the pose by a lot (office_loop's corridors came out about
// 5 % short while the odometry was within 0.3 m). This keeps the prediction's position along every translation
// direction whose curvature (an eigenvalue of scanCurvature at the match) is below weak_ratio times the strongest,
// and the match's along the others; the heading is the match's. weak_ratio <= 0 returns the match as it is.
Pose2D keepPredictionAlongWeakDirections(const Pose2D& predicted, const Pose2D& matched,
                                         const Eigen::Matrix3d& curvature, double weak_ratio);

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatchOptions& options, std::uint64_t seed);

  MatchResult match(const OccupancyGrid& grid, const std::vector<Point2f>& hits_robot, const Pose2D& prediction);
  // The search on `coarse` (its wide basin keeps a fast robot on track), the polish on `fine` (its sharper walls).
  MatchResult matchCoarseToFine(const OccupancyGrid& coarse, const OccupancyGrid& fine,
                                const std::vector<Point2f>& hits_robot, const Pose2D& prediction);

 private:
  MatchResult randomSearch(const OccupancyGrid& grid, const std::vector<Point2f>& hits, const Pose2D& start);
  MatchResult refine(const OccupancyGrid& grid, const std::vector<Point2f>& hits, const MatchResult& start) const;

  ScanMatchOptions m_options;
  std::mt19937_64 m_rng;
};

}  // namespace slamr
