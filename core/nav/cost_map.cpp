#include "core/nav/cost_map.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

namespace slamr::nav {

Result<CostMap> CostMap::build(const GridSnapshot& grid, const CostMapOptions& options) {
  const std::size_t expected =
      static_cast<std::size_t>(std::max(grid.width_cells, 0)) * static_cast<std::size_t>(std::max(grid.height_cells, 0));
  if (grid.width_cells <= 0 || grid.height_cells <= 0 || grid.cells.size() != expected)
    return makeError("cost map: the grid snapshot is empty or its size does not match " +
                     std::to_string(grid.width_cells) + " x " + std::to_string(grid.height_cells));
  if (!(grid.resolution_m > 0.0) || !std::isfinite(grid.origin_x_m) || !std::isfinite(grid.origin_y_m))
    return makeError("cost map: the grid snapshot has a bad resolution or origin");
  if (options.occupied_below > options.free_above)
    return makeError("cost map: occupied_below is above free_above");
  CostMap map;
  map.m_options = options;
  map.m_width = grid.width_cells;
  map.m_height = grid.height_cells;
  map.m_resolution_m = grid.resolution_m;
  map.m_origin_x_m = grid.origin_x_m;
  map.m_origin_y_m = grid.origin_y_m;
  map.classify(grid);
  map.computeClearance();
  map.computeCosts();
  map.computeCoarse();
  return map;
}

void CostMap::classify(const GridSnapshot& grid) {
  m_class.resize(grid.cells.size());
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    const std::uint16_t v = grid.cells[i];
    const CellClass c = v < m_options.occupied_below ? CellClass::Occupied
                        : v > m_options.free_above   ? CellClass::Free
                                                     : CellClass::Unknown;
    m_class[i] = static_cast<std::uint8_t>(c);
  }
}

// distanceTransform measures to the nearest zero pixel: occupied cells are the zeros.
void CostMap::computeClearance() {
  cv::Mat mask(m_height, m_width, CV_8UC1);
  auto* out = mask.ptr<std::uint8_t>(0);
  for (std::size_t i = 0; i < m_class.size(); ++i)
    out[i] = m_class[i] == static_cast<std::uint8_t>(CellClass::Occupied) ? 0 : 255;
  m_clearance_cells.assign(m_class.size(), 0.0f);
  cv::Mat dist(m_height, m_width, CV_32FC1, m_clearance_cells.data());
  cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
}

void CostMap::computeCosts() {
  const double inflation_cells = (m_options.robot_radius_m + m_options.inflation_margin_m) / m_resolution_m;
  const double decay_cells = std::max(m_options.cost_decay_m / m_resolution_m, 1e-6);
  // The cost depends on the clearance beyond the inflation alone: a table in quarter cells keeps exp() out of
  // the per-cell loop (16 M cells on a 4000 x 4000 map). Past 12 decay lengths the cost rounds to 0.
  constexpr double kBinsPerCell = 4.0;
  std::vector<std::uint8_t> table(static_cast<std::size_t>(std::ceil(12.0 * decay_cells * kBinsPerCell)) + 1);
  for (std::size_t k = 0; k < table.size(); ++k)
    table[k] = static_cast<std::uint8_t>(
        std::lround(kMaxTraversable * std::exp(-static_cast<double>(k) / kBinsPerCell / decay_cells)));
  m_cost.resize(m_class.size());
  const auto unknown = static_cast<std::uint8_t>(CellClass::Unknown);
  for (std::size_t i = 0; i < m_class.size(); ++i) {
    const double beyond = m_clearance_cells[i] - inflation_cells;
    std::uint8_t c = kLethal;
    // Compared as doubles first: with no obstacle at all the transform returns huge distances, and casting
    // those to an index would overflow.
    if (beyond >= 0.0) c = beyond * kBinsPerCell < static_cast<double>(table.size()) ? table[static_cast<std::size_t>(beyond * kBinsPerCell)] : 0;
    if (m_class[i] == static_cast<std::uint8_t>(CellClass::Occupied)) c = kLethal;  // even with a zero radius
    if (m_class[i] == unknown && c != kLethal)
      c = m_options.allow_unknown ? std::max(c, m_options.unknown_cost) : kLethal;
    m_cost[i] = c;
  }
}

void CostMap::computeCoarse() {
  m_coarse_cells = std::max(m_options.coarse_cells, 1);
  m_coarse_width = (m_width + m_coarse_cells - 1) / m_coarse_cells;
  m_coarse_height = (m_height + m_coarse_cells - 1) / m_coarse_cells;
  m_coarse_cost.assign(static_cast<std::size_t>(m_coarse_width) * static_cast<std::size_t>(m_coarse_height), kLethal);
  for (int row = 0; row < m_height; ++row) {
    const std::uint8_t* cost = &m_cost[index(0, row)];
    std::uint8_t* block = &m_coarse_cost[static_cast<std::size_t>(row / m_coarse_cells) * static_cast<std::size_t>(m_coarse_width)];
    for (int col = 0; col < m_width; ++col) {
      std::uint8_t& least = block[col / m_coarse_cells];
      least = std::min(least, cost[col]);
    }
  }
}

bool CostMap::worldToCell(double x_m, double y_m, int& col, int& row) const {
  const double cx = std::floor((x_m - m_origin_x_m) / m_resolution_m);
  const double cy = std::floor((y_m - m_origin_y_m) / m_resolution_m);
  if (!std::isfinite(cx) || !std::isfinite(cy) || cx < 0.0 || cy < 0.0 || cx >= m_width || cy >= m_height)
    return false;
  col = static_cast<int>(cx);
  row = static_cast<int>(cy);
  return true;
}

void CostMap::cellCentre(int col, int row, double& x_m, double& y_m) const {
  x_m = m_origin_x_m + (col + 0.5) * m_resolution_m;
  y_m = m_origin_y_m + (row + 0.5) * m_resolution_m;
}

CellClass CostMap::classAt(double x_m, double y_m) const {
  int col = 0, row = 0;
  return worldToCell(x_m, y_m, col, row) ? cellClass(col, row) : CellClass::Unknown;
}

bool CostMap::traversableAt(double x_m, double y_m) const {
  int col = 0, row = 0;
  return worldToCell(x_m, y_m, col, row) && traversable(col, row);
}

double CostMap::clearanceAt_m(double x_m, double y_m) const {
  int col = 0, row = 0;
  return worldToCell(x_m, y_m, col, row) ? clearance_m(col, row) : 0.0;
}

}  // namespace slamr::nav
