#include "core/slam/tag_edges.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slamr {
namespace {

// The tag beside the reader, as rfid_landmarks.h places it: 0.35 m to the robot's right.
constexpr double kTagX = 0.0, kTagY = -0.35;

Pose2D tagIn(const Pose2D& robot) { return robot * Pose2D{kTagX, kTagY, 0.0}; }

TEST(TagRereadEdge, MeasurementPutsTheTagAtTheSamePlace) {
  const TagSighting first{0, 0.1, -0.3};
  const TagSighting again{7, -0.05, -0.4};
  const PoseGraphEdge e = tagRereadEdge(first, again, 0.7, TagEdgeOptions{});
  EXPECT_EQ(e.from, 0);
  EXPECT_EQ(e.to, 7);
  EXPECT_EQ(e.kind, EdgeKind::kTagReread);
  EXPECT_DOUBLE_EQ(e.measurement.heading_rad, 0.7);
  const Pose2D a{1.0, 2.0, 0.3};
  const Pose2D tag_from_a = a * Pose2D{first.x_m, first.y_m, 0.0};
  const Pose2D tag_from_b = (a * e.measurement) * Pose2D{again.x_m, again.y_m, 0.0};
  EXPECT_NEAR(tag_from_a.x_m, tag_from_b.x_m, 1e-12);
  EXPECT_NEAR(tag_from_a.y_m, tag_from_b.y_m, 1e-12);
}

TEST(TagRereadEdge, InformationIsStrongForTheTagAndWeakForTurningAboutIt) {
  TagEdgeOptions options;
  options.read_sigma_m = 0.03;
  options.heading_sigma_rad = 0.3;
  const TagSighting again{1, kTagX, kTagY};
  const Eigen::Matrix3d info = tagRereadEdge({0, kTagX, kTagY}, again, 0.0, options).information;
  // Turning about the tag (δ in the robot frame: (y, −x, 1)·dθ) leaves the tag in place: only the prior resists.
  const Eigen::Vector3d about_tag(kTagY, -kTagX, 1.0);
  EXPECT_NEAR(about_tag.dot(info * about_tag), 1.0 / (0.3 * 0.3), 1e-9);
  // Sliding 1 cm costs (1 cm / σ)² with σ² = two reads' spread.
  const Eigen::Vector3d slide(0.01, 0.0, 0.0);
  EXPECT_NEAR(slide.dot(info * slide), 0.01 * 0.01 / (2.0 * 0.03 * 0.03), 1e-12);
  EXPECT_TRUE(info.isApprox(info.transpose()));
}

// A square lap whose front-end edges slip sideways on two sides (within their stated uncertainty): the end of the lap
// drifts far from the start. The robot reads the tag it read at the start; the tag edge must pull the end back.
TEST(TagEdgeBuilder, DeliberatelyDriftedPoseIsPulledBackThroughTheGraph) {
  constexpr double kCreep_m = 0.015;  // front-end edges slip 15 mm to the left
  std::vector<Pose2D> truth;
  Pose2D p{0.0, 0.0, 0.0};
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 10; ++k) {
      truth.push_back(p);
      p = p * Pose2D{0.2, 0.0, k == 9 ? M_PI / 2.0 : 0.0};
    }
  }
  truth.push_back(p);  // back at the start
  PoseGraph graph;
  graph.addNode(truth[0]);
  Eigen::Matrix3d seq = Eigen::Vector3d(1.0 / (0.02 * 0.02), 1.0 / (0.02 * 0.02), 1.0 / (0.005 * 0.005)).asDiagonal();
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Pose2D d = relativePose(truth[i - 1], truth[i]);
    if (i <= 20) d.y_m += kCreep_m;  // on the first two sides only, so the lap does not close by symmetry
    graph.addNode(graph.node(static_cast<int>(i) - 1) * d);
    graph.addEdge({static_cast<int>(i) - 1, static_cast<int>(i), d, seq, EdgeKind::kSequential});
  }
  const int last = graph.nodeCount() - 1;
  const auto error = [&](int n) {
    return std::hypot(graph.node(n).x_m - truth[n].x_m, graph.node(n).y_m - truth[n].y_m);
  };
  const double drift_before = error(last);
  ASSERT_GT(drift_before, 0.2);  // the test means something only if the lap really drifted
  double mean_before = 0.0;
  for (int n = 0; n <= last; ++n) mean_before += error(n) / (last + 1);

  TagEdgeBuilder builder{TagEdgeOptions{}};
  EXPECT_FALSE(builder.observe({1.0, "AA", false}, graph, 0, tagIn(graph.node(0)), 0.0));
  const auto edge = builder.observe({90.0, "AA", false}, graph, last, tagIn(graph.node(last)), 8.3);
  ASSERT_TRUE(edge);
  graph.addEdge(*edge);
  PoseGraphOptions options;
  options.max_iterations = 30;
  ASSERT_TRUE(graph.optimize(options).solved);
  EXPECT_LT(error(last), 0.2 * drift_before);
  // The drifted end is pulled back to within a few centimetres of the tag's place...
  const Pose2D tag_now = tagIn(graph.node(last)), tag_first = tagIn(graph.node(0));
  EXPECT_LT(std::hypot(tag_now.x_m - tag_first.x_m, tag_now.y_m - tag_first.y_m), 0.05);
  // ...and the correction is spread along the lap: the whole path ends closer to the truth on average.
  double sum_error = 0.0;
  for (int n = 0; n <= last; ++n) sum_error += error(n);
  EXPECT_LT(sum_error / (last + 1), mean_before);
  EXPECT_EQ(builder.edgesMade(), 1);
}

