#pragma once
// Sample data for the session tests, and a comparison that treats NaN fields as equal to themselves.
#include <vector>

#include "core/types/grid_snapshot.h"
#include "core/types/measurements.h"

namespace slamr::testing {

LaserScan sampleScan(int i);
Measurement sampleMeasurement(int i);
// Laser, odometry and tag reads interleaved; element i has time_s = 100 + i.
std::vector<Measurement> sampleStream(int count);
GridSnapshot sampleGrid();
// Same alternative and bit-identical fields (the blob codec is exact).
bool sameMeasurement(const Measurement& a, const Measurement& b);

}  // namespace slamr::testing
