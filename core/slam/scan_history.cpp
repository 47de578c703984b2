#include "core/slam/scan_history.h"

#include <algorithm>

namespace slamr {

void ScanHistory::addPose(double time_s, int keyframe_node, const Pose2D& relative) {
  m_poses.emplace_back(time_s, Anchored{keyframe_node, relative});
}

void ScanHistory::addIntegrated(int keyframe_node, const Pose2D& relative, const ScanPoints& points) {
  Integrated scan{Anchored{keyframe_node, relative}, points.laser_offset, {}};
  scan.rays.reserve(points.rays.size());  // exact size: the map update needs the rays only, not the hits
  for (const ScanRay& ray : points.rays) {
    scan.rays.push_back({ray.bearing_rad, ray.hit ? ray.range_m : -ray.range_m});
  }
  m_integrated.push_back(std::move(scan));
}

std::size_t ScanHistory::dropIntegrated(int keyframe_node) {
  const auto by_node = [](const Integrated& s, int node) { return s.anchor.keyframe_node < node; };
  const auto first = std::lower_bound(m_integrated.begin(), m_integrated.end(), keyframe_node, by_node);
  auto last = first;
  while (last != m_integrated.end() && last->anchor.keyframe_node == keyframe_node) ++last;
  const auto count = static_cast<std::size_t>(last - first);
  m_integrated.erase(first, last);
  return count;
}

std::size_t ScanHistory::storedRays() const {
  std::size_t rays = 0;
  for (const Integrated& scan : m_integrated) rays += scan.rays.capacity();
  return rays;
}

Pose2D ScanHistory::resolve(const PoseGraph& graph, const Anchored& a) {
  return a.keyframe_node < 0 ? a.relative : graph.node(a.keyframe_node) * a.relative;
}

std::vector<std::pair<double, Pose2D>> ScanHistory::trajectory(const PoseGraph& graph) const {
  std::vector<std::pair<double, Pose2D>> out;
  out.reserve(m_poses.size());
  for (const auto& [time_s, anchored] : m_poses) out.emplace_back(time_s, resolve(graph, anchored));
  return out;
}

OccupancyGrid ScanHistory::rebuild(const PoseGraph& graph, double resolution_m, double initial_size_m,
                                   double centre_x_m, double centre_y_m, const MapUpdateOptions& options) const {
  OccupancyGrid grid(resolution_m, initial_size_m, centre_x_m, centre_y_m);
  ScanPoints points;  // one unpacking buffer for the whole rebuild
  for (const Integrated& scan : m_integrated) {
    points.laser_offset = scan.laser_offset;
    points.rays.clear();
    for (const PackedRay& ray : scan.rays) {
      const bool hit = ray.signed_range_m > 0.0f;
      points.rays.push_back({ray.bearing_rad, hit ? ray.signed_range_m : -ray.signed_range_m, hit});
    }
    integrateScan(grid, resolve(graph, scan.anchor), points, options);
  }
  return grid;
}

}  // namespace slamr
