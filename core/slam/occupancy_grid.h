#pragma once
// tinySLAM's map: 16-bit cells (0 = obstacle, 65535 = free, midpoint = unknown) on a square lattice that grows
// when the robot's scans reach past its edge.
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/types/grid_snapshot.h"

namespace slamr {

class OccupancyGrid {
 public:
  static constexpr std::uint16_t kObstacle = GridSnapshot::kOccupied;
  static constexpr std::uint16_t kFree = GridSnapshot::kFree;
  static constexpr std::uint16_t kUnknown = GridSnapshot::kUnknown;

  // A square grid of side size_m centred on (centre_x_m, centre_y_m).
  OccupancyGrid(double resolution_m, double size_m, double centre_x_m, double centre_y_m);

  int width() const { return m_width; }
  int height() const { return m_height; }
  double resolution_m() const { return m_resolution_m; }
  double originX_m() const { return m_origin_x_m; }
  double originY_m() const { return m_origin_y_m; }

  // World metres → continuous cell coordinates; cell (i, j) covers [i, i+1) × [j, j+1).
  double cellX(double x_m) const { return (x_m - m_origin_x_m) * m_inv_resolution; }
  double cellY(double y_m) const { return (y_m - m_origin_y_m) * m_inv_resolution; }

  bool contains(int col, int row) const { return col >= 0 && row >= 0 && col < m_width && row < m_height; }
  std::uint16_t at(int col, int row) const { return m_cells[index(col, row)]; }
  std::uint16_t& at(int col, int row) { return m_cells[index(col, row)]; }
  // Row-major cells, width() per row: for the matcher's vectorised sampling (cell_samples.h).
  const std::uint16_t* cells() const { return m_cells.data(); }

  // Grows (never shrinks) so that the world box lies inside, with a margin so growth is rare.
  // Returns true when the grid was reallocated.
  bool ensureContains(double min_x_m, double min_y_m, double max_x_m, double max_y_m);

  // Bilinear interpolation between cell centres, in cell coordinates; outside the grid reads as unknown.
  // The gradient (per cell) is what makes the scan-to-map distance smooth enough for Gauss-Newton.
  double sample(double cx, double cy) const {
    // Cell values live at cell centres (i + 0.5); the fast path is the matcher's inner loop.
    const double u = cx - 0.5, v = cy - 0.5;
    const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
    if (i < 0 || j < 0 || i + 1 >= m_width || j + 1 >= m_height) return sampleSlow(cx, cy);
    const double tx = u - i, ty = v - j;
    const std::uint16_t* p = &m_cells[index(i, j)];
    const double bottom = p[0] + tx * (p[1] - p[0]);
    const double top = p[m_width] + tx * (p[m_width + 1] - p[m_width]);
    return bottom + ty * (top - bottom);
  }
  double sampleWithGradient(double cx, double cy, double& d_dcx, double& d_dcy) const;

  GridSnapshot snapshot() const;
  // Restores a grid saved with snapshot() (sessions); the snapshot must be non-empty.
  static OccupancyGrid fromSnapshot(const GridSnapshot& snapshot);

 private:
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(m_width) + static_cast<std::size_t>(col);
  }
  double sampleSlow(double cx, double cy) const;
  double cellValue(int col, int row) const { return contains(col, row) ? at(col, row) : kUnknown; }

  double m_resolution_m;
  double m_inv_resolution;
  double m_origin_x_m;
  double m_origin_y_m;
  int m_width;
  int m_height;
  std::vector<std::uint16_t> m_cells;
};

}  // namespace slamr
