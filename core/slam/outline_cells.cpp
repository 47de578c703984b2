#include "core/slam/outline_cells.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace slamr {

namespace {

using Plane = std::vector<std::uint32_t>;  // one value per cell, row-major, width() per row

int cellsFor(double length_m, double resolution_m) {
  return std::max(0, static_cast<int>(std::lround(length_m / resolution_m)));
}

// Sums over a (2 radius + 1)² square, separably: a running sum along the rows, then along the columns.
Plane boxSums(const OccupancyGrid& hits, int radius) {
  const int w = hits.width(), h = hits.height();
  Plane rows(static_cast<std::size_t>(w) * h, 0), out(rows.size(), 0);
  for (int row = 0; row < h; ++row) {
    const std::uint16_t* in = hits.cells() + static_cast<std::size_t>(row) * w;
    std::uint32_t sum = 0;
    for (int col = 0; col < w + radius; ++col) {
      if (col < w) sum += in[col];
      if (col - 2 * radius - 1 >= 0) sum -= in[col - 2 * radius - 1];
      if (col - radius >= 0) rows[static_cast<std::size_t>(row) * w + (col - radius)] = sum;
    }
  }
  for (int col = 0; col < w; ++col) {
    std::uint32_t sum = 0;
    for (int row = 0; row < h + radius; ++row) {
      if (row < h) sum += rows[static_cast<std::size_t>(row) * w + col];
      if (row - 2 * radius - 1 >= 0) sum -= rows[static_cast<std::size_t>(row - 2 * radius - 1) * w + col];
      if (row - radius >= 0) out[static_cast<std::size_t>(row - radius) * w + col] = sum;
    }
  }
  return out;
}

// The largest value within radius cells along each row (the square window's first half). Zeros spread nothing.
Plane rowMaxima(const Plane& in, int width, int height, int radius) {
  Plane out(in.size(), 0);
  for (int row = 0; row < height; ++row) {
    const std::uint32_t* from = in.data() + static_cast<std::size_t>(row) * width;
    std::uint32_t* to = out.data() + static_cast<std::size_t>(row) * width;
    for (int col = 0; col < width; ++col) {
      if (from[col] == 0) continue;
      for (int c = std::max(0, col - radius); c <= std::min(width - 1, col + radius); ++c)
        to[c] = std::max(to[c], from[col]);
    }
  }
  return out;
}

// The window's second half: the largest row maximum within radius rows.
std::uint32_t windowPeak(const Plane& row_max, int width, int height, int col, int row, int radius) {
  std::uint32_t peak = 0;
  for (int r = std::max(0, row - radius); r <= std::min(height - 1, row + radius); ++r)
    peak = std::max(peak, row_max[static_cast<std::size_t>(r) * width + col]);
  return peak;
}

}  // namespace

OccupancyGrid outlineFromHits(const OccupancyGrid& hits, const OutlineOptions& options, bool& any) {
  OccupancyGrid out = hits;
  const int w = hits.width(), h = hits.height();
  const int peak_radius = cellsFor(options.peak_radius_m, hits.resolution_m());
  const Plane evidence = boxSums(hits, cellsFor(options.smooth_radius_m, hits.resolution_m()));
  const Plane row_max = rowMaxima(evidence, w, h, peak_radius);
  any = false;
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * w + col;
      const bool obstacle = hits.cells()[i] >= options.min_hits &&
                            evidence[i] >= options.peak_fraction * windowPeak(row_max, w, h, col, row, peak_radius);
      out.at(col, row) = obstacle ? OccupancyGrid::kObstacle : OccupancyGrid::kFree;
      any = any || obstacle;
    }
  }
  return out;
}

}  // namespace slamr
