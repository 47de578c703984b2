#pragma once
// The page both pictures share: a title band on top, the drawing, a legend band below, each kept apart so a
// long path or a crowded map can never run over the title or the legend.
#include "core/render/layout/box.h"

namespace slamr::render {

struct PageBands {
  int width_px = 0;
  int height_px = 0;
  BoxPx title;
  BoxPx body;
  BoxPx legend;
};

// Stacks title, body and legend with pad_px around and between them; the page is as wide as the widest band.
PageBands stackBands(double body_w_px, double body_h_px, double title_h_px, double legend_h_px,
                     double legend_min_w_px, double pad_px);

// Pixels per map cell so the drawing's longer side comes near target_px: nearest-neighbour, whole pixels,
// so cells stay crisp; 1 for maps already larger than the target, at most max_px_per_cell.
int pxPerCell(int long_side_cells, int target_px, int max_px_per_cell);

// World metres to page pixels with one scale for both axes (y up in the world, down on the page).
struct WorldFrame {
  double px_per_m = 1.0;
  double min_x_m = 0.0;  // the world point drawn at (left_px, bottom_px)
  double min_y_m = 0.0;
  double left_px = 0.0;
  double bottom_px = 0.0;
  double toX(double x_m) const { return left_px + (x_m - min_x_m) * px_per_m; }
  double toY(double y_m) const { return bottom_px - (y_m - min_y_m) * px_per_m; }
};

// The largest scale at which [min, max] fits inside area, centred there. A degenerate extent counts as min_span_m.
WorldFrame fitWorldBox(double min_x_m, double min_y_m, double max_x_m, double max_y_m, const BoxPx& area,
                       double min_span_m);

}  // namespace slamr::render
