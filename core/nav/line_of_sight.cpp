#include "core/nav/line_of_sight.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace slamr::nav {

bool inSight(const CostMap& map, int from_col, int from_row, int to_col, int to_row) {
  const int steps = 2 * std::max(std::abs(to_col - from_col), std::abs(to_row - from_row));
  for (int k = 1; k < steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    const int c = static_cast<int>(std::lround(from_col + t * (to_col - from_col))),
              r = static_cast<int>(std::lround(from_row + t * (to_row - from_row)));
    if ((c != to_col || r != to_row) && map.cellClass(c, r) == CellClass::Occupied) return false;
  }
  return true;
}

}  // namespace slamr::nav
