#pragma once
// The SLAM-R estimator behind the interface of core/types/slam_estimator.h, built from its options.
#include <memory>

#include "core/types/slam_estimator.h"

namespace slamr {

std::unique_ptr<SlamEstimator> createSlamEstimator(const SlamOptions& options);

}  // namespace slamr
