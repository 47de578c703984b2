#pragma once
// What the estimator's input guard refused or repaired, by kind (core/slam/input_guard.h counts them): part of the
// estimator's interface, so every layer that shows it can read it without the estimator.
#include <cstdint>

namespace slamr {

struct BadInputStats {
  std::uint64_t non_finite_scans = 0;     // time, geometry or odometry not finite: the scan is dropped
  std::uint64_t non_finite_ranges = 0;    // scans with NaN/inf readings: those beams carry no information
  std::uint64_t empty_scans = 0;          // no usable beam: pose from odometry only, map untouched
  std::uint64_t non_finite_odometry = 0;  // odometry readings dropped
  std::uint64_t odometry_jumps = 0;       // steps no robot makes between scans: a discontinuity, re-anchored
  std::uint64_t time_backwards = 0;       // scans older than the previous scan

  std::uint64_t total() const {
    return non_finite_scans + non_finite_ranges + empty_scans + non_finite_odometry + odometry_jumps + time_backwards;
  }
  bool operator==(const BadInputStats&) const = default;
};

}  // namespace slamr
