#pragma once
// The one way measurements reach the estimator, whoever delivers them: `slamr map` and `slamr closure` reading a
// file, the workstation's worker fed by the live devices (and `slamr live`), the session rebuild replaying what
// was stored. Everything is decided on the data's own time (measurement_pairing.h), so the same measurements give
// the same trajectory and map whichever way and in whatever interleaving they arrive. No Qt, no clocks, no threads.
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "core/slam/measurement_pairing.h"
#include "core/types/slam_estimator.h"

namespace slamr {

using EstimatorRunnerOptions = MeasurementPairingOptions;

class EstimatorRunner {
 public:
  // Called for every scan the estimator took, in processing order, with the scan as the estimator saw it.
  using ScanObserver = std::function<void(const LaserScan& scan, const ScanUpdate& update)>;

  explicit EstimatorRunner(std::unique_ptr<SlamEstimator> estimator, const EstimatorRunnerOptions& options = {});

  void setScanObserver(ScanObserver observer) { m_observer = std::move(observer); }
  void push(const Measurement& measurement) { m_pairing.push(measurement); }  // arrival order
  void finish() { m_pairing.finish(); }  // end of the data: whatever still waits is processed, in order
  // A new run (its own clock and odometry frame) continues the map from map_pose: what waits is processed, the
  // estimator re-anchors there, and the pairing starts afresh so the two runs' odometry is never interpolated.
  bool continueAt(const Pose2D& map_pose);

  SlamEstimator& estimator() { return *m_estimator; }
  const SlamEstimator& estimator() const { return *m_estimator; }
  // The corrected pose of every processed scan, (time_s, pose): the back end's, or the poses scan by scan
  // for an estimator that keeps no history.
  std::vector<std::pair<double, Pose2D>> trajectory() const;
  // The pose of every processed scan as reported when it was processed (before later corrections).
  const std::vector<std::pair<double, Pose2D>>& onlinePoses() const { return m_online; }
  MeasurementPairingStats stats() const { return m_pairing.stats(); }

 private:
  void process(const Measurement& measurement);

  std::unique_ptr<SlamEstimator> m_estimator;
  ScanObserver m_observer;
  std::vector<std::pair<double, Pose2D>> m_online;
  EstimatorRunnerOptions m_options;
  MeasurementPairing m_pairing;  // last: its sink calls process()
};

}  // namespace slamr
