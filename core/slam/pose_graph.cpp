#include "core/slam/pose_graph.h"

#include <Eigen/Sparse>
#include <cmath>

#include "core/slam/pattern_reusing_solver.h"

namespace slamr {

namespace {

// Prior that pins node 0; large against any edge information so the frame cannot move.
constexpr double kAnchorInformation = 1e9;

Eigen::Vector3d edgeResidual(const Pose2D& xi, const Pose2D& xj, const Pose2D& z) {
  const Pose2D e = relativePose(z, relativePose(xi, xj));
  return {e.x_m, e.y_m, e.heading_rad};
}

bool isRobust(const PoseGraphEdge& edge, const PoseGraphOptions& options) {
  return options.kernel != RobustKernel::kNone &&
         (edge.kind != EdgeKind::kSequential || options.robust_sequential);
}

// rho(chi²) and its derivative (the IRLS weight) for the chosen kernel; c is in sqrt(chi²) units.
double rho(double chi2, RobustKernel kernel, double c) {
  switch (kernel) {
    case RobustKernel::kHuber: {
      const double r = std::sqrt(chi2);
      return r <= c ? chi2 : 2.0 * c * r - c * c;
    }
    case RobustKernel::kCauchy: return c * c * std::log1p(chi2 / (c * c));
    case RobustKernel::kNone: break;
  }
  return chi2;
}

double rhoWeight(double chi2, RobustKernel kernel, double c) {
  switch (kernel) {
    case RobustKernel::kHuber: {
      const double r = std::sqrt(chi2);
      return r <= c ? 1.0 : c / r;
    }
    case RobustKernel::kCauchy: return 1.0 / (1.0 + chi2 / (c * c));
    case RobustKernel::kNone: break;
  }
  return 1.0;
}

void addBlock(std::vector<Eigen::Triplet<double>>& triplets, int row_node, int col_node, const Eigen::Matrix3d& m) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) triplets.emplace_back(3 * row_node + r, 3 * col_node + c, m(r, c));
  }
}

}  // namespace

int PoseGraph::addNode(const Pose2D& pose) {
  m_nodes.push_back(pose);
  return nodeCount() - 1;
}

void PoseGraph::addEdge(const PoseGraphEdge& edge) { m_edges.push_back(edge); }

Eigen::Vector3d PoseGraph::residual(const PoseGraphEdge& edge) const {
  return edgeResidual(node(edge.from), node(edge.to), edge.measurement);
}

double PoseGraph::robustWeight(const PoseGraphEdge& edge, const PoseGraphOptions& options) const {
  if (!isRobust(edge, options)) return 1.0;
  const Eigen::Vector3d e = residual(edge);
  return rhoWeight(e.dot(edge.information * e), options.kernel, options.kernel_width);
}

double PoseGraph::cost(const std::vector<Pose2D>& nodes, const PoseGraphOptions& options) const {
  double total = 0.0;
  for (const PoseGraphEdge& edge : m_edges) {
    const Eigen::Vector3d e = edgeResidual(nodes[static_cast<std::size_t>(edge.from)],
                                           nodes[static_cast<std::size_t>(edge.to)], edge.measurement);
    const double chi2 = e.dot(edge.information * e);
    total += isRobust(edge, options) ? rho(chi2, options.kernel, options.kernel_width) : chi2;
  }
  return total;
}