TEST(TagEdgeBuilder, FirstReadsRereadsAndShortReturnsMakeNoEdge) {
  PoseGraph graph;
  for (int i = 0; i < 4; ++i) graph.addNode({0.5 * i, 0.0, 0.0});
  TagEdgeBuilder builder{TagEdgeOptions{}};
  EXPECT_FALSE(builder.observe({0.0, "AA", false}, graph, 0, tagIn(graph.node(0)), 0.0));   // first read
  EXPECT_FALSE(builder.observe({0.1, "AA", true}, graph, 3, tagIn(graph.node(0)), 5.0));    // still in the field
  EXPECT_FALSE(builder.observe({0.2, "AA", false}, graph, 0, tagIn(graph.node(0)), 5.0));   // same keyframe
  EXPECT_FALSE(builder.observe({0.3, "AA", false}, graph, 1, tagIn(graph.node(0)), 0.5));   // not a journey
  EXPECT_FALSE(builder.observe({0.4, "BB", false}, graph, 2, tagIn(graph.node(2)), 5.0));   // another tag
  EXPECT_FALSE(builder.observe({0.5, "AA", false}, graph, -1, tagIn(graph.node(0)), 5.0));  // no keyframe yet
  EXPECT_TRUE(builder.observe({0.6, "AA", false}, graph, 3, tagIn(graph.node(0)), 5.0));
  EXPECT_EQ(builder.edgesMade(), 1);
}

TEST(TagEdgeBuilder, ReturnWithinTheReadSpreadOnlyConfirmsThePath) {
  // σ 3 cm per read: the pair spreads 4.2 cm, so 1 cm of disagreement is noise and 30 cm is drift.
  PoseGraph graph;
  graph.addNode({0.0, 0.0, 0.0});
  graph.addNode({5.0, 0.0, 0.0});
  const TagEdgeOptions options;
  const Eigen::Vector3d slide(0.01, 0.0, 0.0);
  const auto sliding_cost = [&](double disagreement_m) {
    TagEdgeBuilder builder{options};
    builder.observe({0.0, "AA", false}, graph, 0, tagIn(graph.node(0)), 0.0);
    const Pose2D off = graph.node(0) * Pose2D{disagreement_m, 0.0, 0.0};
    const auto edge = builder.observe({9.0, "AA", false}, graph, 1, tagIn(off), 6.0);
    EXPECT_TRUE(edge);
    EXPECT_EQ(builder.confirming(), disagreement_m < 2.0 * std::sqrt(2.0) * options.read_sigma_m ? 1 : 0);
    return edge ? slide.dot(edge->information * slide) : 0.0;
  };
  const double full = 0.01 * 0.01 / (2.0 * 0.03 * 0.03);
  EXPECT_NEAR(sliding_cost(0.30), full, 1e-9);
  EXPECT_NEAR(sliding_cost(0.01), full / (4.0 * 4.0), 1e-9);
}

TEST(TagEdgeBuilder, ImplausibleDisagreementIsRejectedNotApplied) {
  PoseGraph graph;
  graph.addNode({0.0, 0.0, 0.0});
  graph.addNode({10.0, 0.0, 0.0});
  TagEdgeBuilder builder{TagEdgeOptions{}};
  builder.observe({0.0, "AA", false}, graph, 0, tagIn(graph.node(0)), 0.0);
  EXPECT_FALSE(builder.observe({9.0, "AA", false}, graph, 1, tagIn(graph.node(1)), 10.0));
  EXPECT_EQ(builder.rejected(), 1);
  EXPECT_EQ(builder.edgesMade(), 0);
}

}  // namespace
}  // namespace slamr
