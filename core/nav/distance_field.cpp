#include "core/nav/distance_field.h"

#include <cmath>
#include <numbers>

namespace slamr::nav {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr float kStep[8] = {1.0f, 1.0f, 1.0f, 1.0f, static_cast<float>(std::numbers::sqrt2), static_cast<float>(std::numbers::sqrt2),
                            static_cast<float>(std::numbers::sqrt2), static_cast<float>(std::numbers::sqrt2)};
constexpr float kBucketsPerCell = 2.0f;  // half a cell: narrower than the shortest step

class Dial {
 public:
  void push(float d, int index) {
    const auto b = static_cast<std::size_t>(d * kBucketsPerCell);
    if (b >= m_buckets.size()) m_buckets.resize(b + 1024);
    m_buckets[b].push_back(index);
  }
  std::vector<std::vector<int>>& buckets() { return m_buckets; }

 private:
  std::vector<std::vector<int>> m_buckets;
};

// Seeds: the start cell, or when it is not traversable the traversable cells of the escape disc at their
// straight-line distance.
void seed(const CostMap& map, int sc, int sr, double escape_radius_m, DistanceField& field, Dial& dial) {
  const auto at = [&](int c, int r) { return static_cast<std::size_t>(r) * static_cast<std::size_t>(map.width()) + static_cast<std::size_t>(c); };
  if (map.traversable(sc, sr)) {
    field.distance_cells[at(sc, sr)] = 0.0f;
    dial.push(0.0f, static_cast<int>(at(sc, sr)));
    return;
  }
  const int reach = static_cast<int>(std::ceil(escape_radius_m / map.resolution_m()));
  for (int r = sr - reach; r <= sr + reach; ++r)
    for (int c = sc - reach; c <= sc + reach; ++c) {
      const auto d = static_cast<float>(std::hypot(c - sc, r - sr));
      if (d > static_cast<float>(reach) || !map.traversable(c, r)) continue;
      field.distance_cells[at(c, r)] = d;
      dial.push(d, static_cast<int>(at(c, r)));
    }
}

}  // namespace

DistanceField pathDistances(const CostMap& map, double x_m, double y_m, double escape_radius_m) {
  DistanceField field;
  field.width = map.width();
  field.height = map.height();
  field.resolution_m = map.resolution_m();
  field.distance_cells.assign(static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height()),
                              DistanceField::kUnreached);
  int sc = 0, sr = 0;
  if (!map.worldToCell(x_m, y_m, sc, sr)) return field;
  Dial dial;
  seed(map, sc, sr, escape_radius_m, field, dial);
  auto& buckets = dial.buckets();
  for (std::size_t b = 0; b < buckets.size(); ++b) {
    for (std::size_t k = 0; k < buckets[b].size(); ++k) {
      const int i = buckets[b][k];
      const float d = field.distance_cells[static_cast<std::size_t>(i)];
      if (static_cast<std::size_t>(d * kBucketsPerCell) != b) continue;  // stale: improved since
      const int col = i % map.width(), row = i / map.width();
      for (int dir = 0; dir < 8; ++dir) {
        const int nc = col + kDx[dir], nr = row + kDy[dir];
        if (!map.traversable(nc, nr)) continue;
        if (dir >= 4 && (!map.traversable(col + kDx[dir], row) || !map.traversable(col, row + kDy[dir]))) continue;
        const std::size_t n = map.index(nc, nr);
        const float nd = d + kStep[dir];
        if (nd < field.distance_cells[n]) {
          field.distance_cells[n] = nd;
          dial.push(nd, static_cast<int>(n));
        }
      }
    }
    buckets[b].clear();
  }
  return field;
}

}  // namespace slamr::nav
