#pragma once
// The front end (as Cartographer's LocalTrajectoryBuilder2D): predicts each scan's pose from odometry, matches the
// scan against the local tinySLAM grid by random-mutation search, and writes it into the grid. It knows nothing
// of keyframes or loops; the back end corrects it through applyCorrection.
#include <optional>
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/graph_correction.h"
#include "core/slam/input_guard.h"
#include "core/slam/map_layout.h"
#include "core/slam/map_update.h"
#include "core/slam/occupancy_grid.h"
#include "core/slam/scan_matcher.h"
#include "core/slam/scan_points.h"
#include "core/types/measurements.h"
#include "core/types/front_end_options.h"

namespace slamr {

// One scan placed by the front end.
struct LocalScan {
  ScanPoints points;  // the scan's rays and hits in the robot frame (what is integrated and keyframed)
  bool matched = false;
  double match_score = 0.0;
};

class LocalTrajectoryBuilder {
 public:
  explicit LocalTrajectoryBuilder(const FrontEndOptions& options);

  // Predicts, matches and moves the pose to the scan; odometry is the scan's own or the newest reading. Bad
  // odometry steps and empty scans are noted in guard.
  LocalScan placeScan(const LaserScan& scan, const std::optional<Pose2D>& odometry, InputGuard& guard);
  // Writes the placed scan into the grid when the robot moved enough since the last one; true when it did.
  bool integrate(const ScanPoints& points);

  // The back end moved the newest keyframe (and maybe redrew the maps): the pose follows it.
  void applyCorrection(GraphCorrection correction);
  void setPose(const Pose2D& pose) { m_pose = pose; }
  // A new run in the same map (relocalised at pose): odometry re-anchors at its next reading, and the last run's
  // motion is neither predicted from nor counted as travel.
  void restartAt(const Pose2D& pose);

  const Pose2D& pose() const { return m_pose; }
  double travel_m() const { return m_travel_m; }
  bool shortRangeSensor() const { return m_short_range_sensor; }
  const OccupancyGrid& grid() const { return m_grid; }
  MapLayout layout() const;

 private:
  void startMaps(const LaserScan& scan, const std::optional<Pose2D>& odometry);
  // p(S_t | S_t-1, U_t): the odometry increment since the last scan applied to the last pose.
  Pose2D predict(const Pose2D& odometry_now, double time_s, InputGuard& guard) const;
  void useShortRangeMap();
  bool useCoarseMatch() const;
  double weakRatio() const;
  bool movedEnoughToIntegrate(const Pose2D& pose) const;
  void matchInto(LocalScan& placed, const ScanPoints& match_points, const Pose2D& predicted);
  MatchResult matchFrom(const std::vector<Point2f>& hits, const Pose2D& start);
  MatchResult matchScan(const std::vector<Point2f>& hits, const Pose2D& predicted);
  void advance(const ScanPoints& points);

  FrontEndOptions m_options;
  OccupancyGrid m_grid;
  std::optional<OccupancyGrid> m_coarse_grid;  // the search map of coarse-to-fine matching (none when off)
  ScanMatcher m_matcher;
  MapUpdateOptions m_map_update;
  double m_resolution_m;              // the map's cell size (finer for a short-range laser, see useShortRangeMap)
  bool m_short_range_sensor = false;  // decided at the first scan (useShortRangeMap); every range-dependent
                                      // choice reads it: map, search map, weak ratio, second start, smoothing
  ScanPointOptions m_point_options;
  ScanPointOptions m_match_point_options;
  Pose2D m_grid_centre;  // where the grid was first centred (the first pose); rebuilds start there too

  Pose2D m_pose;
  std::optional<Pose2D> m_last_scan_odometry;  // odometry at the previous scan
  std::optional<Pose2D> m_last_integrated_pose;
  std::optional<Pose2D> m_scan_odometry;             // odometry of the scan being placed
  std::optional<Pose2D> m_last_integrated_odometry;  // and of the last integrated one (movedEnoughToIntegrate)
  std::optional<Pose2D> m_previous_pose;  // pose at the previous scan, for the travelled path
  std::optional<Pose2D> m_last_step;      // motion between the last two scans (the second search start)
  double m_travel_m = 0.0;
  int m_scans_integrated = 0;
};

}  // namespace slamr
