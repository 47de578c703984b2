#include "core/slam/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace slamr {
namespace {

// A closed square path of 4 × 10 nodes, 0.5 m apart, turning 90° at each corner.
std::vector<Pose2D> squareLoop() {
  std::vector<Pose2D> truth;
  Pose2D p;
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 10; ++k) {
      truth.push_back(p);
      p = p * Pose2D{0.5, 0.0, k == 9 ? M_PI / 2 : 0.0};
    }
  }
  return truth;
}

Eigen::Matrix3d information(double sigma_xy, double sigma_th) {
  return Eigen::Vector3d(1 / (sigma_xy * sigma_xy), 1 / (sigma_xy * sigma_xy), 1 / (sigma_th * sigma_th))
      .asDiagonal();
}

PoseGraphEdge edgeBetween(const std::vector<Pose2D>& truth, int from, int to, EdgeKind kind) {
  return {from, to, relativePose(truth[static_cast<std::size_t>(from)], truth[static_cast<std::size_t>(to)]),
          information(0.02, 0.01), kind};
}

// Odometry edges that each turn 1° too much: the dead-reckoned chain drifts by metres around the loop.
PoseGraph driftedChain(const std::vector<Pose2D>& truth) {
  PoseGraph graph;
  Pose2D dead_reckoned = truth[0];
  graph.addNode(dead_reckoned);
  for (std::size_t k = 1; k < truth.size(); ++k) {
    PoseGraphEdge e = edgeBetween(truth, static_cast<int>(k - 1), static_cast<int>(k), EdgeKind::kSequential);
    e.measurement.heading_rad += 0.5 * M_PI / 180.0;
    dead_reckoned = dead_reckoned * e.measurement;
    graph.addNode(dead_reckoned);
    graph.addEdge(e);
  }
  return graph;
}

double maxPositionError(const PoseGraph& graph, const std::vector<Pose2D>& truth) {
  double worst = 0.0;
  for (int k = 0; k < graph.nodeCount(); ++k) {
    const Pose2D& t = truth[static_cast<std::size_t>(k)];
    worst = std::max(worst, std::hypot(graph.node(k).x_m - t.x_m, graph.node(k).y_m - t.y_m));
  }
  return worst;
}

TEST(PoseGraph, RecoversAKnownGraphFromAPerturbedStart) {
  const auto truth = squareLoop();
  PoseGraph graph;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    // Start far from the answer (but node 0, the frame, is exact).
    const double wobble = k == 0 ? 0.0 : 0.3 * std::sin(1.7 * static_cast<double>(k));
    graph.addNode({truth[k].x_m + wobble, truth[k].y_m - wobble, truth[k].heading_rad + 0.3 * wobble});
  }
  for (int k = 1; k < static_cast<int>(truth.size()); ++k) {
    graph.addEdge(edgeBetween(truth, k - 1, k, EdgeKind::kSequential));
  }
  graph.addEdge(edgeBetween(truth, static_cast<int>(truth.size()) - 1, 0, EdgeKind::kLoopClosure));
  graph.addEdge(edgeBetween(truth, 5, 25, EdgeKind::kLoopClosure));
  const OptimizeReport report = graph.optimize(PoseGraphOptions{});
  EXPECT_TRUE(report.solved);
  EXPECT_LT(report.final_cost, 1e-6);
  EXPECT_LT(report.final_cost, report.initial_cost);
  EXPECT_LT(maxPositionError(graph, truth), 1e-3);
}

TEST(PoseGraph, LoopClosureRemovesOdometryDrift) {
  const auto truth = squareLoop();
  PoseGraph graph = driftedChain(truth);
  const int last = graph.nodeCount() - 1;
  const double drift_before = maxPositionError(graph, truth);
  EXPECT_GT(drift_before, 1.0);  // meaningful only if the chain is really off
  graph.addEdge(edgeBetween(truth, last, 0, EdgeKind::kLoopClosure));
  graph.optimize(PoseGraphOptions{});
  // The bias is spread over the loop; a 0.5°/edge bias leaves a few centimetres at worst.
  EXPECT_LT(maxPositionError(graph, truth), 0.15);
  const Pose2D& end = graph.node(last);
  const Pose2D& end_truth = truth.back();
  EXPECT_LT(std::hypot(end.x_m - end_truth.x_m, end.y_m - end_truth.y_m), 0.05);
}

