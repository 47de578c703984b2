#pragma once
// An axis-aligned box in image pixels (x right, y down), the unit the page layout works in.
namespace slamr::render {

struct BoxPx {
  double x = 0.0;  // left
  double y = 0.0;  // top
  double w = 0.0;
  double h = 0.0;

  double right() const { return x + w; }
  double bottom() const { return y + h; }
  double centreX() const { return x + 0.5 * w; }
  double centreY() const { return y + 0.5 * h; }
  // Touching edges do not overlap, so boxes can be packed edge to edge.
  bool overlaps(const BoxPx& o) const { return x < o.right() && o.x < right() && y < o.bottom() && o.y < bottom(); }
  bool contains(const BoxPx& o) const { return o.x >= x && o.y >= y && o.right() <= right() && o.bottom() <= bottom(); }
  bool containsPoint(double px, double py) const { return px >= x && px <= right() && py >= y && py <= bottom(); }
  double overlapArea(const BoxPx& o) const;
};

inline double BoxPx::overlapArea(const BoxPx& o) const {
  const double ow = (x + w < o.x + o.w ? x + w : o.x + o.w) - (x > o.x ? x : o.x);
  const double oh = (y + h < o.y + o.h ? y + h : o.y + o.h) - (y > o.y ? y : o.y);
  return ow > 0.0 && oh > 0.0 ? ow * oh : 0.0;
}

}  // namespace slamr::render
