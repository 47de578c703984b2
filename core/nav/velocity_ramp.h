#pragma once
// One step of a velocity ramp: a base moves its speed towards the command no faster than its acceleration (when
// speeding up) or its deceleration (when slowing or reversing). The coast path and the base model share it, so
// both follow the command as the Pioneer's firmware does.
#include <algorithm>
#include <cmath>

namespace slamr::nav {

inline double rampTowards(double from, double to, double accel_per_s2, double decel_per_s2, double dt_s) {
  const bool speeding_up = std::abs(to) > std::abs(from) && from * to >= 0.0;
  const double step = (speeding_up ? accel_per_s2 : decel_per_s2) * dt_s;
  return std::clamp(to, from - step, from + step);
}

}  // namespace slamr::nav
