#pragma once
// The front end (core/slam/local_trajectory_builder.h): its map, its pose search, which matches it trusts and
// when a scan is written into the map.
#include "core/types/map_options.h"
#include "core/types/matcher_options.h"

namespace slamr {

struct FrontEndOptions {
  MapOptions map;
  MatcherOptions matcher;

  double min_travel_m = 0.20;  // motion needed before a scan is written into the map
  double min_rotation_rad = 0.10;
  double max_match_correction_m = 0.5;        // a match farther than this from the odometry prediction is refused
  double max_match_correction_rad = 0.35;     // (kept as odometry) — see local_trajectory_builder.cpp
  double max_match_distance = 30000.0;        // a match whose mean map value is worse than this is refused too
                                              // (unknown = 32768: the scan does not fit the map, trust odometry)
  double match_weak_ratio = 0.2;              // a match keeps odometry along a direction whose curvature is below this
                                              // fraction of the strongest (a corridor's axis); 0 = take the match as is
  double match_weak_max_range_m = 10.0;       // ...for sensors whose maximum range is at most this (URG: 5.6 m)
  double long_range_match_weak_ratio = 0.07;  // the same rule for longer-range sensors (SICK): only a nearly flat
                                              // axis, as in a corridor whose far features are few (0 = off)
  int min_match_points = 20;                  // fewer hits than this: trust odometry for that scan
  double max_odometry_jump_m = 5.0;           // an odometry step longer than this between scans is ignored as broken
};

}  // namespace slamr
