#pragma once
// Where a continued run was found in the session's map (issue 18): a run started anywhere in an opened session
// is relocalised before it maps on, and the session keeps that decision so the run can be placed again when the
// session is reopened. Stored in table `relocalisations` from format version 3 (docs/session_format.md).
#include <cstdint>
#include <optional>

#include "core/common/pose2d.h"

namespace slamr {

struct RelocalisationRecord {
  // The run's measurements begin at or after this row of `measurements` (0-based: how many the session held
  // when the robot started, or when the operator chose Retry).
  std::uint64_t first_measurement = 0;
  double start_time_s = 0.0;  // data time of the run's first scan: the anchor at or after first_measurement
  Pose2D start_map;           // where that scan was taken, in the session's map frame
  double score = 0.0;         // the accepted search's score (core/slam/global_localizer.h)
  // (v4) The row where the run itself began. After a Retry it is before first_measurement: the rows between were
  // recorded but never mapped (the run was not localised), and a rebuild skips them. Unknown in a v3 file.
  std::optional<std::uint64_t> run_first_measurement;

  std::uint64_t runStart() const { return run_first_measurement.value_or(first_measurement); }
};

}  // namespace slamr
