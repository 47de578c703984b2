#include "core/slam/loop_closure_report.h"

#include <cmath>
#include <unordered_map>

namespace slamr {
namespace {

bool within(double dx_m, double dy_m, double dheading_rad, const LoopClosureTolerance& tolerance) {
  return std::hypot(dx_m, dy_m) <= tolerance.translation_m &&
         std::abs(normalizeAngle(dheading_rad)) <= tolerance.rotation_rad;
}

// Whether the edge's measured relative pose matches the truth, both expressed in the `from` frame.
bool matchesTruth(const PoseGraphEdge& edge, const Pose2D& truth_from, const Pose2D& truth_to,
                  const LoopClosureTolerance& tolerance) {
  const Pose2D truth_relative = truth_from.inverse() * truth_to;
  return within(edge.measurement.x_m - truth_relative.x_m, edge.measurement.y_m - truth_relative.y_m,
                edge.measurement.heading_rad - truth_relative.heading_rad, tolerance);
}

}  // namespace

LoopClosureReport reportLoopClosures(const PoseGraph& graph, const std::vector<Keyframe>& keyframes,
                             const LoopClosureTolerance& tolerance, const TruthAt& truth) {
  std::unordered_map<int, double> node_time_s;
  for (const Keyframe& k : keyframes) node_time_s[k.node] = k.time_s;
  LoopClosureReport report;
  for (const PoseGraphEdge& edge : graph.edges()) {
    if (edge.kind != EdgeKind::kLoopClosure) continue;
    ++report.accepted;
    const Eigen::Vector3d r = graph.residual(edge);
    if (within(r.x(), r.y(), r.z(), tolerance)) ++report.consistent;
    if (!truth) continue;
    const auto from_time = node_time_s.find(edge.from), to_time = node_time_s.find(edge.to);
    if (from_time == node_time_s.end() || to_time == node_time_s.end()) continue;
    const auto truth_from = truth(from_time->second), truth_to = truth(to_time->second);
    if (!truth_from || !truth_to) continue;
    ++report.truth_checked;
    if (matchesTruth(edge, *truth_from, *truth_to, tolerance)) ++report.truth_correct;
  }
  return report;
}

}  // namespace slamr
