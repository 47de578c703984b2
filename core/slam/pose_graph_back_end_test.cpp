#include "core/slam/pose_graph_back_end.h"

#include <gtest/gtest.h>

namespace slamr {
namespace {

ScanPoints someHits() {
  ScanPoints points;
  points.hits_robot = {{1.0f, 0.0f}, {0.0f, 1.0f}, {-1.0f, 0.0f}};
  return points;
}

TEST(PoseGraphBackEnd, KeyframesJoinedBySequentialEdges) {
  PoseGraphBackEnd back{BackEndOptions{}, TagOptions{}};
  EXPECT_TRUE(back.needsKeyframe({}));
  back.addKeyframe(0.0, {}, 0.0, someHits(), MapLayout{});
  EXPECT_FALSE(back.needsKeyframe({0.05, 0.0, 0.0}));  // below keyframe_travel_m
  EXPECT_TRUE(back.needsKeyframe({0.25, 0.0, 0.0}));
  back.addKeyframe(1.0, {0.25, 0.0, 0.0}, 0.25, someHits(), MapLayout{});
  ASSERT_EQ(back.keyframes().size(), 2u);
  EXPECT_EQ(back.graph().nodeCount(), 2);
  EXPECT_EQ(back.stats().keyframes, 2);
}

TEST(PoseGraphBackEnd, ScansAnchoredToTheNewestKeyframe) {
  PoseGraphBackEnd back{BackEndOptions{}, TagOptions{}};
  const ScanAnchor before = back.addScanPose(0.0, {0.1, 0.0, 0.0}, std::nullopt);
  EXPECT_EQ(before.keyframe_node, -1);  // absolute before the first keyframe
  back.addKeyframe(0.0, {1.0, 0.0, 0.0}, 0.0, someHits(), MapLayout{});
  const ScanAnchor after = back.addScanPose(0.1, {1.5, 0.0, 0.0}, std::nullopt);
  EXPECT_EQ(after.keyframe_node, 0);
  EXPECT_NEAR(after.relative.x_m, 0.5, 1e-12);
  EXPECT_EQ(back.trajectory(false).size(), 2u);
}

TEST(PoseGraphBackEnd, ConstraintOnAMissingNodeIsIgnored) {
  PoseGraphBackEnd back{BackEndOptions{}, TagOptions{}};
  back.addKeyframe(0.0, {}, 0.0, someHits(), MapLayout{});
  PoseGraphEdge edge;
  edge.from = 0;
  edge.to = 3;
  EXPECT_FALSE(back.addConstraint(edge, MapLayout{}));
  EXPECT_EQ(back.stats().optimizations, 0);
}

TEST(PoseGraphBackEnd, AConstraintMovesTheNewestKeyframeAndRedrawsTheMap) {
  PoseGraphBackEnd back{BackEndOptions{}, TagOptions{}};
  back.addKeyframe(0.0, {}, 0.0, someHits(), MapLayout{});
  back.addKeyframe(1.0, {1.0, 0.0, 0.0}, 1.0, someHits(), MapLayout{});
  // A strong constraint that says the second keyframe is 0.5 m further on than the front end thought.
  PoseGraphEdge edge;
  edge.from = 0;
  edge.to = 1;
  edge.measurement = {1.5, 0.0, 0.0};
  edge.information = Eigen::Matrix3d::Identity() * 1e6;
  const auto correction = back.addConstraint(edge, MapLayout{});
  ASSERT_TRUE(correction);
  EXPECT_GT(correction->newest_keyframe_shift.x_m, 0.2);
  EXPECT_TRUE(correction->maps);  // beyond rebuild_min_shift_m
  EXPECT_EQ(back.stats().map_rebuilds, 1);
}

TEST(TagConstraintGate, AdmitsTagConstraintsOnlyWhenTagsAreUsed) {
  EXPECT_TRUE(TagConstraintGate{true}.admits(PoseGraphEdge{}, TagRead{}));
  EXPECT_FALSE(TagConstraintGate{false}.admits(PoseGraphEdge{}, TagRead{}));
}

}  // namespace
}  // namespace slamr
