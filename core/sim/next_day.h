#pragma once
// A world's second state: the same building on the next day (or later the same day). The walls stay; some
// tagged objects were carried 0.5-2 m along the face the reader passes (so the drive still reads their tags),
// one object is gone and a new one stands in its place. Checked by driving it, as a generated world is.
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/sim/drive_script.h"
#include "core/sim/world.h"

namespace slamr::sim {

struct NextDayOptions {
  int moved = 1;             // tagged objects to move
  double min_shift_m = 0.5;  // issue 18's benchmark range: 0.5-2 m
  double max_shift_m = 2.0;
  double clearance_m = 0.10;  // the moved object's bounding circle keeps this much from everything else
  int max_attempts = 40;
};

struct NextDay {
  World world;                    // the second state (no move lines: objects stand at their new places)
  std::vector<ObjectMove> moved;  // what moved, to where (at_s 0)
  std::string removed;            // the object that is gone ("" when the world had none to spare)
  std::string added;              // the object that is new
};

// seed picks the objects and shifts; the same seed and world always give the same second state.
Result<NextDay> makeNextDay(const World& day1, const DriveScript& drive, std::uint64_t seed,
                            const NextDayOptions& options = {});

// The first state with the second state's moves happening during the run, at at_s (a move within a session).
World withMovesDuringRun(const World& day1, const NextDay& next, double at_s);

}  // namespace slamr::sim
