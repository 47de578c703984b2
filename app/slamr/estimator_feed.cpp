#include "app/slamr/estimator_feed.h"

namespace slamr::cli {

bool feedEstimator(SlamEstimator& estimator, const Measurement& m, std::vector<TimedPose>& trajectory) {
  if (const auto* scan = std::get_if<LaserScan>(&m)) {
    const ScanUpdate update = estimator.addScan(*scan);
    if (update.rejected) return false;  // not in the estimator's trajectory either
    trajectory.push_back({update.time_s, update.pose});
    return true;
  }
  if (const auto* odo = std::get_if<OdometryReading>(&m)) estimator.addOdometry(*odo);
  if (const auto* tag = std::get_if<TagRead>(&m)) estimator.addTagRead(*tag);
  return false;
}

void adoptCorrectedTrajectory(const SlamEstimator& estimator, std::vector<TimedPose>& trajectory) {
  const auto corrected = estimator.trajectory();
  if (corrected.size() != trajectory.size()) return;
  for (std::size_t i = 0; i < corrected.size(); ++i) trajectory[i].pose = corrected[i].second;
}

}  // namespace slamr::cli
