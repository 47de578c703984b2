#pragma once
// The matcher's inner loop: the bilinear map value under each hit of a scan placed at a pose, for a block of
// hits at a time. On a CPU with AVX2 four hits are transformed, bounds-tested and interpolated per instruction,
// with the same operations in the same order as OccupancyGrid::sample, so every value is the same double; the
// caller still sums them one by one, in order, so the scan distance keeps its last bit.
#include <cstddef>

#include "core/common/pose2d.h"
#include "core/slam/occupancy_grid.h"
#include "core/slam/scan_points.h"

namespace slamr {

// A robot pose in the grid's cell units: a hit (x, y) in metres lands at (ox + cr·x − sr·y, oy + sr·x + cr·y).
struct CellPlacement {
  double ox = 0.0, oy = 0.0;  // the pose's position, in cells
  double cr = 0.0, sr = 0.0;  // cos and sin of its heading, per metre of resolution
};

CellPlacement cellPlacement(const OccupancyGrid& grid, const Pose2D& robot_pose);

// out[k] = grid.sample() at hits[k] placed by `placement`, for k < count, bit for bit.
void sampleHits(const OccupancyGrid& grid, const Point2f* hits, std::size_t count, const CellPlacement& placement,
                double* out);
// The plain loop sampleHits falls back to without AVX2 (and the reference its test compares with).
void sampleHitsPlain(const OccupancyGrid& grid, const Point2f* hits, std::size_t count,
                     const CellPlacement& placement, double* out);
// Whether sampleHits takes the AVX2 path on this CPU.
bool sampleHitsVectorised();

}  // namespace slamr