// optimize() keeps its assembly buffer between calls: a graph that has optimised before (a larger system, other
// values in the buffer) must step exactly as a fresh graph with the same nodes and edges does.
TEST(PoseGraph, ASecondOptimisationMatchesAFreshGraphBitForBit) {
  const auto truth = squareLoop();
  PoseGraph used = driftedChain(truth);
  used.addEdge(edgeBetween(truth, used.nodeCount() - 1, 0, EdgeKind::kLoopClosure));
  PoseGraphOptions few;
  few.max_iterations = 2;  // stop short of the optimum, so the second call still moves the nodes
  used.optimize(few);
  PoseGraph fresh;
  for (int k = 0; k < used.nodeCount(); ++k) fresh.addNode(used.node(k));
  for (const PoseGraphEdge& e : used.edges()) fresh.addEdge(e);
  used.addEdge(edgeBetween(truth, 5, 25, EdgeKind::kLoopClosure));
  fresh.addEdge(edgeBetween(truth, 5, 25, EdgeKind::kLoopClosure));
  const OptimizeReport a = used.optimize(few);
  const OptimizeReport b = fresh.optimize(few);
  EXPECT_GT(a.iterations, 0);
  EXPECT_EQ(a.final_cost, b.final_cost);
  for (int k = 0; k < used.nodeCount(); ++k) {
    EXPECT_EQ(used.node(k).x_m, fresh.node(k).x_m) << k;
    EXPECT_EQ(used.node(k).y_m, fresh.node(k).y_m) << k;
    EXPECT_EQ(used.node(k).heading_rad, fresh.node(k).heading_rad) << k;
  }
}

TEST(PoseGraph, RobustKernelNeutralisesAWrongLoopClosure) {
  const auto truth = squareLoop();
  PoseGraph graph;
  for (const Pose2D& p : truth) graph.addNode(p);
  for (int k = 1; k < static_cast<int>(truth.size()); ++k) {
    graph.addEdge(edgeBetween(truth, k - 1, k, EdgeKind::kSequential));
  }
  graph.addEdge(edgeBetween(truth, static_cast<int>(truth.size()) - 1, 0, EdgeKind::kLoopClosure));
  graph.addEdge(edgeBetween(truth, 8, 32, EdgeKind::kLoopClosure));
  // A closure claiming node 20 sits 1.5 m and 20° away from where node 3 really sees it.
  PoseGraphEdge wrong = edgeBetween(truth, 3, 20, EdgeKind::kLoopClosure);
  wrong.measurement = wrong.measurement * Pose2D{1.5, -1.0, 0.35};
  graph.addEdge(wrong);

  PoseGraph plain = graph;
  PoseGraphOptions no_kernel;
  no_kernel.kernel = RobustKernel::kNone;
  plain.optimize(no_kernel);
  const PoseGraphOptions robust;
  graph.optimize(robust);
  EXPECT_GT(maxPositionError(plain, truth), 0.2);  // without the kernel the wrong edge wrecks the map
  // With it the wrong edge keeps a faint pull (Cauchy's influence decays as 1/residual): centimetres, not metres.
  EXPECT_LT(maxPositionError(graph, truth), 0.06);
  EXPECT_LT(graph.robustWeight(graph.edges().back(), robust), 0.05);
  EXPECT_GT(graph.robustWeight(graph.edges()[graph.edges().size() - 2], robust), 0.9);
}

TEST(PoseGraph, HuberKernelAlsoBoundsAWrongClosure) {
  const auto truth = squareLoop();
  PoseGraph graph = driftedChain(truth);
  graph.addEdge(edgeBetween(truth, static_cast<int>(truth.size()) - 1, 0, EdgeKind::kLoopClosure));
  PoseGraphEdge wrong = edgeBetween(truth, 10, 30, EdgeKind::kLoopClosure);
  wrong.measurement = wrong.measurement * Pose2D{2.0, 0.0, 0.0};
  graph.addEdge(wrong);
  PoseGraphOptions huber;
  huber.kernel = RobustKernel::kHuber;
  huber.kernel_width = 1.0;
  huber.max_iterations = 50;
  graph.optimize(huber);
  EXPECT_LT(maxPositionError(graph, truth), 0.35);
}

TEST(PoseGraph, DeterministicAndIdempotentAtTheOptimum) {
  const auto truth = squareLoop();
  PoseGraph a = driftedChain(truth), b = driftedChain(truth);
  a.addEdge(edgeBetween(truth, static_cast<int>(truth.size()) - 1, 0, EdgeKind::kLoopClosure));
  b.addEdge(a.edges().back());
  a.optimize(PoseGraphOptions{});
  b.optimize(PoseGraphOptions{});
  for (int k = 0; k < a.nodeCount(); ++k) EXPECT_EQ(a.node(k), b.node(k));
  const Pose2D before = a.node(17);
  a.optimize(PoseGraphOptions{});
  // Converged to the optimiser's stopping tolerance: a second run barely moves anything.
  EXPECT_NEAR(a.node(17).x_m, before.x_m, 2e-3);
  EXPECT_NEAR(a.node(17).y_m, before.y_m, 2e-3);
}

TEST(PoseGraph, NodeZeroStaysFixed) {
  const auto truth = squareLoop();
  PoseGraph graph = driftedChain(truth);
  graph.addEdge(edgeBetween(truth, static_cast<int>(truth.size()) - 1, 0, EdgeKind::kLoopClosure));
  graph.optimize(PoseGraphOptions{});
  EXPECT_NEAR(graph.node(0).x_m, 0.0, 1e-6);
  EXPECT_NEAR(graph.node(0).y_m, 0.0, 1e-6);
  EXPECT_NEAR(graph.node(0).heading_rad, 0.0, 1e-6);
}

}  // namespace
}  // namespace slamr
