#include "app/slamr/estimator_feed.h"

namespace slamr::cli {

std::vector<TimedPose> timedPoses(const std::vector<std::pair<double, Pose2D>>& poses) {
  std::vector<TimedPose> out;
  out.reserve(poses.size());
  for (const auto& [time_s, pose] : poses) out.push_back({time_s, pose});
  return out;
}

}  // namespace slamr::cli
