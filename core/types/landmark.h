#pragma once
// An RFID landmark: one entry of the R term of the paper's state (S, R, M), kept by RfidLandmarks.
#include <cmath>
#include <string>
#include <vector>

#include "core/common/pose2d.h"

namespace slamr {

// One relocation of a tagged object: a re-read put the tag too far from where it was (a moved object, not a loop
// closure; core/slam/tag_consistency.h). from: the object's centre before, to: after (map frame, at that time).
struct TagMove {
  double time_s = 0.0;  // data time of the read that found it moved
  double from_x_m = 0.0;
  double from_y_m = 0.0;
  double to_x_m = 0.0;
  double to_y_m = 0.0;
  double distance_m() const;
  bool operator==(const TagMove&) const = default;
};

inline double TagMove::distance_m() const { return std::hypot(to_x_m - from_x_m, to_y_m - from_y_m); }

struct Landmark {
  std::string tag_id;
  double x_m = 0.0;  // estimated centre of the tagged object, map frame
  double y_m = 0.0;
  double variance_m2 = 0.0;
  int reads = 0;
  double first_seen_s = 0.0;
  double last_seen_s = 0.0;
  std::vector<TagMove> moves;  // oldest first; empty for an object that never moved
};

}  // namespace slamr
