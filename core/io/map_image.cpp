#include "core/io/map_image.h"

#include <algorithm>
#include <cmath>

namespace slamr {

MapGeometry geometryOf(const GridSnapshot& grid) {
  return {grid.width_cells, grid.height_cells, grid.resolution_m, grid.origin_x_m, grid.origin_y_m};
}

cv::Point2d worldToImage(const MapGeometry& g, double x_m, double y_m) {
  return {(x_m - g.origin_x_m) / g.resolution_m, static_cast<double>(g.height_px) - (y_m - g.origin_y_m) / g.resolution_m};
}

std::optional<PixelIndex> worldToPixel(const MapGeometry& g, double x_m, double y_m) {
  const cv::Point2d p = worldToImage(g, x_m, y_m);
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
  const double col = std::floor(p.x), row = std::floor(p.y);
  if (col < 0.0 || row < 0.0 || col >= g.width_px || row >= g.height_px) return std::nullopt;
  return PixelIndex{static_cast<int>(col), static_cast<int>(row)};
}

void pixelCentreToWorld(const MapGeometry& g, PixelIndex pixel, double& x_m, double& y_m) {
  x_m = g.origin_x_m + (pixel.col + 0.5) * g.resolution_m;
  y_m = g.origin_y_m + (g.height_px - pixel.row - 0.5) * g.resolution_m;
}

std::uint8_t greyOfCell(std::uint16_t cell) {
  return static_cast<std::uint8_t>((static_cast<unsigned>(cell) * 255u + 32767u) / 65535u);
}

std::uint16_t cellOfGrey(std::uint8_t grey) { return static_cast<std::uint16_t>(grey * 257u); }

cv::Mat gridToGrey(const GridSnapshot& grid) {
  const bool valid = grid.width_cells > 0 && grid.height_cells > 0 &&
                     grid.cells.size() == static_cast<std::size_t>(grid.width_cells) * static_cast<std::size_t>(grid.height_cells);
  if (!valid) return {};
  cv::Mat grey(grid.height_cells, grid.width_cells, CV_8UC1);
  for (int row = 0; row < grid.height_cells; ++row) {
    auto* out = grey.ptr<std::uint8_t>(grid.height_cells - 1 - row);
    for (int col = 0; col < grid.width_cells; ++col) out[col] = greyOfCell(grid.at(col, row));
  }
  return grey;
}

GridSnapshot greyToGrid(const cv::Mat& grey, const MapGeometry& geometry) {
  GridSnapshot grid;
  if (grey.empty() || grey.type() != CV_8UC1) return grid;
  grid.width_cells = grey.cols;
  grid.height_cells = grey.rows;
  grid.resolution_m = geometry.resolution_m;
  grid.origin_x_m = geometry.origin_x_m;
  grid.origin_y_m = geometry.origin_y_m;
  grid.cells.resize(static_cast<std::size_t>(grey.cols) * static_cast<std::size_t>(grey.rows));
  for (int row = 0; row < grey.rows; ++row) {
    const auto* in = grey.ptr<std::uint8_t>(grey.rows - 1 - row);
    for (int col = 0; col < grey.cols; ++col)
      grid.cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(grey.cols) + static_cast<std::size_t>(col)] =
          cellOfGrey(in[col]);
  }
  return grid;
}

}  // namespace slamr
