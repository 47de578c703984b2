#include "core/render/map_scene.h"

#include <algorithm>
#include <cmath>

#include <QFontMetricsF>

#include "core/io/text_parse.h"
#include "core/render/layout/scale_bar.h"
#include "core/render/render_style.h"

namespace slamr::render {

namespace {

bool validGrid(const GridSnapshot& g) {
  return g.width_cells > 0 && g.height_cells > 0 && g.resolution_m > 0.0 && std::isfinite(g.origin_x_m) &&
         std::isfinite(g.origin_y_m) && g.cells.size() == std::size_t(g.width_cells) * std::size_t(g.height_cells);
}

// Free white, occupied black, unknown a light grey that prints as "not seen" rather than as a dark smudge.
std::uint8_t printGrey(std::uint16_t cell) {
  const double unknown = GridSnapshot::kUnknown, grey_unknown = kUnknownColour.red();
  const double v = cell >= unknown ? grey_unknown + (cell - unknown) / (65535.0 - unknown) * (255.0 - grey_unknown)
                                   : cell / unknown * grey_unknown;
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

// The crop as an image, one pixel per cell, top row = highest y; cells beyond the grid are unknown.
QImage cropImage(const GridSnapshot& grid, const CellBox& crop) {
  QImage image(crop.widthCells(), crop.heightCells(), QImage::Format_Grayscale8);
  image.fill(kUnknownColour);
  for (int y = 0; y < image.height(); ++y) {
    const int row = crop.row_end - 1 - y;
    if (row < 0 || row >= grid.height_cells) continue;
    uchar* line = image.scanLine(y);
    for (int x = 0; x < image.width(); ++x) {
      const int col = crop.col_begin + x;
      if (col >= 0 && col < grid.width_cells) line[x] = printGrey(grid.at(col, row));
    }
  }
  return image;
}

std::vector<Pose2D> pointsOf(const MapPicture& picture) {
  std::vector<Pose2D> points = picture.trajectory;
  for (const MapLabel& l : picture.labels) points.push_back({l.x_m, l.y_m, 0.0});
  return points;
}

CellBox cropOf(const GridSnapshot& grid, const MapPicture& picture, const MapRenderOptions& options) {
  const CellBox whole{0, grid.width_cells, 0, grid.height_cells};
  if (!options.crop) return whole;
  return knownCellBox(grid, pointsOf(picture), std::max(0.0, options.margin_m)).value_or(whole);
}

QString metres(double m) {
  const int decimals = m >= 1.0 ? 0 : (m >= 0.1 ? 1 : (m >= 0.01 ? 2 : 3));
  return QString::fromStdString(formatFixed(m, decimals)) + QStringLiteral(" m");
}

// Items left to right with their sample widths; returns the legend's total width.
double layoutLegend(MapScene& s, const MapPicture& picture, const GridSnapshot& grid) {
  const QFontMetricsF fm(s.legend_font);
  const double em = s.legend_font.pixelSize();
  const double bar_max_px = std::clamp(s.page.body.w / 3.0, 2.0 * em, 12.0 * em);
  const double bar_m = scaleBarLength_m(s.px_per_m, bar_max_px);
  if (!picture.trajectory.empty())
    s.legend.push_back({LegendItem::Kind::Trajectory, QString::fromStdString(picture.legend.trajectory), 0, 2.2 * em});
  if (!picture.labels.empty())
    s.legend.push_back({LegendItem::Kind::Tag, QString::fromStdString(picture.legend.tag), 0, 2 * s.marker_radius_px});
  s.legend.push_back({LegendItem::Kind::ScaleBar, metres(bar_m), 0, bar_m * s.px_per_m});
  const QString cell = QString::fromStdString(picture.legend.cell) + QStringLiteral(" ") +
                       QString::fromStdString(formatFixed(100.0 * grid.resolution_m, 1)) + QStringLiteral(" cm");
  s.legend.push_back({LegendItem::Kind::Text, cell, 0, 0});
  double x = 0.0;
  for (LegendItem& item : s.legend) {
    item.x_px = x;
    x += item.sample_w_px + (item.sample_w_px > 0 ? 0.4 * em : 0.0) + fm.horizontalAdvance(item.text) + 1.5 * em;
  }
  return x - 1.5 * em;
}

void placeSceneLabels(MapScene& s, const MapPicture& picture, const auto& toPage) {
  const QFontMetricsF fm(s.label_font);
  std::vector<LabelRequest> requests;
  for (const MapLabel& l : picture.labels) {
    SceneLabel label;
    label.anchor = toPage(l.x_m, l.y_m);
    label.text = QString::fromStdString(l.text);
    requests.push_back({label.anchor.x(), label.anchor.y(), fm.horizontalAdvance(label.text) + 2 * s.label_pad_px,
                        fm.height() + s.label_pad_px});
    s.labels.push_back(label);
  }
  PlacementOptions options;
  options.marker_radius_px = s.marker_radius_px;
  options.gap_px = 0.25 * s.label_font.pixelSize();
  const std::vector<PlacedLabel> placed = placeLabels(requests, s.page.body, {}, options);
  for (std::size_t i = 0; i < placed.size(); ++i) s.labels[i].placed = placed[i];
}

}  // namespace

QFont renderFont(int pixel_size, bool bold) {
  QFont font(QString::fromLatin1(kFontFamily));
  font.setStyleHint(QFont::SansSerif);
  font.setPixelSize(std::max(1, pixel_size));
  font.setBold(bold);
  return font;
}

Result<MapScene> planMapScene(const GridSnapshot& grid, const MapPicture& picture, const MapRenderOptions& options) {
  if (!validGrid(grid)) return makeError("map picture: the map is empty or its cells do not match its size");
  MapScene s;
  s.crop = cropOf(grid, picture, options);
  const int long_side = std::max(s.crop.widthCells(), s.crop.heightCells());
  s.px_per_cell = options.px_per_cell > 0 ? std::clamp(options.px_per_cell, 1, kMaxPxPerCell)
                                          : pxPerCell(long_side, kTargetMapLongSidePx, kMaxPxPerCell);
  s.px_per_m = s.px_per_cell / grid.resolution_m;
  s.title = QString::fromStdString(picture.title);
  s.title_font = renderFont(pxOfPoints(kTitlePt), true);
  s.label_font = renderFont(pxOfPoints(kLabelPt));
  s.legend_font = renderFont(pxOfPoints(kLegendPt));
  s.marker_radius_px = 0.3 * s.label_font.pixelSize();
  s.line_width_px = std::max(2.0, 0.14 * s.label_font.pixelSize());
  s.label_pad_px = 0.25 * s.label_font.pixelSize();
  s.map_image = cropImage(grid, s.crop);

  const double body_w = double(s.crop.widthCells()) * s.px_per_cell;
  const double body_h = double(s.crop.heightCells()) * s.px_per_cell;
  s.page.body = {0, 0, body_w, body_h};  // the legend's scale bar reads the body's width
  const double legend_w = layoutLegend(s, picture, grid);
  const double title_w = s.title.isEmpty() ? 0.0 : QFontMetricsF(s.title_font).horizontalAdvance(s.title);
  const double title_h = s.title.isEmpty() ? 0.0 : QFontMetricsF(s.title_font).height();
  const double legend_h = 1.6 * s.legend_font.pixelSize();
  s.page = stackBands(body_w, body_h, title_h, legend_h, std::max(legend_w, title_w), 0.8 * s.legend_font.pixelSize());

  const double res = grid.resolution_m, ppc = s.px_per_cell;
  const double left_m = grid.origin_x_m + s.crop.col_begin * res, top_m = grid.origin_y_m + s.crop.row_end * res;
  const auto toPage = [&](double x_m, double y_m) {
    return QPointF(s.page.body.x + (x_m - left_m) / res * ppc, s.page.body.y + (top_m - y_m) / res * ppc);
  };
  for (const Pose2D& p : picture.trajectory) s.trajectory.push_back(toPage(p.x_m, p.y_m));
  placeSceneLabels(s, picture, toPage);
  return s;
}

}  // namespace slamr::render
