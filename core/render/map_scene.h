#pragma once
// Everything the map picture needs decided before painting: what part of the grid, at what size, where the
// bands, markers and labels go, and the fonts. Painting (map_painter.h) only follows it, so PNG and SVG match.
#include <optional>
#include <vector>

#include <QFont>
#include <QImage>
#include <QPointF>
#include <QString>

#include "core/render/layout/crop_box.h"
#include "core/render/layout/label_placement.h"
#include "core/render/layout/page_layout.h"
#include "core/render/map_render.h"

namespace slamr::render {

struct SceneLabel {
  QPointF anchor;  // the tag's marker, page pixels
  QString text;
  PlacedLabel placed;
};

struct LegendItem {
  enum class Kind { Trajectory, Tag, ScaleBar, Text } kind = Kind::Text;
  QString text;
  double x_px = 0.0;        // where the item starts in the legend band
  double sample_w_px = 0.0;  // the drawn sample (line, marker, bar) before the text
};

struct MapScene {
  CellBox crop;
  int px_per_cell = 1;
  double px_per_m = 1.0;
  PageBands page;
  QImage map_image;  // the crop, one pixel per cell, drawn scaled into page.body
  QFont title_font, label_font, legend_font;
  QString title;
  std::vector<QPointF> trajectory;
  std::vector<SceneLabel> labels;
  std::vector<LegendItem> legend;
  double marker_radius_px = 8.0;
  double line_width_px = 3.0;
  double label_pad_px = 6.0;
};

QFont renderFont(int pixel_size, bool bold = false);

// nullopt with a message when the grid is empty or malformed. Needs a TextEnvironment (font metrics).
Result<MapScene> planMapScene(const GridSnapshot& grid, const MapPicture& picture, const MapRenderOptions& options);

}  // namespace slamr::render
