#pragma once
// An RFID landmark: one entry of the R term of the paper's state (S, R, M), kept by RfidLandmarks.
#include <string>

#include "core/common/pose2d.h"

namespace slamr {

struct Landmark {
  std::string tag_id;
  double x_m = 0.0;  // estimated centre of the tagged object, map frame
  double y_m = 0.0;
  double variance_m2 = 0.0;
  int reads = 0;
  double first_seen_s = 0.0;
  double last_seen_s = 0.0;
};

}  // namespace slamr
