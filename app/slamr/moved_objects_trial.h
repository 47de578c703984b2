#pragma once
// Issue 18's moved-object benchmark on one generated world, scored on the simulator's truth; shared by
// moved_objects_trial_test and bench/moved_objects.sh. Tagged objects are carried 0.5-2 m (core/sim/next_day.h)
// either during one run, at the end of its first lap, or between two sessions (the second continues the first's
// map from the known start on the next day's world); then PASSES more laps. The same drive with nothing moved is
// the reference. Per run: each move found or not, static tags taken for moved, each relocated centre's distance
// from the object's new centre, ATE with and without the moves, and after which pass each old footprint reads free.
// Qt-free.
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/sim/drive_script.h"
#include "core/sim/world.h"

namespace slamr::cli {

enum class MoveWhen { kDuringRun, kBetweenSessions };

struct MovedObjectsOptions {
  int moved = 2;           // objects carried (1-3)
  int passes = 3;          // laps driven after the move
  std::uint64_t seed = 1;  // makeNextDay's seed: which objects, how far
  MoveWhen when = MoveWhen::kDuringRun;
};

struct MovedTagScore {
  std::string tag_id;
  std::string object;
  double carried_m = 0.0;
  bool detected = false;         // the tag's landmark holds exactly one move
  double centre_error_m = -1.0;  // the landmark from the new centre, through the ATE alignment; -1 unread
  double from_error_m = -1.0;    // the move's "from" point from the object's old centre, the same way; -1 no move
};

struct FootprintScore {
  std::string object;
  int cells = 0;                     // cells of the old footprint that should read free (old_footprint.h)
  std::vector<int> free_after_pass;  // free cells after each pass by the old place
  std::vector<int> obstacle_after_pass;
  int passes_to_clear = -1;  // the first pass after which every cell reads free; -1 none
};

struct MovedObjectsScore {
  std::vector<MovedTagScore> moved_tags;
  int static_tags_read = 0;
  int static_taken_as_moved = 0;  // in the run with the moves and in the reference together
  double ate_moved_m = 0.0;       // RMS
  double ate_still_m = 0.0;
  // The reference's worst tag: its centre from its object's, nothing moved (how well centres are found at all).
  double still_centre_error_max_m = 0.0;
  std::vector<FootprintScore> footprints;
};

// The loop driven `count` times: the vias again before the closing goto.
sim::DriveScript repeatedLaps(const sim::DriveScript& one, int count);

struct GeneratedMovedObjects {
  std::string world_name;  // "gen_mixed_7"
  MovedObjectsScore score;
};

// The generated world of world_seed and kind ("room" ... "mixed", world_generator.h), run as above.
Result<GeneratedMovedObjects> runMovedObjectsOnGenerated(std::uint64_t world_seed, const std::string& kind,
                                                         const MovedObjectsOptions& options);

Result<MovedObjectsScore> runMovedObjects(const sim::World& day1, const sim::DriveScript& drive,
                                          const MovedObjectsOptions& options);

}  // namespace slamr::cli
