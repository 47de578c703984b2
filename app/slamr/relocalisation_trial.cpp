#include "app/slamr/relocalisation_trial.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "app/slamr/relocalisation_drive.h"
#include "core/sim/sim_recording.h"
#include "core/sim/world_geometry.h"
#include "core/slam/estimator_factory.h"
#include "core/slam/estimator_runner.h"
#include "core/slam/free_space_contradiction.h"

namespace slamr::cli {

namespace {

bool seenFreeAt(const GridSnapshot& map, const Pose2D& pose_map) {
  const int col = static_cast<int>(std::floor((pose_map.x_m - map.origin_x_m) / map.resolution_m));
  const int row = static_cast<int>(std::floor((pose_map.y_m - map.origin_y_m) / map.resolution_m));
  return seenFree(map, col, row);
}

bool enclosed(const sim::WorldGeometry& geometry, const Pose2D& p) {
  for (int k = 0; k < 8; ++k) {
    if (!geometry.castRay({p.x_m, p.y_m}, k * 0.7853981633974483, 50.0).hit) return false;
  }
  return true;
}

}  // namespace

Result<SavedRoom> mapRoomOnce(const sim::World& world, const sim::DriveScript& drive, const SlamOptions& options) {
  const sim::SimRecording rec = sim::recordDrive(world, drive, sim::SimRunnerOptions{});
  if (!rec.finished) return makeError(world.name + ": the mapping drive did not finish");
  EstimatorRunner runner(createSlamEstimator(options));
  for (const Measurement& m : rec.measurements) runner.push(m);
  runner.finish();
  SavedRoom room{world, runner.estimator().mapSnapshot(), runner.estimator().landmarks(), options, {}, {}};
  // Pair each estimated scan pose with the true pose of the scan at the same time.
  std::size_t t = 0;
  for (const auto& [time_s, pose] : runner.estimator().trajectory()) {
    while (t < rec.true_path.size() && rec.true_path[t].time_s < time_s - 1e-6) ++t;
    if (t == rec.true_path.size()) break;
    if (std::abs(rec.true_path[t].time_s - time_s) > 1e-6) continue;
    room.path_world.push_back(rec.true_path[t].pose);
    room.path_map.push_back(pose);
  }
  return room;
}

Pose2D placeInSavedMap(const SavedRoom& room, const Pose2D& start_world) {
  if (room.path_world.empty()) return room.world.start.inverse() * start_world;
  std::size_t nearest = 0;
  double best = 1e300;
  for (std::size_t k = 0; k < room.path_world.size(); ++k) {
    const double d = std::hypot(room.path_world[k].x_m - start_world.x_m, room.path_world[k].y_m - start_world.y_m);
    if (d < best) best = d, nearest = k;
  }
  return room.path_map[nearest] * (room.path_world[nearest].inverse() * start_world);
}

std::vector<Pose2D> randomMappedStarts(const SavedRoom& room, int count, std::uint64_t seed) {
  const sim::WorldGeometry geometry(room.world);
  double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
  for (const sim::Wall& w : room.world.walls) {
    for (const sim::Vec2& v : {w.a, w.b}) {
      lo_x = std::min(lo_x, v.x_m), hi_x = std::max(hi_x, v.x_m);
      lo_y = std::min(lo_y, v.y_m), hi_y = std::max(hi_y, v.y_m);
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(lo_x, hi_x), y(lo_y, hi_y), heading(-3.14159, 3.14159);
  std::vector<Pose2D> out;
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 100000; ++tries) {
    const Pose2D p{x(rng), y(rng), heading(rng)};
    if (geometry.clearance_m({p.x_m, p.y_m}) < 0.45 || !enclosed(geometry, p)) continue;
    if (!seenFreeAt(room.map, room.world.start.inverse() * p)) continue;
    out.push_back(p);
  }
  return out;
}

TrialOutcome relocaliseFrom(const SavedRoom& room, const Pose2D& start_world, std::uint64_t seed,
                            const RelocaliserOptions& options) {
  const ExploringDriveOptions drive;
  return relocaliseAlong(room, start_world, exploringDrive(sim::WorldGeometry(room.world), start_world, drive),
                         drive.duration_s, seed, options);
}

TrialOutcome relocaliseAlong(const SavedRoom& room, const Pose2D& start_world, const sim::DriveScript& drive,
                             double drive_s, std::uint64_t seed, const RelocaliserOptions& options) {
  sim::World placed = room.world;
  placed.start = start_world;
  sim::SimRunnerOptions sim_options;
  sim_options.seed = seed;
  const sim::SimRecording rec = sim::recordDrive(placed, drive, sim_options, drive_s + 1.0);
  Relocaliser relocaliser(room.map, room.tags, room.options, options);
  for (const Measurement& m : rec.measurements) {
    relocaliser.push(m);
    if (relocaliser.decided()) break;
  }
  relocaliser.finish();
  TrialOutcome out;
  out.result = relocaliser.result();
  out.truth_map = placeInSavedMap(room, start_world);
  out.rigid_map = room.world.start.inverse() * start_world;
  const Pose2D& found = out.result.start_map;
  out.rigid_error_m = std::hypot(found.x_m - out.rigid_map.x_m, found.y_m - out.rigid_map.y_m);
  out.error_m = std::hypot(found.x_m - out.truth_map.x_m, found.y_m - out.truth_map.y_m);
  out.error_rad = std::abs(normalizeAngle(found.heading_rad - out.truth_map.heading_rad));
  return out;
}

}  // namespace slamr::cli
