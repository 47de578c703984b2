#include "core/render/layout/page_layout.h"

#include <algorithm>
#include <cmath>

namespace slamr::render {

namespace {

// Up to whole pixels, but a hair over (a size computed back from a scale) is rounding, not a pixel more.
int wholePixels(double px) { return int(std::ceil(px - 1e-6)); }

}  // namespace

PageBands stackBands(double body_w_px, double body_h_px, double title_h_px, double legend_h_px,
                     double legend_min_w_px, double pad_px) {
  PageBands page;
  const double inner_w = std::max(body_w_px, legend_min_w_px);
  page.width_px = wholePixels(inner_w + 2 * pad_px);
  double y = pad_px;
  page.title = {pad_px, y, inner_w, title_h_px};
  y += title_h_px + (title_h_px > 0 ? pad_px : 0.0);
  // A body narrower than the legend is centred over it.
  page.body = {pad_px + 0.5 * (inner_w - body_w_px), y, body_w_px, body_h_px};
  y += body_h_px + pad_px;
  page.legend = {pad_px, y, inner_w, legend_h_px};
  y += legend_h_px + (legend_h_px > 0 ? pad_px : 0.0);
  page.height_px = wholePixels(y);
  return page;
}

int pxPerCell(int long_side_cells, int target_px, int max_px_per_cell) {
  if (long_side_cells <= 0) return 1;
  return std::clamp(target_px / long_side_cells, 1, std::max(1, max_px_per_cell));
}

WorldFrame fitWorldBox(double min_x_m, double min_y_m, double max_x_m, double max_y_m, const BoxPx& area,
                       double min_span_m) {
  const double span_x = std::max(max_x_m - min_x_m, min_span_m), span_y = std::max(max_y_m - min_y_m, min_span_m);
  WorldFrame f;
  f.px_per_m = std::min(area.w / span_x, area.h / span_y);
  // Centre the content: the spare room on the looser axis is split evenly.
  const double cx = 0.5 * (min_x_m + max_x_m), cy = 0.5 * (min_y_m + max_y_m);
  f.min_x_m = cx - 0.5 * area.w / f.px_per_m;
  f.min_y_m = cy - 0.5 * area.h / f.px_per_m;
  f.left_px = area.x;
  f.bottom_px = area.bottom();
  return f;
}

}  // namespace slamr::render
