#include "core/slam/history_pruning.h"

#include <cmath>

namespace slamr {

int HistoryPruner::coveringCount(const std::vector<Keyframe>& keyframes, const PoseGraph& graph,
                                 int candidate) const {
  const Keyframe& kf = keyframes[static_cast<std::size_t>(candidate)];
  const Pose2D& here = graph.node(kf.node);
  const double r2 = m_options.radius_m * m_options.radius_m;
  int count = 0;
  double last_counted_travel_m = -1e300;
  // Retained keyframes are bounded by the area covered, so a linear scan stays cheap; it runs once per keyframe.
  for (const int k : m_retained) {
    const Keyframe& old = keyframes[static_cast<std::size_t>(k)];
    if (kf.travel_m - old.travel_m < m_options.min_travel_gap_m) break;  // retained are in travel order
    // Neighbours of one pass lie within a few keyframes of each other: count each pass once.
    if (old.travel_m - last_counted_travel_m < m_options.min_travel_gap_m) continue;
    const Pose2D& there = graph.node(old.node);
    const double dx = there.x_m - here.x_m, dy = there.y_m - here.y_m;
    if (dx * dx + dy * dy > r2) continue;
    if (std::abs(normalizeAngle(there.heading_rad - here.heading_rad)) > m_options.heading_rad) continue;
    last_counted_travel_m = old.travel_m;
    if (++count >= m_options.max_covering) break;
  }
  return count;
}

std::vector<int> HistoryPruner::update(const std::vector<Keyframe>& keyframes, const PoseGraph& graph) {
  std::vector<int> dropped;
  if (keyframes.empty()) return dropped;
  const double now_travel_m = keyframes.back().travel_m;
  while (m_next < static_cast<int>(keyframes.size()) &&
         now_travel_m - keyframes[static_cast<std::size_t>(m_next)].travel_m >= m_options.settle_travel_m) {
    const int k = m_next++;
    if (m_options.enabled && m_options.max_covering > 0 &&
        coveringCount(keyframes, graph, k) >= m_options.max_covering) {
      dropped.push_back(k);
    } else {
      m_retained.push_back(k);
    }
  }
  return dropped;
}

}  // namespace slamr
