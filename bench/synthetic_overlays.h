#pragma once
// What the live map draws over the grid, synthetic: a URG-04LX scan (682 beams over 240°), a long
// trajectory and a few tags, so a benchmark frame paints every layer a mapping session does.
#include <vector>

#include "core/runtime/runtime_types.h"
#include "widgets/map_canvas.h"

namespace slamr::bench {

LaserScanPtr makeSyntheticScan();
// `poses` points on a rounded loop `radius_m` round the origin (about 10 scans/s for a long session).
TrajectoryPtr makeSyntheticTrajectory(int poses, double radius_m);
std::vector<TagMarker> makeSyntheticTags(int count, double radius_m);

}  // namespace slamr::bench
