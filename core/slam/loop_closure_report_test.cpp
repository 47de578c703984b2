#include "core/slam/loop_closure_report.h"

#include <gtest/gtest.h>

namespace slamr {
namespace {

// A square of four keyframes one metre apart; node i was seen at time i.
struct Square {
  PoseGraph graph;
  std::vector<Keyframe> keyframes;
  std::vector<Pose2D> truth{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

  Square() {
    for (int i = 0; i < 4; ++i) {
      Keyframe k;
      k.time_s = i;
      k.node = graph.addNode(truth[static_cast<std::size_t>(i)]);
      keyframes.push_back(k);
    }
    for (int i = 0; i + 1 < 4; ++i) add(i, i + 1, relativePose(truth[i], truth[i + 1]), EdgeKind::kSequential);
  }
  void add(int from, int to, const Pose2D& measurement, EdgeKind kind) {
    PoseGraphEdge e;
    e.from = from;
    e.to = to;
    e.measurement = measurement;
    e.kind = kind;
    e.information = Eigen::Matrix3d::Identity() * 1e4;  // 1 cm, 0.6 degrees: a scan match
    graph.addEdge(e);
  }
  TruthAt truthAt() const {
    return [this](double t) -> std::optional<Pose2D> {
      const int i = static_cast<int>(t);
      if (i < 0 || i >= 4) return std::nullopt;
      return truth[static_cast<std::size_t>(i)];
    };
  }
};

TEST(LoopClosureReport, CountsOnlyLoopClosureEdges) {
  Square s;
  const LoopClosureReport none = reportLoopClosures(s.graph, s.keyframes);
  EXPECT_EQ(none.accepted, 0);
  s.add(0, 3, relativePose(s.truth[0], s.truth[3]), EdgeKind::kLoopClosure);
  const LoopClosureReport one = reportLoopClosures(s.graph, s.keyframes, {}, s.truthAt());
  EXPECT_EQ(one.accepted, 1);
  EXPECT_EQ(one.consistent, 1);
  EXPECT_EQ(one.truth_checked, 1);
  EXPECT_EQ(one.truth_correct, 1);
}

TEST(LoopClosureReport, AWrongClosureIsNeitherConsistentNorCorrect) {
  Square s;
  s.add(0, 3, relativePose(s.truth[0], s.truth[3]), EdgeKind::kLoopClosure);
  s.add(0, 2, Pose2D{3.0, -2.0, 1.0}, EdgeKind::kLoopClosure);  // far from where node 2 really is
  s.graph.optimize({});
  const LoopClosureReport report = reportLoopClosures(s.graph, s.keyframes, {}, s.truthAt());
  EXPECT_EQ(report.accepted, 2);
  EXPECT_EQ(report.truth_correct, 1);
  EXPECT_EQ(report.consistent, 1) << "the robust kernel keeps the square, so the wrong edge keeps its residual";
}

TEST(LoopClosureReport, WithoutTruthNothingIsChecked) {
  Square s;
  s.add(0, 3, relativePose(s.truth[0], s.truth[3]), EdgeKind::kLoopClosure);
  const LoopClosureReport report = reportLoopClosures(s.graph, s.keyframes, {}, [](double) { return std::nullopt; });
  EXPECT_EQ(report.truth_checked, 0);
  EXPECT_EQ(report.truth_correct, 0);
}

}  // namespace
}  // namespace slamr
