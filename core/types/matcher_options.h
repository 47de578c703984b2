#pragma once
// The front end's pose search (S): random-mutation hill climbing around the odometry prediction, then
// Gauss-Newton.
#include <cstdint>

namespace slamr {

struct MatcherOptions {
  double search_sigma_xy_m = 0.10;
  double search_sigma_heading_rad = 0.15;
  int search_max_failures = 200;        // stop after this many failed trials in a row
  int search_halve_after = 10;          // failed trials before the step sizes are halved
  int search_max_halvings = 6;          // stop after this many halvings (0.10 m → 1.6 mm): Gauss-Newton takes over
  int refine_iterations = 8;            // Gauss-Newton steps on the interpolated map after the random search
  bool refine_first = false;            // Gauss-Newton from the prediction before the random search too
  double match_point_spacing_m = 0.0;   // thin hits closer than this before matching (0 = use every hit)
  bool search_from_last_motion = true;  // a second search from the last scan's motion repeated (constant
                                        // velocity); the better fit wins (catches wrong odometry steps);
                                        // long-range lasers only, as the odometry smoothing
  std::uint64_t seed = 1;               // the search is deterministic for a fixed seed
};

}  // namespace slamr
