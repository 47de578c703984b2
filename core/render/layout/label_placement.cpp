#include "core/render/layout/label_placement.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slamr::render {

namespace {

struct Candidate {
  BoxPx box;
  bool leader = false;
};

// Beside the marker, in the order map makers prefer: right, upper right, lower right, left, ..., above, below.
void addAdjacent(const LabelRequest& l, double d, std::vector<Candidate>& out) {
  const double ax = l.anchor_x_px, ay = l.anchor_y_px, w = l.width_px, h = l.height_px, diag = 0.7 * d;
  const BoxPx spots[] = {
      {ax + d, ay - 0.5 * h, w, h},         {ax + diag, ay - diag - h, w, h}, {ax + diag, ay + diag, w, h},
      {ax - d - w, ay - 0.5 * h, w, h},     {ax - diag - w, ay - diag - h, w, h}, {ax - diag - w, ay + diag, w, h},
      {ax - 0.5 * w, ay - d - h, w, h},     {ax - 0.5 * w, ay + d, w, h}};
  for (const BoxPx& b : spots) out.push_back({b, false});
}

// Ring k: box centres on an ellipse that clears the box's half sizes plus k steps, sampled more densely
// farther out so the spacing between candidates stays about one label height.
void addRing(const LabelRequest& l, double d, double step, int k, std::vector<Candidate>& out) {
  const int samples = 8 + 4 * k;
  const double rx = 0.5 * l.width_px + d + k * step, ry = 0.5 * l.height_px + d + k * step;
  for (int j = 0; j < samples; ++j) {
    const double a = 2.0 * std::numbers::pi * j / samples;
    const double cx = l.anchor_x_px + std::cos(a) * rx, cy = l.anchor_y_px - std::sin(a) * ry;
    out.push_back({{cx - 0.5 * l.width_px, cy - 0.5 * l.height_px, l.width_px, l.height_px}, true});
  }
}

std::vector<Candidate> candidatesFor(const LabelRequest& l, const PlacementOptions& o) {
  std::vector<Candidate> out;
  const double d = o.marker_radius_px + o.gap_px;
  addAdjacent(l, d, out);
  for (int k = 1; k <= o.max_rings; ++k) addRing(l, d, l.height_px + o.gap_px, k, out);
  return out;
}

double overlapWith(const BoxPx& box, const std::vector<BoxPx>& taken) {
  double area = 0.0;
  for (const BoxPx& t : taken) area += box.overlapArea(t);
  return area;
}

// Moves box inside area where it is small enough to fit.
BoxPx clampInto(BoxPx box, const BoxPx& area) {
  box.x = std::clamp(box.x, area.x, std::max(area.x, area.right() - box.w));
  box.y = std::clamp(box.y, area.y, std::max(area.y, area.bottom() - box.h));
  return box;
}

PlacedLabel placeOne(const LabelRequest& l, const BoxPx& area, const std::vector<BoxPx>& taken,
                     const PlacementOptions& o) {
  const std::vector<Candidate> candidates = candidatesFor(l, o);
  const Candidate* best = nullptr;
  double best_overlap = 0.0;
  for (const Candidate& c : candidates) {
    if (!area.contains(c.box)) continue;
    const double overlap = overlapWith(c.box, taken);
    if (overlap == 0.0) return {c.box, c.leader, true};
    if (!best || overlap < best_overlap) best = &c, best_overlap = overlap;
  }
  if (best) return {best->box, best->leader, false};
  // Nothing lies inside the area (a label wider than the picture): keep it beside its marker, pushed in.
  return {clampInto(candidates.front().box, area), true, false};
}

}  // namespace

std::vector<PlacedLabel> placeLabels(const std::vector<LabelRequest>& labels, const BoxPx& area,
                                     const std::vector<BoxPx>& obstacles, const PlacementOptions& options) {
  std::vector<BoxPx> taken = obstacles;
  const double r = options.marker_radius_px;
  for (const LabelRequest& l : labels) taken.push_back({l.anchor_x_px - r, l.anchor_y_px - r, 2 * r, 2 * r});
  std::vector<PlacedLabel> placed;
  placed.reserve(labels.size());
  for (const LabelRequest& l : labels) {
    placed.push_back(placeOne(l, area, taken, options));
    taken.push_back(placed.back().box);
  }
  return placed;
}

void nearestPointOnBox(const BoxPx& box, double x, double y, double& out_x, double& out_y) {
  out_x = std::clamp(x, box.x, box.right());
  out_y = std::clamp(y, box.y, box.bottom());
}

}  // namespace slamr::render
