#pragma once
// The scale bar's length: a round number of metres (1, 2 or 5 times a power of ten) that fits the room given.
namespace slamr::render {

// The longest round length whose bar is at most max_px long at px_per_m; never below 1 mm.
double scaleBarLength_m(double px_per_m, double max_px);

}  // namespace slamr::render
