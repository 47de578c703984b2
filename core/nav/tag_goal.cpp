#include "core/nav/tag_goal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace slamr::nav {
namespace {

std::string where(double x_m, double y_m) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "(%.2f, %.2f)", x_m, y_m);
  return buffer;
}

// The distance from the centre to the object's outer surface along the bearing: the end of the first run of
// occupied cells (unknown cells inside it are the object's unseen interior), so a wall behind a gap is not
// taken for the object. 0 when the ray meets nothing occupied within the search radius (the estimate lies off
// the object on that side).
double surfaceDistance_m(const CostMap& map, double cx, double cy, double bearing_rad, double max_radius_m) {
  const double step = 0.5 * map.resolution_m();
  double surface = 0.0;
  bool seen_occupied = false;
  for (double d = 0.0; d <= max_radius_m; d += step) {
    const CellClass c = map.classAt(cx + d * std::cos(bearing_rad), cy + d * std::sin(bearing_rad));
    if (c == CellClass::Occupied) {
      seen_occupied = true;
      surface = d;
    } else if (c == CellClass::Free && seen_occupied) {
      break;
    }
  }
  return surface;
}

// Whether the stretch from the surface out to the standoff point is known ground (free, or the object itself):
// a standoff point beyond unknown space or beyond another obstacle is not on this object's free side.
bool openStretch(const CostMap& map, double cx, double cy, double bearing_rad, double from_m, double to_m) {
  const double step = 0.5 * map.resolution_m();
  for (double d = from_m + step; d <= to_m; d += step)
    if (map.classAt(cx + d * std::cos(bearing_rad), cy + d * std::sin(bearing_rad)) != CellClass::Free) return false;
  return true;
}

// The robot's centre on this bearing, or none when it cannot stand there.
std::optional<double> standoffOnBearing(const CostMap& map, double cx, double cy, double bearing_rad,
                                        const TagGoalOptions& options) {
  const double surface = surfaceDistance_m(map, cx, cy, bearing_rad, options.max_object_radius_m);
  for (double extra = 0.0; extra <= options.standoff_slack_m + 1e-9; extra += map.resolution_m()) {
    const double d = surface + options.standoff_m + extra;
    const double x = cx + d * std::cos(bearing_rad), y = cy + d * std::sin(bearing_rad);
    if (!openStretch(map, cx, cy, bearing_rad, surface, d)) return std::nullopt;
    // A buffer beyond the inflation: as the map sharpens, a point on its very edge turns lethal.
    const double needed_m = map.options().robot_radius_m + map.options().inflation_margin_m + options.clearance_buffer_m;
    if (map.traversableAt(x, y) && map.clearanceAt_m(x, y) >= needed_m) return d;
  }
  return std::nullopt;
}

// How far the free space goes on along the bearing past the standoff point, up to cap_m.
double freeView_m(const CostMap& map, double cx, double cy, double bearing_rad, double from_m, double cap_m) {
  const double step = 0.5 * map.resolution_m();
  double d = 0.0;
  for (; d < cap_m; d += step)
    if (map.classAt(cx + (from_m + d) * std::cos(bearing_rad), cy + (from_m + d) * std::sin(bearing_rad)) != CellClass::Free)
      break;
  return std::min(d, cap_m);
}

// The widest run of consecutive valid bearings (wrapping round), as its first index and length.
std::pair<int, int> widestRun(const std::vector<bool>& valid) {
  const int n = static_cast<int>(valid.size());
  int best_start = -1, best_length = 0;
  for (int start = 0; start < n; ++start) {
    if (!valid[static_cast<std::size_t>(start)] || valid[static_cast<std::size_t>((start + n - 1) % n)]) continue;
    int length = 0;
    while (length < n && valid[static_cast<std::size_t>((start + length) % n)]) ++length;
    if (length > best_length) best_start = start, best_length = length;
  }
  if (best_start < 0 && n > 0 && valid[0]) return {0, n};  // every bearing is open
  return {best_start, best_length};
}

// The approach from an assumed object centre, or none when no side of it can be stood on.
std::optional<Pose2D> approachFrom(const CostMap& map, double cx, double cy, const Pose2D* robot,
                                   const TagGoalOptions& options) {
  const int n = std::max(options.bearings, 4);
  std::vector<bool> valid(static_cast<std::size_t>(n));
  std::vector<double> distance(static_cast<std::size_t>(n), 0.0), surface(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    const double bearing = 2.0 * std::numbers::pi * i / n;
    surface[static_cast<std::size_t>(i)] = surfaceDistance_m(map, cx, cy, bearing, options.max_object_radius_m);
    if (const auto d = standoffOnBearing(map, cx, cy, bearing, options)) {
      valid[static_cast<std::size_t>(i)] = true;
      distance[static_cast<std::size_t>(i)] = *d;
    }
  }
  const auto [start, length] = widestRun(valid);
  if (length == 0) return std::nullopt;
  // Within that side: the bearing that looks out into the open room (a long free view past the standoff
  // point, where a robot driving by reads the tag), square to a face rather than at a corner (the surface is
  // nearest the centre there), then the one nearest the robot (a round object is the same all round).
  int best = (start + length / 2) % n;
  double best_score = -1e300;
  for (int k = 0; k < length; ++k) {
    const int i = (start + k) % n;
    const double bearing_i = 2.0 * std::numbers::pi * i / n;
    const double d_i = distance[static_cast<std::size_t>(i)];
    const double view_m = freeView_m(map, cx, cy, bearing_i, d_i, options.view_cap_m);
    const double from_robot_m =
        robot ? std::hypot(cx + d_i * std::cos(bearing_i) - robot->x_m, cy + d_i * std::sin(bearing_i) - robot->y_m)
              : 0.0;
    const double score = view_m - options.corner_penalty * surface[static_cast<std::size_t>(i)] -
                         options.robot_distance_weight * from_robot_m - 1e-4 * std::abs(k - length / 2);
    if (score > best_score) best_score = score, best = i;
  }
  const double bearing = 2.0 * std::numbers::pi * best / n;
  const double d = distance[static_cast<std::size_t>(best)];
  return Pose2D{cx + d * std::cos(bearing), cy + d * std::sin(bearing), normalizeAngle(bearing + std::numbers::pi)};
}

