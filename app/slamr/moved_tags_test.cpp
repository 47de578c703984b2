// Issue 18, end to end in the simulator: a generated room driven twice round, once with every object in place and
// once with tagged objects carried 0.5-2 m between the laps. Static tags read again stay loop closures; each moved
// tag is relocated to its object's new centre and the path is not bent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/slamr/moved_objects_trial.h"
#include "core/eval/trajectory_error.h"
#include "core/sim/next_day.h"
#include "core/sim/sim_recording.h"
#include "core/sim/world_generator.h"
#include "core/slam/estimator_runner.h"
#include "core/slam/slam_r_estimator.h"

namespace slamr::cli {
namespace {

struct Mapped {
  std::vector<Landmark> landmarks;
  AbsoluteTrajectoryError ate;
  int tag_edges = 0;
};

Mapped mapRecording(const sim::SimRecording& rec) {
  EstimatorRunner runner(createSlamEstimator(SlamOptions{}));
  for (const Measurement& m : rec.measurements) runner.push(m);
  runner.finish();
  std::vector<Pose2D> estimate, truth;
  for (const auto& [t, pose] : runner.trajectory()) estimate.push_back(pose);
  for (const auto& p : rec.true_path) truth.push_back(p.pose);
  Mapped out;
  out.landmarks = runner.estimator().landmarks();
  out.ate = absoluteTrajectoryError(estimate, truth);
  out.tag_edges = dynamic_cast<const SlamREstimator&>(runner.estimator()).backEndStats().tag_edges;
  return out;
}

const Landmark* landmarkOf(const std::vector<Landmark>& all, const std::string& tag_id) {
  for (const Landmark& l : all)
    if (l.tag_id == tag_id) return &l;
  return nullptr;
}

// How far the map puts a tag's object from a centre in the world. The map's frame is the run's own: it starts at
// the start pose and carries the run's small heading drift (0.9 degrees in this room, 0.1 m at 8 m from the start,
// the same for every wall and tag), so the map is taken to the world by the trajectory's own ATE alignment, as the
// ATE itself is scored. Compared in the start pose's frame, that rotation was read as a relocation error.
double errorInWorld_m(const Mapped& run, const Landmark& l, sim::Vec2 world_centre) {
  const Pose2D in_world = run.ate.alignment * Pose2D{l.x_m, l.y_m, 0.0};
  return std::hypot(in_world.x_m - world_centre.x_m, in_world.y_m - world_centre.y_m);
}

TEST(MovedTags, StaticTagsCloseLoopsMovedTagsAreRelocatedAndThePathIsNotBent) {
  auto day1 = sim::generateWorld(7, sim::WorldKind::Room);
  ASSERT_TRUE(day1) << day1.error().message;
  auto next = sim::makeNextDay(day1->world, day1->drive, 7, sim::NextDayOptions{.moved = 2});
  ASSERT_TRUE(next) << next.error().message;
  const sim::DriveScript drive = repeatedLaps(day1->drive, 2);
  const sim::SimRecording one_lap = sim::recordDrive(day1->world, day1->drive, sim::SimRunnerOptions{});
  const sim::World moving = sim::withMovesDuringRun(day1->world, *next, one_lap.duration_s);

  const sim::SimRecording still = sim::recordDrive(day1->world, drive, sim::SimRunnerOptions{});
  const sim::SimRecording moved = sim::recordDrive(moving, drive, sim::SimRunnerOptions{});
  ASSERT_TRUE(still.finished && moved.finished);
  const Mapped a = mapRecording(still), b = mapRecording(moved);

  for (const Landmark& l : a.landmarks) EXPECT_TRUE(l.moves.empty()) << "static tag " << l.tag_id << " taken as moved";
  EXPECT_GT(a.tag_edges, 0);  // the static run's returns are loop closures
  for (const sim::WorldTag& tag : day1->world.tags) {
    const Landmark* l = landmarkOf(b.landmarks, tag.id);
    if (!l) continue;  // the drive never read it
    const sim::ObjectMove* move = nullptr;
    for (const sim::ObjectMove& m : next->moved)
      if (m.object == tag.object) move = &m;
    if (!move) {
      EXPECT_TRUE(l->moves.empty()) << "static tag " << tag.id << " taken as moved";
      continue;
    }
    ASSERT_EQ(l->moves.size(), 1u) << "moved tag " << tag.id << " not detected";
    // Issue 18: relocated within 50 mm of the object's new centre.
    const double moved_error_m = errorInWorld_m(b, *l, move->centre);
    std::printf("%s carried %.2f m: relocated centre %.3f m from the new centre\n", tag.id.c_str(),
                std::hypot(move->centre.x_m - sim::findObject(day1->world, tag.object)->centre.x_m,
                           move->centre.y_m - sim::findObject(day1->world, tag.object)->centre.y_m),
                moved_error_m);
    EXPECT_LT(moved_error_m, 0.050) << "moved tag " << tag.id << ": " << moved_error_m << " m off its new centre";
    EXPECT_GT(l->moves[0].distance_m(), 0.45);
  }
  std::printf("ATE rms: %.4f m with nothing moved, %.4f m with the moves\n", a.ate.rms_m, b.ate.rms_m);
  EXPECT_LE(b.ate.rms_m, 1.10 * a.ate.rms_m) << "static " << a.ate.rms_m << " m, moved " << b.ate.rms_m << " m";
}

// The benchmark's run (moved_objects_trial.h) on the same room, one pass after the move, both ways the objects can
// be carried: every move found and relocated within 50 mm, no static tag taken for moved, the path not bent, and
// each old footprint read free after the pass (issue 18 allows three).
void expectIssue18Met(MoveWhen when) {
  auto day1 = sim::generateWorld(7, sim::WorldKind::Room);
  ASSERT_TRUE(day1) << day1.error().message;
  auto score = runMovedObjects(day1->world, day1->drive, {.moved = 2, .passes = 1, .seed = 7, .when = when});
  ASSERT_TRUE(score) << score.error().message;
  ASSERT_EQ(score->moved_tags.size(), 2u);
  for (const MovedTagScore& t : score->moved_tags) {
    EXPECT_TRUE(t.detected) << t.tag_id;
    EXPECT_GE(t.centre_error_m, 0.0) << t.tag_id << " not read after the move";
    EXPECT_LT(t.centre_error_m, 0.050) << t.tag_id;
  }
  EXPECT_GT(score->static_tags_read, 0);
  EXPECT_EQ(score->static_taken_as_moved, 0);
  EXPECT_LE(score->ate_moved_m, 1.10 * score->ate_still_m);
  ASSERT_EQ(score->footprints.size(), 2u);
  for (const FootprintScore& f : score->footprints) {
    EXPECT_GT(f.cells, 50) << f.object;
    EXPECT_EQ(f.passes_to_clear, 1) << f.object << ": " << (f.free_after_pass.empty() ? 0 : f.free_after_pass[0])
                                    << " of " << f.cells << " cells free";
  }
}

TEST(MovedTags, MovedDuringTheRunIssue18IsMetAfterOnePass) { expectIssue18Met(MoveWhen::kDuringRun); }

// The history's "from" (the tag table's "moved 0.9 m ... from X,Y") is where the object stood, through the run's ATE
// alignment as above. `mixed` names the carried object whose old place the robot saw again before reading it: the
// tag's outline grid then holds the old footprint, the wall seen through the empty place and the object at its new
// place, and a centre recomputed from it at the move lay far from the old centre (gen_room_7's cabinet_14 0.19 m,
// gen_mixed_3's cabinet_6 0.70 m). Every other carried object is held to 60 mm: its label was already that far off
// its centre before the move (gen_room_7's cabinet_15 55 mm, from one lap of its outline), and "from" is that label.
void expectFromAtTheOldCentre(std::uint64_t world_seed, const std::string& kind, int moved, const std::string& mixed) {
  auto run =
      runMovedObjectsOnGenerated(world_seed, kind,
                                 {.moved = moved, .passes = 1, .seed = world_seed, .when = MoveWhen::kDuringRun});
  ASSERT_TRUE(run) << run.error().message;
  ASSERT_EQ(run->score.moved_tags.size(), static_cast<std::size_t>(moved));
  bool saw_mixed = false;
  for (const MovedTagScore& t : run->score.moved_tags) {
    ASSERT_TRUE(t.detected) << t.tag_id;
    std::printf("%s %s (%s): from %.3f m off the old centre\n", run->world_name.c_str(), t.tag_id.c_str(),
                t.object.c_str(), t.from_error_m);
    ASSERT_GE(t.from_error_m, 0.0) << t.tag_id;
    saw_mixed = saw_mixed || t.object == mixed;
    EXPECT_LT(t.from_error_m, t.object == mixed ? 0.050 : 0.060) << run->world_name << " " << t.object;
  }
  EXPECT_TRUE(saw_mixed) << mixed << " not carried";
}

TEST(MovedTags, TheMoveStartsWhereTheObjectWasLabelledBeforeItWasCarried) {
  expectFromAtTheOldCentre(7, "room", 2, "cabinet_14");
  expectFromAtTheOldCentre(3, "mixed", 3, "cabinet_6");
}

TEST(MovedTags, MovedBetweenSessionsIssue18IsMetAfterOnePass) { expectIssue18Met(MoveWhen::kBetweenSessions); }

}  // namespace
}  // namespace slamr::cli
