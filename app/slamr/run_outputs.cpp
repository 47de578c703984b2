#include "app/slamr/run_outputs.h"

#include <filesystem>

#include "core/io/map_export.h"

namespace slamr::cli {

Result<void> writeRunOutputs(const std::string& dir, const std::vector<TimedPose>& trajectory,
                             const std::vector<TimedPose>& ground_truth, const GridSnapshot& map,
                             const FileSinkFactory& sinks) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeError("cannot create " + dir + ": " + ec.message());
  const std::filesystem::path base(dir);
  if (auto w = exportTrajectory(trajectory, (base / "trajectory.txt").string(), sinks); !w) return w;
  if (auto w = exportTrajectory(ground_truth, (base / "ground_truth.txt").string(), sinks); !w) return w;
  return exportMapPgmYaml(map, (base / "map.pgm").string(), sinks);
}

}  // namespace slamr::cli
