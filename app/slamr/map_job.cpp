#include "app/slamr/map_job.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <system_error>

#include "core/io/map_export.h"
#include "app/slamr/estimator_feed.h"
#include "core/slam/estimator_runner.h"
#include "core/types/slam_estimator.h"
#include "core/slam/slam_r_estimator.h"

namespace slamr::cli {

namespace {

// Raw odometry needs no estimator: each scan's own odometry pose is the trajectory.
bool feedOdometryOnly(const Measurement& m, std::vector<TimedPose>& trajectory) {
  const auto* scan = std::get_if<LaserScan>(&m);
  if (scan) trajectory.push_back({scan->time_s, scan->odometry_pose});
  return scan != nullptr;
}

}  // namespace

Result<MapJobResult> runMapJob(const std::string& log_path, const MapJobOptions& options, const LogSink& log,
                               const MapJobProgress& progress) {
  auto reader = CarmenReader::open(log_path, options.read, log);
  if (!reader) return std::unexpected(reader.error());
  const auto start = std::chrono::steady_clock::now();
  EstimatorRunner runner(createSlamEstimator(options.slam));
  runner.estimator().setLogSink(log);  // NaN, odometry jumps, time going back: warned, counted, never in the map
  MapJobResult result;
  std::size_t scans = 0;
  while (auto m = reader->next()) {
    if (options.odometry_only) {
      if (!feedOdometryOnly(*m, result.trajectory)) continue;
    } else {
      const std::size_t before = runner.onlinePoses().size();
      runner.push(*m);
      if (runner.onlinePoses().size() == before) continue;
    }
    if (++scans % 64 == 0 && progress && !progress(reader->progressFraction(), scans)) return makeError("cancelled");
  }
  if (!options.odometry_only) {
    runner.finish();
    result.trajectory = timedPoses(runner.trajectory());
  }
  if (result.trajectory.empty()) return makeError(log_path + ": no laser scans in the log");
  const SlamEstimator& estimator = runner.estimator();
  result.map = estimator.mapSnapshot();
  result.landmarks = estimator.landmarks();
  if (const auto* slam_r = dynamic_cast<const SlamREstimator*>(&estimator); slam_r && !options.odometry_only) {
    result.closures = reportLoopClosures(slam_r->poseGraph(), slam_r->keyframes());
    result.keyframes = slam_r->backEndStats().keyframes;
    result.keyframes_pruned = slam_r->backEndStats().keyframes_pruned;
    result.scans_pruned = slam_r->backEndStats().scans_pruned;
  }
  result.read_stats = reader->stats();
  result.data_duration_s = std::max(0.0, result.trajectory.back().time_s - result.trajectory.front().time_s);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

Result<void> writeMapOutputs(const std::string& dir, const MapJobResult& result, const TagNames& names,
                             const std::string& title) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeError("cannot create " + dir + ": " + ec.message());
  const FileSinkFactory sinks = diskSinkFactory();
  const std::filesystem::path base(dir);
  if (auto r = exportMapPgmYaml(result.map, (base / "map.pgm").string(), sinks); !r) return r;
  if (auto r = exportTrajectory(result.trajectory, (base / "trajectory.txt").string(), sinks); !r) return r;
  // The same poses for evo and the other tools that read the TUM format.
  if (auto r = exportTrajectory(result.trajectory, (base / "trajectory.tum").string(), sinks, TrajectoryFormat::Tum); !r)
    return r;
  if (!result.landmarks.empty() || !names.empty())
    return writeTagOutputs(dir, result.map, result.trajectory, tagTable(result.landmarks, names), title);
  if (!result.trajectory.empty()) return writeMapPictures(dir, result.map, result.trajectory, {}, title);
  // Nothing to draw on it: the plain grey map (the PGM's pixels).
  return exportMapPng(result.map, (base / "map.png").string(), sinks);
}

}  // namespace slamr::cli
