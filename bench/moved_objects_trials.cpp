// Issue 18's moved-object benchmark, one generated world (app/slamr/moved_objects_trial.h): tagged objects carried
// 0.5-2 m during a run or between two sessions, scored on the simulator's truth. One line per moved tag and per
// old footprint, then one summary line for bench/moved_objects.sh.
//
//   moved_objects_trials --seed N [--kind K] [--moved M] [--passes P] [--when during|between]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/slamr/moved_objects_trial.h"

namespace {

struct Args {
  std::uint64_t seed = 0;
  std::string kind = "mixed";
  slamr::cli::MovedObjectsOptions trial;
};

bool parseArgs(int argc, char** argv, Args& out) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--seed") out.seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (flag == "--kind") out.kind = value;
    else if (flag == "--moved") out.trial.moved = std::atoi(value.c_str());
    else if (flag == "--passes") out.trial.passes = std::atoi(value.c_str());
    else if (flag == "--when" && (value == "during" || value == "between"))
      out.trial.when = value == "during" ? slamr::cli::MoveWhen::kDuringRun : slamr::cli::MoveWhen::kBetweenSessions;
    else return false;
  }
  // The reporting split (seeds 1001-1020) is never measured here.
  return argc % 2 == 1 && out.seed > 0 && out.seed <= 1000 && out.trial.moved >= 1 && out.trial.moved <= 3 &&
         out.trial.passes >= 1;
}

void print(const std::string& world, const Args& args, const slamr::cli::MovedObjectsScore& s) {
  int detected = 0, cleared = 0, worst_passes = 0;
  double worst_error = 0.0, worst_from = 0.0;
  for (const auto& t : s.moved_tags) {
    std::printf("tag %s object %s carried_m %.3f detected %d centre_error_m %.3f from_error_m %.3f\n", t.tag_id.c_str(),
                t.object.c_str(), t.carried_m, t.detected ? 1 : 0, t.centre_error_m, t.from_error_m);
    detected += t.detected ? 1 : 0;
    worst_error = std::max(worst_error, t.centre_error_m < 0.0 ? 99.0 : t.centre_error_m);
    worst_from = std::max(worst_from, t.from_error_m < 0.0 ? 99.0 : t.from_error_m);
  }
  for (const auto& f : s.footprints) {
    std::printf("footprint %s cells %d passes_to_clear %d free_after_pass", f.object.c_str(), f.cells,
                f.passes_to_clear);
    for (std::size_t k = 0; k < f.free_after_pass.size(); ++k)
      std::printf(" %d(obstacle %d)", f.free_after_pass[k], f.obstacle_after_pass[k]);
    std::printf("\n");
    cleared += f.passes_to_clear > 0 ? 1 : 0;
    worst_passes = std::max(worst_passes, f.passes_to_clear > 0 ? f.passes_to_clear : 99);
  }
  // Fixed fields, read by position in bench/moved_objects.sh (new fields go at the end).
  std::printf(
      "summary world %s when %s moved %zu detected %d static_read %d static_moved %d max_centre_error_m "
      "%.3f ate_moved_m %.4f ate_still_m %.4f footprints %zu cleared %d worst_passes %d still_centre_error_max_m %.3f "
      "max_from_error_m %.3f\n",
      world.c_str(), args.trial.when == slamr::cli::MoveWhen::kDuringRun ? "during" : "between", s.moved_tags.size(),
      detected, s.static_tags_read, s.static_taken_as_moved, worst_error, s.ate_moved_m, s.ate_still_m,
      s.footprints.size(), cleared, worst_passes, s.still_centre_error_max_m, worst_from);
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!parseArgs(argc, argv, args)) {
    std::fprintf(stderr,
                 "usage: moved_objects_trials --seed 1..1000 [--kind K] [--moved 1-3] [--passes P] "
                 "[--when during|between]\n");
    return 2;
  }
  args.trial.seed = args.seed;
  auto run = slamr::cli::runMovedObjectsOnGenerated(args.seed, args.kind, args.trial);
  if (!run) return std::fprintf(stderr, "%s\n", run.error().message.c_str()), 1;
  print(run->world_name, args, run->score);
  return 0;
}
