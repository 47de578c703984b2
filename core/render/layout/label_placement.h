#pragma once
// Where each tag's label goes: greedy, one label at a time, the first free spot among candidate positions
// around its marker (right, upper right, lower right, left, ..., then rings farther out). A label that had to
// leave its marker's side gets a leader line. Boxes are measured by the caller (font metrics), so this is
// plain geometry and testable without a font.
#include <vector>

#include "core/render/layout/box.h"

namespace slamr::render {

struct LabelRequest {
  double anchor_x_px = 0.0;  // the tag's marker
  double anchor_y_px = 0.0;
  double width_px = 0.0;  // the label's box, text plus padding
  double height_px = 0.0;
};

struct PlacementOptions {
  double marker_radius_px = 6.0;  // every marker is kept clear, not only the label's own
  double gap_px = 4.0;            // between a label and its marker, and between rings
  int max_rings = 12;             // rings of candidates beyond the adjacent ones
};

struct PlacedLabel {
  BoxPx box;
  bool leader = false;  // placed away from its marker: draw a line from the marker to the box
  bool clear = true;    // false when no free spot existed and the least-overlapping one was taken
};

// Every box lies inside area when it fits there at all; boxes never overlap one another, the markers or the
// obstacles (a title, a legend) unless clear is false.
std::vector<PlacedLabel> placeLabels(const std::vector<LabelRequest>& labels, const BoxPx& area,
                                     const std::vector<BoxPx>& obstacles, const PlacementOptions& options = {});

// The point of box closest to (x, y): where a leader line ends.
void nearestPointOnBox(const BoxPx& box, double x, double y, double& out_x, double& out_y);

}  // namespace slamr::render
