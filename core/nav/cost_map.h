#pragma once
// The planner's view of the live map: every cell classified free / occupied / unknown, obstacles inflated by the
// robot's radius plus a margin (a distance transform), and a cost that grows near obstacles so paths keep clear.
#include <cstdint>
#include <vector>

#include "core/common/result.h"
#include "core/types/grid_snapshot.h"

namespace slamr::nav {

enum class CellClass : std::uint8_t { Free, Occupied, Unknown };

struct CostMapOptions {
  double robot_radius_m = 0.26;      // P3-AT collision circle (core/sim pioneer3AtOptions)
  double inflation_margin_m = 0.10;  // kept clear beyond the radius: localisation error, braking
  double cost_decay_m = 0.25;        // beyond the inflation, the cost falls by e every this many metres
  // tinySLAM cells: 0 occupied, 65535 free, 32768 unknown. One hit blends a cell 20 % towards 0, one free
  // ray 20 % towards 65535, so these thresholds classify a cell after about one observation.
  std::uint16_t occupied_below = 29000;
  std::uint16_t free_above = 36000;
  bool allow_unknown = false;        // exploring: unknown cells may be crossed (at unknown_cost)
  std::uint8_t unknown_cost = 120;
  // The planner's heuristic runs on blocks of coarse_cells x coarse_cells cells (see global_planner.h).
  int coarse_cells = 8;
};

class CostMap {
 public:
  static constexpr std::uint8_t kLethal = 255;      // not traversable
  static constexpr std::uint8_t kMaxTraversable = 253;

  // Fails, naming the place, on an empty or inconsistent snapshot.
  static Result<CostMap> build(const GridSnapshot& grid, const CostMapOptions& options);

  int width() const { return m_width; }
  int height() const { return m_height; }
  double resolution_m() const { return m_resolution_m; }
  double originX_m() const { return m_origin_x_m; }
  double originY_m() const { return m_origin_y_m; }
  const CostMapOptions& options() const { return m_options; }

  bool contains(int col, int row) const { return col >= 0 && row >= 0 && col < m_width && row < m_height; }
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(m_width) + static_cast<std::size_t>(col);
  }
  // Cell containing a world point; false when outside the map.
  bool worldToCell(double x_m, double y_m, int& col, int& row) const;
  void cellCentre(int col, int row, double& x_m, double& y_m) const;

  std::uint8_t cost(int col, int row) const { return m_cost[index(col, row)]; }
  bool traversable(int col, int row) const { return contains(col, row) && cost(col, row) != kLethal; }
  CellClass cellClass(int col, int row) const { return static_cast<CellClass>(m_class[index(col, row)]); }
  // Distance from the cell's centre to the nearest occupied cell, metres (large when there is none).
  double clearance_m(int col, int row) const { return m_clearance_cells[index(col, row)] * m_resolution_m; }
  // Outside the map reads as unknown and lethal.
  CellClass classAt(double x_m, double y_m) const;
  bool traversableAt(double x_m, double y_m) const;
  double clearanceAt_m(double x_m, double y_m) const;

  const std::vector<std::uint8_t>& costs() const { return m_cost; }

  // Blocks of coarse_cells x coarse_cells cells, each holding the least cost of its cells (kLethal when none
  // is traversable). Crossing blocks at their least cost relaxes the real map: no path between open blocks ⇒
  // no path between their cells, and a coarse distance is (within a block) a lower bound of the real cost.
  int coarseCells() const { return m_coarse_cells; }
  int coarseWidth() const { return m_coarse_width; }
  int coarseHeight() const { return m_coarse_height; }
  const std::vector<std::uint8_t>& coarseCost() const { return m_coarse_cost; }
  const std::vector<float>& clearanceCells() const { return m_clearance_cells; }

 private:
  CostMap() = default;
  void classify(const GridSnapshot& grid);
  void computeClearance();
  void computeCosts();
  void computeCoarse();

  CostMapOptions m_options;
  int m_width = 0;
  int m_height = 0;
  double m_resolution_m = 0.05;
  double m_origin_x_m = 0.0;
  double m_origin_y_m = 0.0;
  std::vector<std::uint8_t> m_class;  // CellClass per cell
  std::vector<std::uint8_t> m_cost;   // 0 far from obstacles .. kMaxTraversable at the inflation edge, kLethal
  std::vector<float> m_clearance_cells;
  int m_coarse_cells = 8;
  int m_coarse_width = 0;
  int m_coarse_height = 0;
  std::vector<std::uint8_t> m_coarse_cost;
};

}  // namespace slamr::nav
