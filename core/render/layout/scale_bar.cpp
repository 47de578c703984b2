#include "core/render/layout/scale_bar.h"

#include <cmath>
#include <initializer_list>

namespace slamr::render {

double scaleBarLength_m(double px_per_m, double max_px) {
  if (!(px_per_m > 0.0) || !(max_px > 0.0)) return 1.0;
  const double longest_m = max_px / px_per_m;
  double decade = std::pow(10.0, std::floor(std::log10(longest_m)));
  for (; decade >= 1e-3; decade /= 10.0) {
    for (const double step : {5.0, 2.0, 1.0}) {
      if (step * decade <= longest_m * (1.0 + 1e-9)) return step * decade;
    }
  }
  return 1e-3;
}

}  // namespace slamr::render
