#pragma once
// What every simulated run writes first, `slamr live` and `slamr navigate` alike: the output folder, the estimated
// trajectory, the simulator's ground truth beside it, and the map as PGM + YAML. Each job then adds its own files.
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/io/file_sink.h"
#include "core/io/trajectory_io.h"
#include "core/types/grid_snapshot.h"

namespace slamr::cli {

Result<void> writeRunOutputs(const std::string& dir, const std::vector<TimedPose>& trajectory,
                             const std::vector<TimedPose>& ground_truth, const GridSnapshot& map,
                             const FileSinkFactory& sinks);

}  // namespace slamr::cli