// The occupied cell nearest the tag within radius_m, if any.
std::optional<std::pair<int, int>> nearestOccupied(const CostMap& map, int col, int row, double radius_m) {
  const int reach = static_cast<int>(std::ceil(radius_m / map.resolution_m()));
  std::optional<std::pair<int, int>> best;
  double best_d = 1e300;
  for (int r = row - reach; r <= row + reach; ++r)
    for (int c = col - reach; c <= col + reach; ++c) {
      const double d = std::hypot(c - col, r - row);
      if (d <= reach && d < best_d && map.contains(c, r) && map.cellClass(c, r) == CellClass::Occupied)
        best = {c, r}, best_d = d;
    }
  return best;
}

// The obstacle blob that holds seed: its occupied cells 8-connected to it within extent_m of it.
std::vector<std::pair<int, int>> blobAround(const CostMap& map, std::pair<int, int> seed, double extent_m) {
  const int reach = static_cast<int>(std::ceil(extent_m / map.resolution_m()));
  std::vector<std::pair<int, int>> open{seed}, blob;
  std::set<std::pair<int, int>> seen{seed};
  while (!open.empty()) {
    const auto [c, r] = open.back();
    open.pop_back();
    blob.push_back({c, r});
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int nc = c + dc, nr = r + dr;
        if (!map.contains(nc, nr) || std::hypot(nc - seed.first, nr - seed.second) > reach) continue;
        if (map.cellClass(nc, nr) != CellClass::Occupied || !seen.insert({nc, nr}).second) continue;
        open.push_back({nc, nr});
      }
  }
  return blob;
}

std::pair<double, double> centroid(const CostMap& map, const std::vector<std::pair<int, int>>& cells) {
  double x = 0.0, y = 0.0;
  for (const auto& [c, r] : cells) {
    double cx = 0.0, cy = 0.0;
    map.cellCentre(c, r, cx, cy);
    x += cx / static_cast<double>(cells.size());
    y += cy / static_cast<double>(cells.size());
  }
  return {x, y};
}

// The landmark can lie well off its object (behind the wall the object stands against, or beyond its face in
// unknown space), so that no ray from it finds a side to stand on. Then the object is looked for in the obstacle
// blob nearest the landmark: from the blob's centre, then from its cells, nearest the landmark first. Only that
// blob: a box shut in a closet must not send the robot to the closet's outside.
std::optional<Pose2D> approachNearby(const CostMap& map, int col, int row, const Pose2D* robot,
                                     const TagGoalOptions& options) {
  const auto seed = nearestOccupied(map, col, row, options.object_search_radius_m);
  if (!seed) return std::nullopt;
  std::vector<std::pair<int, int>> blob = blobAround(map, *seed, options.max_object_radius_m);
  const auto [bx, by] = centroid(map, blob);
  if (auto pose = approachFrom(map, bx, by, robot, options)) return pose;
  const auto d2 = [&](const std::pair<int, int>& a) {
    return (a.first - col) * (a.first - col) + (a.second - row) * (a.second - row);
  };
  std::stable_sort(blob.begin(), blob.end(), [&](const auto& a, const auto& b) { return d2(a) < d2(b); });
  std::vector<std::pair<double, double>> tried;
  for (const auto& [c, r] : blob) {
    if (static_cast<int>(tried.size()) >= options.nearby_candidates) break;
    double x = 0.0, y = 0.0;
    map.cellCentre(c, r, x, y);
    bool near_tried = false;
    for (const auto& [tx, ty] : tried)
      near_tried = near_tried || std::hypot(x - tx, y - ty) < options.candidate_spacing_m;
    if (near_tried) continue;
    tried.push_back({x, y});
    if (auto pose = approachFrom(map, x, y, robot, options)) return pose;
  }
  return std::nullopt;
}

}  // namespace

Result<Pose2D> tagApproachPose(const CostMap& map, double tag_x_m, double tag_y_m, const Pose2D* robot,
                               const TagGoalOptions& options) {
  int col = 0, row = 0;
  if (!map.worldToCell(tag_x_m, tag_y_m, col, row))
    return makeError("tag goal: the tag at " + where(tag_x_m, tag_y_m) + " lies outside the map");
  if (auto pose = approachFrom(map, tag_x_m, tag_y_m, robot, options)) return *pose;
  if (auto pose = approachNearby(map, col, row, robot, options)) return *pose;
  return makeError("tag goal: no free side to stand on beside the tagged object at " + where(tag_x_m, tag_y_m));
}

}  // namespace slamr::nav
