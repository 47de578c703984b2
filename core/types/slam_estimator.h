#pragma once
// The SLAM-R estimator behind a small interface (state = pose S, landmarks R, map M; the paper's eq. 1-3).
// Feed measurements in time order; read the state back. No Qt, no I/O, deterministic for a fixed seed.
#include <memory>
#include <utility>
#include <vector>

#include "core/common/log_sink.h"
#include "core/types/grid_snapshot.h"
#include "core/types/bad_input_stats.h"
#include "core/types/landmark.h"
#include "core/types/measurements.h"
#include "core/types/slam_options.h"

namespace slamr {

// What one scan did to the state.
struct ScanUpdate {
  double time_s = 0.0;
  Pose2D pose;               // corrected robot pose at the scan
  bool integrated = false;   // the scan was written into the map (enough motion since the last one)
  bool matched = false;      // the pose came from scan matching, not odometry alone
  double match_score = 0.0;  // mean map value under the hits, lower is better (tinySLAM's distance)
  bool rejected = false;     // unusable (non-finite values): nothing changed, no pose to record
};

class SlamEstimator {
 public:
  virtual ~SlamEstimator() = default;

  virtual void addOdometry(const OdometryReading& odometry) = 0;
  virtual ScanUpdate addScan(const LaserScan& scan) = 0;
  virtual void addTagRead(const TagRead& read) = 0;
  // A new run continues this map from map_pose (where relocalisation found its first scan, relocaliser.h): the
  // next odometry reading starts a new odometry frame instead of being a jump from the old run's last one.
  // False when the estimator cannot continue a map (it then keeps its pose).
  virtual bool continueAt(const Pose2D& /*map_pose*/) { return false; }

  virtual Pose2D pose() const = 0;
  virtual GridSnapshot mapSnapshot() const = 0;
  virtual std::vector<Landmark> landmarks() const = 0;
  virtual const SlamOptions& options() const = 0;
  // The corrected pose of every scan so far, (time_s, pose) in order; a back end may revise earlier poses.
  // Empty when the estimator keeps no history (callers then use each ScanUpdate's pose).
  virtual std::vector<std::pair<double, Pose2D>> trajectory() const { return {}; }
  // Bad input (NaN, empty scans, odometry jumps, time running backwards): where the warnings go, and how
  // many of each were seen. Estimators without input checks ignore the sink and report none.
  virtual void setLogSink(LogSink /*sink*/) {}
  virtual BadInputStats badInputs() const { return {}; }
};

}  // namespace slamr
