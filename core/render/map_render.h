#pragma once
// The labelled map both the command line and File ▸ Export write: cropped to the known area plus a margin,
// the trajectory, each tag's marker with its UTF-8 name placed clear of the others, a title, a legend with a
// scale bar; as PNG (200 dpi) or SVG (the same drawing, text kept as text).
#include <string>
#include <vector>

#include "core/common/pose2d.h"
#include "core/common/result.h"
#include "core/io/file_sink.h"
#include "core/types/grid_snapshot.h"

namespace slamr::render {

struct MapLabel {
  double x_m = 0.0;
  double y_m = 0.0;
  std::string text;  // UTF-8
};

// The words the picture shows, so the workstation can pass its translations.
struct MapLegendText {
  std::string trajectory = "robot path";
  std::string tag = "RFID tag";
  std::string cell = "cell";
};

struct MapPicture {
  std::vector<Pose2D> trajectory;
  std::vector<MapLabel> labels;
  std::string title;  // UTF-8; empty: no title band
  MapLegendText legend;
};

struct MapRenderOptions {
  int px_per_cell = 0;     // 0: chosen so the map's longer side comes near 1800 px (render_style.h)
  double margin_m = 0.5;   // around the known cells
  bool crop = true;        // false: the whole grid
};

enum class PictureFormat { Png, Svg };

// The format a path asks for by its extension (.svg, otherwise PNG).
PictureFormat pictureFormatOf(const std::string& path);

Result<std::string> renderMapPng(const GridSnapshot& grid, const MapPicture& picture, const MapRenderOptions& options);
Result<std::string> renderMapSvg(const GridSnapshot& grid, const MapPicture& picture, const MapRenderOptions& options);

// Renders in the format of path's extension and writes it through sinks.
Result<void> exportMapPicture(const GridSnapshot& grid, const MapPicture& picture, const MapRenderOptions& options,
                              const std::string& path, const FileSinkFactory& sinks);

}  // namespace slamr::render
