#include "app/slamr/continue_job.h"

#include <algorithm>
#include <chrono>

#include "app/slamr/estimator_feed.h"
#include "core/io/session/session_reader.h"
#include "core/slam/estimator_factory.h"
#include "core/slam/estimator_runner.h"
#include "core/slam/slam_r_estimator.h"

namespace slamr::cli {

namespace {

double lastTime_s(const std::vector<Measurement>& measurements) {
  double last = -1e300;
  for (const Measurement& m : measurements) last = std::max(last, measurementTime_s(m));
  return last;
}

double firstTime_s(const std::vector<Measurement>& measurements) {
  double first = 1e300;
  for (const Measurement& m : measurements) first = std::min(first, measurementTime_s(m));
  return first;
}

Measurement shifted(Measurement m, double shift_s) {
  std::visit([shift_s](auto& v) { v.time_s += shift_s; }, m);
  return m;
}

// The log's clock usually starts again near zero: its times are moved to follow the session's, a second after
// its last measurement, so the continued trajectory runs forward in time.
double timeShift_s(const std::vector<Measurement>& session, const std::vector<Measurement>& log) {
  const double session_end = lastTime_s(session), log_start = firstTime_s(log);
  return log_start > session_end ? 0.0 : session_end + 1.0 - log_start;
}

void collect(const EstimatorRunner& runner, MapJobResult& out) {
  out.trajectory = timedPoses(runner.trajectory());
  const SlamEstimator& estimator = runner.estimator();
  out.map = estimator.mapSnapshot();
  out.landmarks = estimator.landmarks();
  if (const auto* slam_r = dynamic_cast<const SlamREstimator*>(&estimator)) {
    out.closures = reportLoopClosures(slam_r->poseGraph(), slam_r->keyframes());
    out.keyframes = slam_r->backEndStats().keyframes;
    out.keyframes_pruned = slam_r->backEndStats().keyframes_pruned;
    out.scans_pruned = slam_r->backEndStats().scans_pruned;
  }
  if (!out.trajectory.empty())
    out.data_duration_s = std::max(0.0, out.trajectory.back().time_s - out.trajectory.front().time_s);
}

Relocalisation relocalise(const EstimatorRunner& saved, const SessionData& session, const std::vector<Measurement>& log,
                          const RelocaliserOptions& options) {
  Relocaliser relocaliser(saved.estimator().mapSnapshot(), saved.estimator().landmarks(), session.options, options);
  for (const Measurement& m : log) {
    relocaliser.push(m);
    if (relocaliser.decided()) break;
  }
  relocaliser.finish();
  return relocaliser.result();
}

}  // namespace

Result<ContinueJobResult> runContinueJob(const std::string& session_path, const std::string& log_path,
                                         const CarmenReadOptions& read, const LogSink& log,
                                         const RelocaliserOptions& relocaliser) {
  auto session = SessionReader::open(session_path, log);
  if (!session) return std::unexpected(session.error());
  if (session->measurements.empty()) return makeError(session_path + ": the session holds no measurements to continue");
  auto carmen = readCarmenLog(log_path, read, log);
  if (!carmen) return std::unexpected(carmen.error());
  const auto start = std::chrono::steady_clock::now();
  EstimatorRunner runner(createSlamEstimator(session->options));
  runner.estimator().setLogSink(log);
  for (const Measurement& m : session->measurements) runner.push(m);
  runner.finish();

  ContinueJobResult out;
  out.relocalisation = relocalise(runner, *session, carmen->measurements, relocaliser);
  if (out.relocalisation.state != RelocaliserState::kLocalised) return out;
  if (!runner.continueAt(out.relocalisation.start_map))
    return makeError(session_path + ": the session's estimator cannot continue a map");
  out.log_time_shift_s = timeShift_s(session->measurements, carmen->measurements);
  for (const Measurement& m : carmen->measurements) runner.push(shifted(m, out.log_time_shift_s));
  runner.finish();
  MapJobResult& map = out.map.emplace();
  collect(runner, map);
  map.read_stats = carmen->stats;
  map.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace slamr::cli
