#include "core/slam/tag_edges.h"

#include <cmath>

namespace slamr {

PoseGraphEdge tagRereadEdge(const TagSighting& first, const TagSighting& again, double relative_heading_rad,
                            const TagEdgeOptions& options) {
  // z ⊕ tag_again = tag_first with z's heading fixed: z's translation follows.
  const double c = std::cos(relative_heading_rad), s = std::sin(relative_heading_rad);
  PoseGraphEdge edge;
  edge.from = first.node;
  edge.to = again.node;
  edge.measurement = {first.x_m - (c * again.x_m - s * again.y_m), first.y_m - (s * again.x_m + c * again.y_m),
                      relative_heading_rad};
  // The residual is a small motion δ of `to` in its own frame; it moves the tag (seen from `to`) by
  // H·δ = (δx − δθ·y, δy + δθ·x). Only that displacement is measured, with the spread of two reads.
  Eigen::Matrix<double, 2, 3> h;
  h << 1.0, 0.0, -again.y_m, 0.0, 1.0, again.x_m;
  const double position_var = 2.0 * options.read_sigma_m * options.read_sigma_m;
  edge.information = h.transpose() * h / position_var;
  edge.information(2, 2) += 1.0 / (options.heading_sigma_rad * options.heading_sigma_rad);
  edge.kind = EdgeKind::kTagReread;
  return edge;
}

std::optional<PoseGraphEdge> TagEdgeBuilder::observe(const TagRead& read, const PoseGraph& graph, int node,
                                                     const Pose2D& tag_world, double path_m) {
  if (node < 0 || node >= graph.nodeCount()) return std::nullopt;
  const Pose2D in_node = relativePose(graph.node(node), tag_world);
  const TagSighting here{node, in_node.x_m, in_node.y_m};
  const auto it = m_first.find(read.tag_id);
  if (it == m_first.end()) {
    m_first.emplace(read.tag_id, FirstRead{here, path_m});
    return std::nullopt;
  }
  // A tag still in the field tells nothing new; only a return after a journey carries drift to correct.
  const FirstRead& first = it->second;
  if (read.reread || node == first.sighting.node || path_m - first.path_m < m_options.min_travel_m) {
    return std::nullopt;
  }
  const Pose2D& a = graph.node(first.sighting.node);
  const Pose2D first_world = a * Pose2D{first.sighting.x_m, first.sighting.y_m, 0.0};
  const double innovation_m = std::hypot(first_world.x_m - tag_world.x_m, first_world.y_m - tag_world.y_m);
  if (innovation_m > m_options.max_innovation_m) {
    ++m_rejected;
    return std::nullopt;
  }
  ++m_edges_made;
  TagEdgeOptions weighting = m_options;
  const double pair_sigma_m = std::sqrt(2.0) * m_options.read_sigma_m;
  if (innovation_m < m_options.confirm_within_sigmas * pair_sigma_m) {
    weighting.read_sigma_m *= m_options.confirm_sigma_scale;
    ++m_confirming;
  }
  return tagRereadEdge(first.sighting, here, relativePose(a, graph.node(node)).heading_rad, weighting);
}

void TagEdgeBuilder::restartAt(const TagRead& read, const PoseGraph& graph, int node, const Pose2D& tag_world,
                               double path_m) {
  m_first.erase(read.tag_id);
  if (node < 0 || node >= graph.nodeCount()) return;
  const Pose2D in_node = relativePose(graph.node(node), tag_world);
  m_first.emplace(read.tag_id, FirstRead{{node, in_node.x_m, in_node.y_m}, path_m});
}

}  // namespace slamr
