#include "app/slamr/moved_objects_trial.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "app/slamr/old_footprint.h"
#include "core/eval/trajectory_error.h"
#include "core/sim/next_day.h"
#include "core/sim/sim_recording.h"
#include "core/sim/world_generator.h"
#include "core/slam/estimator_factory.h"
#include "core/slam/estimator_runner.h"

namespace slamr::cli {

namespace {

// The robot is by an object's place while within this of its centre (its laser sees the place well), and has left
// it beyond the second distance (a margin, so a path along the edge is one visit).
constexpr double kNear_m = 2.5;
constexpr double kLeft_m = 3.0;

// One run as the estimator gets it: one or two sessions, the second's clock moved after the first's.
struct Run {
  std::vector<Measurement> measurements;  // session 1, then session 2
  std::size_t second_session_at = 0;      // index of session 2's first measurement; 0 for one session
  Pose2D second_start_map;                // where session 2 starts, in session 1's map frame
  std::vector<sim::TimedPose> truth;      // world frame, on the same clock
};

struct Mapped {
  std::vector<Landmark> landmarks;
  AbsoluteTrajectoryError ate;
  std::map<double, GridSnapshot> maps_at;  // the map at each asked time
};

void append(Run& run, const sim::SimRecording& rec, double shift_s) {
  for (Measurement m : rec.measurements) {
    std::visit([shift_s](auto& v) { v.time_s += shift_s; }, m);
    run.measurements.push_back(std::move(m));
  }
  for (sim::TimedPose p : rec.true_path) {
    p.time_s += shift_s;
    run.truth.push_back(p);
  }
}

Result<Run> recordRun(const sim::World& first, const sim::DriveScript& first_drive, const sim::World* second,
                      const sim::DriveScript& second_drive) {
  Run run;
  const sim::SimRecording a = sim::recordDrive(first, first_drive, sim::SimRunnerOptions{});
  if (!a.finished) return makeError(first.name + ": the drive did not finish");
  append(run, a, 0.0);
  if (!second) return run;
  const sim::SimRecording b = sim::recordDrive(*second, second_drive, sim::SimRunnerOptions{});
  if (!b.finished) return makeError(second->name + ": the second session's drive did not finish");
  run.second_session_at = run.measurements.size();
  run.second_start_map = first.start.inverse() * second->start;
  append(run, b, a.duration_s + 1.0);
  return run;
}

// The truth at each estimated pose's time (both on the run's clock), so a rejected scan shifts nothing.
AbsoluteTrajectoryError scoreTrajectory(const std::vector<std::pair<double, Pose2D>>& estimate,
                                        const std::vector<sim::TimedPose>& truth) {
  std::vector<Pose2D> e, t;
  for (const auto& [time_s, pose] : estimate) {
    const auto it = std::lower_bound(truth.begin(), truth.end(), time_s,
                                     [](const sim::TimedPose& p, double s) { return p.time_s < s; });
    if (it == truth.end() || std::abs(it->time_s - time_s) > 1e-6) continue;
    e.push_back(pose);
    t.push_back(it->pose);
  }
  return absoluteTrajectoryError(e, t);
}

Mapped mapRun(const Run& run, const std::set<double>& snapshot_times_s) {
  EstimatorRunner runner(createSlamEstimator(SlamOptions{}));
  Mapped out;
  auto next = snapshot_times_s.begin();
  runner.setScanObserver([&](const LaserScan& scan, const ScanUpdate&) {
    for (; next != snapshot_times_s.end() && *next <= scan.time_s; ++next)
      out.maps_at.emplace(*next, runner.estimator().mapSnapshot());
  });
  for (std::size_t i = 0; i < run.measurements.size(); ++i) {
    if (run.second_session_at > 0 && i == run.second_session_at) runner.continueAt(run.second_start_map);
    runner.push(run.measurements[i]);
  }
  runner.finish();
  for (; next != snapshot_times_s.end(); ++next) out.maps_at.emplace(*next, runner.estimator().mapSnapshot());
  out.landmarks = runner.estimator().landmarks();
  out.ate = scoreTrajectory(runner.trajectory(), run.truth);
  return out;
}

// When each pass by the place ends (the robot leaves it), after after_s; visits closer than half a lap apart
// are one pass (a drive that turns near the place). The run's end closes a pass still under way.
std::vector<double> passEnds_s(const std::vector<sim::TimedPose>& truth, sim::Vec2 place, double after_s,
                               double lap_s) {
  std::vector<double> ends;
  bool near = false;
  for (const sim::TimedPose& p : truth) {
    if (p.time_s <= after_s) continue;
    const double d = std::hypot(p.pose.x_m - place.x_m, p.pose.y_m - place.y_m);
    if (!near && d < kNear_m) near = true;
    if (!near || d <= kLeft_m) continue;
    near = false;
    if (!ends.empty() && p.time_s - ends.back() < 0.5 * lap_s) ends.back() = p.time_s;
    else ends.push_back(p.time_s);
  }
  if (near && !truth.empty()) ends.push_back(truth.back().time_s);
  return ends;
}

const Landmark* landmarkOf(const std::vector<Landmark>& all, const std::string& tag_id) {
  for (const Landmark& l : all)
    if (l.tag_id == tag_id) return &l;
  return nullptr;
}

const sim::ObjectMove* moveOf(const sim::NextDay& next, const std::string& object) {
  for (const sim::ObjectMove& m : next.moved)
    if (m.object == object) return &m;
  return nullptr;
}

double distance_m(sim::Vec2 a, sim::Vec2 b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

void scoreTags(const sim::World& day1, const sim::NextDay& next, const Mapped& moved, const Mapped& still,
               MovedObjectsScore& out) {
  for (const Landmark& l : still.landmarks) out.static_taken_as_moved += l.moves.empty() ? 0 : 1;
  for (const sim::WorldTag& tag : day1.tags) {
    if (const Landmark* st = landmarkOf(still.landmarks, tag.id)) {
      const Pose2D w = still.ate.alignment * Pose2D{st->x_m, st->y_m, 0.0};
      out.still_centre_error_max_m =
          std::max(out.still_centre_error_max_m, distance_m({w.x_m, w.y_m}, sim::findObject(day1, tag.object)->centre));
    }
    const Landmark* l = landmarkOf(moved.landmarks, tag.id);
    const sim::ObjectMove* move = moveOf(next, tag.object);
    if (!move) {
      if (!l) continue;
      ++out.static_tags_read;
      out.static_taken_as_moved += l->moves.empty() ? 0 : 1;
      continue;
    }
    MovedTagScore s;
    s.tag_id = tag.id;
    s.object = tag.object;
    s.carried_m = distance_m(move->centre, sim::findObject(day1, tag.object)->centre);
    if (l) {
      s.detected = l->moves.size() == 1;
      const Pose2D w = moved.ate.alignment * Pose2D{l->x_m, l->y_m, 0.0};
      s.centre_error_m = distance_m({w.x_m, w.y_m}, move->centre);
      // The history's "from": where the object stood before it was carried (issue 18's "moved 1.2 m from X,Y").
      if (!l->moves.empty()) {
        const Pose2D from = moved.ate.alignment * Pose2D{l->moves[0].from_x_m, l->moves[0].from_y_m, 0.0};
        s.from_error_m = distance_m({from.x_m, from.y_m}, sim::findObject(day1, tag.object)->centre);
      }
    }
    out.moved_tags.push_back(std::move(s));
  }
}

FootprintScore scoreFootprint(const sim::WorldObject& old_place, const sim::World& now, const Mapped& moved,
                              const std::vector<double>& ends_s) {
  FootprintScore s;
  s.object = old_place.name;
  for (double t : ends_s) {
    const OldFootprintCells c = oldFootprintCells(moved.maps_at.at(t), moved.ate.alignment, old_place, now);
    s.cells = c.cells;
    s.free_after_pass.push_back(c.free);
    s.obstacle_after_pass.push_back(c.obstacle);
    if (s.passes_to_clear < 0 && c.gone()) s.passes_to_clear = static_cast<int>(s.free_after_pass.size());
  }
  return s;
}

// The world as it stands after the moves: the next day's, or the first day's with the moves applied.
sim::World worldAfter(const sim::World& day1, const sim::NextDay& next, MoveWhen when) {
  if (when == MoveWhen::kBetweenSessions) return next.world;
  sim::World w = day1;
  for (const sim::ObjectMove& m : next.moved) sim::applyMove(w, m);
  return w;
}

}  // namespace

sim::DriveScript repeatedLaps(const sim::DriveScript& one, int count) {
  sim::DriveScript out = one;
  std::vector<sim::DriveStep> vias;
  for (const sim::DriveStep& s : one.steps)
    if (s.kind == sim::DriveStepKind::Via) vias.push_back(s);
  auto closing = std::find_if(out.steps.begin(), out.steps.end(),
                              [](const sim::DriveStep& s) { return s.kind == sim::DriveStepKind::Goto; });
  for (int k = 1; k < count; ++k)
    closing = out.steps.insert(closing, vias.begin(), vias.end()) + static_cast<std::ptrdiff_t>(vias.size());
  return out;
}

Result<MovedObjectsScore> runMovedObjects(const sim::World& day1, const sim::DriveScript& drive,
                                          const MovedObjectsOptions& options) {
  auto next = sim::makeNextDay(day1, drive, options.seed, sim::NextDayOptions{.moved = options.moved});
  if (!next) return std::unexpected(next.error());
  const sim::SimRecording one_lap = sim::recordDrive(day1, drive, sim::SimRunnerOptions{});
  if (!one_lap.finished) return makeError(day1.name + ": the drive did not finish");
  const bool between = options.when == MoveWhen::kBetweenSessions;
  const sim::DriveScript later = repeatedLaps(drive, options.passes);
  // The move happens at the end of the first lap: a second session starts a second after it.
  const double move_s = one_lap.duration_s + (between ? 0.5 : 0.0);
  auto moved_run = between ? recordRun(day1, drive, &next->world, later)
                           : recordRun(sim::withMovesDuringRun(day1, *next, one_lap.duration_s),
                                       repeatedLaps(drive, 1 + options.passes), nullptr, later);
  auto still_run = between ? recordRun(day1, drive, &day1, later)
                           : recordRun(day1, repeatedLaps(drive, 1 + options.passes), nullptr, later);
  if (!moved_run) return std::unexpected(moved_run.error());
  if (!still_run) return std::unexpected(still_run.error());

  std::map<std::string, std::vector<double>> ends_by_object;
  std::set<double> times;
  for (const sim::ObjectMove& m : next->moved) {
    const sim::WorldObject* old_place = sim::findObject(day1, m.object);
    if (!old_place) continue;
    auto ends = passEnds_s(moved_run->truth, old_place->centre, move_s, one_lap.duration_s);
    if (static_cast<int>(ends.size()) > options.passes) ends.resize(static_cast<std::size_t>(options.passes));
    times.insert(ends.begin(), ends.end());
    ends_by_object[m.object] = std::move(ends);
  }
  const Mapped moved = mapRun(*moved_run, times), still = mapRun(*still_run, {});

  MovedObjectsScore out;
  out.ate_moved_m = moved.ate.rms_m;
  out.ate_still_m = still.ate.rms_m;
  scoreTags(day1, *next, moved, still, out);
  const sim::World now = worldAfter(day1, *next, options.when);
  for (const auto& [object, ends] : ends_by_object)
    out.footprints.push_back(scoreFootprint(*sim::findObject(day1, object), now, moved, ends));
  return out;
}

Result<GeneratedMovedObjects> runMovedObjectsOnGenerated(std::uint64_t world_seed, const std::string& kind,
                                                         const MovedObjectsOptions& options) {
  const auto kind_value = sim::worldKindFromName(kind);
  if (!kind_value) return makeError("moved objects: unknown world kind '" + kind + "'");
  auto world = sim::generateWorld(world_seed, *kind_value);
  if (!world) return std::unexpected(world.error());
  auto score = runMovedObjects(world->world, world->drive, options);
  if (!score) return makeError(world->name + ": " + score.error().message);
  return GeneratedMovedObjects{world->name, std::move(*score)};
}

}  // namespace slamr::cli