OptimizeReport PoseGraph::optimize(const PoseGraphOptions& options) {
  OptimizeReport report;
  const int n = nodeCount();
  report.initial_cost = report.final_cost = cost(m_nodes, options);
  if (n < 2 || m_edges.empty()) {
    report.solved = true;
    return report;
  }
  PatternReusingSolver solver;
  std::vector<Eigen::Triplet<double>>& triplets = m_triplets;
  double lambda = 1e-6;  // Levenberg damping, raised when a step increases the cost
  for (int iter = 0; iter < options.max_iterations; ++iter) {
    triplets.clear();
    triplets.reserve(m_edges.size() * 36 + static_cast<std::size_t>(n) * 3 + 3);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * n);
    for (const PoseGraphEdge& edge : m_edges) {
      const Pose2D& xi = node(edge.from);
      const Pose2D& xj = node(edge.to);
      const Eigen::Vector3d e = edgeResidual(xi, xj, edge.measurement);
      double w = 1.0;
      if (isRobust(edge, options)) {
        w = rhoWeight(e.dot(edge.information * e), options.kernel, options.kernel_width);
      }
      // Analytic Jacobians of e = t2v(Z⁻¹ · Xi⁻¹ · Xj) (Grisetti et al., "A tutorial on graph-based SLAM").
      const double ci = std::cos(xi.heading_rad), si = std::sin(xi.heading_rad);
      const double cz = std::cos(edge.measurement.heading_rad), sz = std::sin(edge.measurement.heading_rad);
      Eigen::Matrix2d rz_t;
      rz_t << cz, sz, -sz, cz;
      Eigen::Matrix2d ri_t;
      ri_t << ci, si, -si, ci;
      Eigen::Matrix2d dri_t;
      dri_t << -si, ci, -ci, -si;
      const Eigen::Vector2d dt(xj.x_m - xi.x_m, xj.y_m - xi.y_m);
      Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
      Eigen::Matrix3d bj = Eigen::Matrix3d::Zero();
      a.topLeftCorner<2, 2>() = -rz_t * ri_t;
      a.topRightCorner<2, 1>() = rz_t * dri_t * dt;
      a(2, 2) = -1.0;
      bj.topLeftCorner<2, 2>() = rz_t * ri_t;
      bj(2, 2) = 1.0;
      const Eigen::Matrix3d omega = w * edge.information;
      addBlock(triplets, edge.from, edge.from, a.transpose() * omega * a);
      addBlock(triplets, edge.from, edge.to, a.transpose() * omega * bj);
      addBlock(triplets, edge.to, edge.from, bj.transpose() * omega * a);
      addBlock(triplets, edge.to, edge.to, bj.transpose() * omega * bj);
      b.segment<3>(3 * edge.from) += a.transpose() * omega * e;
      b.segment<3>(3 * edge.to) += bj.transpose() * omega * e;
    }
    for (int k = 0; k < 3; ++k) triplets.emplace_back(k, k, kAnchorInformation);
    Eigen::SparseMatrix<double> h(3 * n, 3 * n);
    h.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::VectorXd diagonal = h.diagonal();

    bool improved = false;
    for (int attempt = 0; attempt < 6 && !improved; ++attempt) {
      Eigen::SparseMatrix<double> damped = h;
      for (int k = 0; k < 3 * n; ++k) damped.coeffRef(k, k) += lambda * (diagonal[k] + 1e-9);
      if (!solver.factorize(damped)) return report;
      const Eigen::VectorXd dx = solver.solve(-b);
      std::vector<Pose2D> candidate = m_nodes;
      for (int k = 0; k < n; ++k) {
        Pose2D& p = candidate[static_cast<std::size_t>(k)];
        p.x_m += dx[3 * k];
        p.y_m += dx[3 * k + 1];
        p.heading_rad = normalizeAngle(p.heading_rad + dx[3 * k + 2]);
      }
      const double c = cost(candidate, options);
      if (std::isfinite(c) && c <= report.final_cost) {
        const double decrease = report.final_cost - c;
        m_nodes = std::move(candidate);
        improved = true;
        lambda = std::max(1e-9, lambda * 0.1);
        const double previous = report.final_cost;
        report.final_cost = c;
        report.iterations = iter + 1;
        if (decrease <= options.min_relative_decrease * previous) {
          report.solved = true;
          return report;
        }
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  report.solved = true;
  return report;
}

}  // namespace slamr
