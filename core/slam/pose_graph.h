#pragma once
// A 2-D pose graph (nodes = keyframe poses, edges = measured relative poses) and its sparse least-squares
// optimiser: Gauss-Newton / Levenberg-Marquardt on SE(2), Eigen SimplicialLDLT, robust kernel on chosen edges
// so that one wrong loop closure cannot pull the whole map apart.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "core/common/pose2d.h"

namespace slamr {

enum class EdgeKind {
  kSequential,   // front end: consecutive keyframes, from scan-to-map matching
  kLoopClosure,  // a keyframe re-observes the map of older keyframes
  kTagReread,    // hook for the RFID issue: the same tag read again ties the two poses
};

enum class RobustKernel { kNone, kHuber, kCauchy };

struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  Pose2D measurement;  // pose of `to` expressed in the frame of `from`
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  // inverse covariance of (x, y, heading)
  EdgeKind kind = EdgeKind::kSequential;
};

struct PoseGraphOptions {
  int max_iterations = 15;
  RobustKernel kernel = RobustKernel::kCauchy;
  double kernel_width = 3.0;         // in units of sqrt(chi²): a residual of this many sigmas gets half weight
  bool robust_sequential = false;    // apply the kernel to front-end edges too (off: they are trusted)
  double min_relative_decrease = 1e-4;  // stop when the cost falls by less than this fraction
};

struct OptimizeReport {
  int iterations = 0;
  double initial_cost = 0.0;  // robust cost before the first step
  double final_cost = 0.0;
  bool solved = false;        // false when the system could not be factorised
};

class PoseGraph {
 public:
  int addNode(const Pose2D& pose);
  void addEdge(const PoseGraphEdge& edge);

  int nodeCount() const { return static_cast<int>(m_nodes.size()); }
  const Pose2D& node(int index) const { return m_nodes[static_cast<std::size_t>(index)]; }
  const std::vector<PoseGraphEdge>& edges() const { return m_edges; }

  // Node 0 is held fixed (it defines the map frame). Deterministic.
  OptimizeReport optimize(const PoseGraphOptions& options);

  // The residual of an edge at the current node values, (x, y, heading) in the measurement's frame.
  Eigen::Vector3d residual(const PoseGraphEdge& edge) const;
  // The robust weight an edge gets at the current node values (1 = fully trusted, → 0 = rejected as an outlier).
  double robustWeight(const PoseGraphEdge& edge, const PoseGraphOptions& options) const;

 private:
  double cost(const std::vector<Pose2D>& nodes, const PoseGraphOptions& options) const;

  std::vector<Pose2D> m_nodes;
  std::vector<PoseGraphEdge> m_edges;
  // optimize()'s assembly buffer (36 entries an edge, megabytes on a large log), kept between calls so its
  // pages stay mapped instead of faulting in again at every optimisation.
  std::vector<Eigen::Triplet<double>> m_triplets;
};

}  // namespace slamr
