#pragma once
// The tinySLAM grid the front end matches on and writes into (M), and how a scan is drawn into it.

namespace slamr {

struct MapOptions {
  double resolution_m = 0.05;     // cell size
  double initial_size_m = 20.0;   // side of the square grid at start; it grows as the robot leaves it
  double hole_width_m = 0.50;     // tinySLAM's hole width: the obstacle "valley" written around a hit
                                  // (0.30 narrowed the matcher's basin: fr079 diverged, see docs/algorithm.md)
  int hit_quality = 50;           // tinySLAM's blend weight (out of 256) for rays with a hit
  int no_return_quality = 12;     // weight for no-return rays (free space up to no_return_clip_m)
  double no_return_clip_m = 5.0;  // how far a no-return ray clears space
  double max_range_m = 30.0;      // hits beyond this are not integrated nor matched
  // A short-range laser (maximum range at most match_weak_max_range_m, e.g. the URG-04LX) maps small rooms, where
  // the 0.50 m valley and 5 cm cells blur the objects the matcher needs: it gets finer cells and a narrower hole
  // (docs/algorithm.md, "Small rooms"). 0 = use resolution_m / hole_width_m for every sensor.
  double short_range_resolution_m = 0.025;
  double short_range_hole_width_m = 0.20;
  // Coarse-to-fine matching (issue 6): a second map with this cell size is kept beside the resolution_m one; the
  // random search runs on it, Gauss-Newton then polishes on the fine map. 0 (or not coarser than resolution_m) = off.
  // Long-range lasers only. With resolution_m 0.03, 0.04 is 7 % more accurate on Intel than the defaults but costs
  // mit-csail a quarter more CPU (92-131x real time against 149x), so it is not the default (docs/algorithm.md).
  double coarse_match_resolution_m = 0.0;
};

}  // namespace slamr
