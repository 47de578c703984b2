#pragma once
// The occupancy grid as an image: grey levels and world <-> pixel geometry (the labelled picture with the
// trajectory and tags is core/render's). Image row 0 is the top, i.e. the highest world y;
// grid row 0 is the lowest y, so rows are flipped here and only here.
#include <cstdint>
#include <optional>

#include <opencv2/core.hpp>

#include "core/common/pose2d.h"
#include "core/types/grid_snapshot.h"

namespace slamr {

// Where an image sits in the world; shared by GridSnapshot and a map_server YAML.
struct MapGeometry {
  int width_px = 0;
  int height_px = 0;
  double resolution_m = 0.05;
  double origin_x_m = 0.0;  // world x of the lower-left corner of the lower-left pixel
  double origin_y_m = 0.0;
};

MapGeometry geometryOf(const GridSnapshot& grid);

struct PixelIndex {
  int col = 0;
  int row = 0;  // 0 = top row of the image
  bool operator==(const PixelIndex&) const = default;
};

// Continuous image coordinates (x right, y down, pixel (c, r) spans [c, c+1) x [r, r+1)).
cv::Point2d worldToImage(const MapGeometry& geometry, double x_m, double y_m);
// The pixel holding a world point; nullopt outside the image.
std::optional<PixelIndex> worldToPixel(const MapGeometry& geometry, double x_m, double y_m);
// World coordinates of a pixel's centre.
void pixelCentreToWorld(const MapGeometry& geometry, PixelIndex pixel, double& x_m, double& y_m);

// Cell value (0 occupied .. 65535 free) to grey (0 black .. 255 white) and back; linear, so the
// occupancy probability survives (unknown 32768 becomes 128, which map_server reads as unknown).
std::uint8_t greyOfCell(std::uint16_t cell);
std::uint16_t cellOfGrey(std::uint8_t grey);

// CV_8UC1, height_cells x width_cells, top row = highest y.
cv::Mat gridToGrey(const GridSnapshot& grid);
// The inverse; the geometry gives resolution and origin.
GridSnapshot greyToGrid(const cv::Mat& grey, const MapGeometry& geometry);

}  // namespace slamr
