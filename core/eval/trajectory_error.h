#pragma once
// Absolute trajectory error against ground truth (the simulator's true path), after the rigid SE(2) alignment
// that best maps the estimate onto the truth: the estimate's frame is arbitrary, its shape is what is scored.
#include <cstddef>
#include <vector>

#include "core/common/pose2d.h"

namespace slamr {

struct AbsoluteTrajectoryError {
  std::size_t poses = 0;
  double mean_m = 0.0;
  double rms_m = 0.0;
  double max_m = 0.0;
  // Headings, after the same alignment: a loop can close in position and still be turned (the paper's cycle
  // closure cannot see this; the operator's map can).
  double heading_rms_rad = 0.0;
  double heading_max_rad = 0.0;
  double final_error_m = 0.0;        // the last pose
  double final_heading_error_rad = 0.0;
  Pose2D alignment;  // truth ≈ alignment ⊕ estimate
};

// Least-squares rotation and translation (Umeyama without scale) over positions paired by index.
Pose2D alignSe2(const std::vector<Pose2D>& estimate, const std::vector<Pose2D>& truth);

// Pairs by index; uses the shorter length.
AbsoluteTrajectoryError absoluteTrajectoryError(const std::vector<Pose2D>& estimate, const std::vector<Pose2D>& truth);

}  // namespace slamr
