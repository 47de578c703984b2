#pragma once
// Whether a robot standing at one cell could see another: no occupied cell on the straight line between them.
// Shared by the frontier goal rule (the goal must see its frontier) and the frontier watch (the laser looked).
#include "core/nav/cost_map.h"

namespace slamr::nav {

// Sampled every half cell, so a wall's diagonal gaps do not let the line through; the end cell itself may be
// occupied (the line reaches it).
bool inSight(const CostMap& map, int from_col, int from_row, int to_col, int to_row);

}  // namespace slamr::nav
