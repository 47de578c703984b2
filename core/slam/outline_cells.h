#pragma once
// Which cells of a tag's hit-count grid are the object's outline. A cell's count only grows, so a plain threshold
// ("hit at least twice") keeps every cell that the range noise and the laps' small pose differences ever reached:
// over four laps each face thickens to a 0.2 m band that joins a box to its wall and its neighbours. Here a cell
// must also hold a fair share of the strongest evidence near it: the core of a face, which every pass hits, stays;
// its tails, which grow only as fast as the core, are cut at the same fraction of it however many laps were
// driven. A face seen once has no stronger face near it and keeps its own core, so it is not worn away.
// The evidence is the count summed over a small square, not the cell's own: a robot standing still (reading a
// tag) hits the same few cells of a face hundreds of times, and beside such a spike the cells of the same face
// would read as its tail and the face would fall apart.
#include "core/slam/occupancy_grid.h"

namespace slamr {

struct OutlineOptions {
  int min_hits = 2;               // one stray hit (noise, a passing leg) is never an obstacle
  double peak_fraction = 0.25;    // of the strongest evidence within peak_radius_m
  double peak_radius_m = 0.05;    // wider than a face's core, narrower than the gap between two objects
  double smooth_radius_m = 0.02;  // the square the evidence is summed over (a face's spikes, not its width)
};

// An obstacle/free grid (OccupancyGrid::kObstacle / kFree) of the same geometry as hits, whose cells hold counts.
// `any` tells whether any cell became an obstacle. Deterministic (integer sums); a few passes over the grid.
OccupancyGrid outlineFromHits(const OccupancyGrid& hits, const OutlineOptions& options, bool& any);

}  // namespace slamr
