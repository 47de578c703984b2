// The moved-tag gate: a read that puts a known tag within the gate of where it is kept is a loop closure; beyond it
// the tag is relocated with its history and the edge builder starts again from the new place.
#include "core/slam/tag_consistency.h"

#include <gtest/gtest.h>

namespace slamr {
namespace {

TEST(TagConsistency, TheGateSplitsLoopClosuresFromMovedObjects) {
  const TagGateOptions gate;
  EXPECT_EQ(classifyReread({1, 1, 0}, {1.2, 1.1, 0}, gate), RereadVerdict::kLoopClosure);
  EXPECT_EQ(classifyReread({1, 1, 0}, {1.0, 1.0 + gate.gate_m - 1e-3, 0}, gate), RereadVerdict::kLoopClosure);
  EXPECT_EQ(classifyReread({1, 1, 0}, {1.0, 1.0 + gate.gate_m + 1e-3, 0}, gate), RereadVerdict::kMoved);
}

struct Rig {
  LandmarkTracker tags{RfidOptions{}};
  TagEdgeBuilder edges{TagEdgeOptions{}};
  PoseGraph graph;
  std::vector<Keyframe> keyframes;
  OccupancyGrid grid{0.05, 10.0, 0.0, 0.0};
  MovedTagGate gate;

  Rig() {
    keyframes.push_back({0.0, graph.addNode({0, 0, 0}), 0.0, {}});
    keyframes.push_back({10.0, graph.addNode({3, 0, 0}), 3.0, {}});
  }
  TagRereadContext context(double path_m) { return {tags, edges, graph, keyframes, grid, path_m, true, {}}; }
  // The first read from (0, 0), remembered by both the tracker and the edge builder as the estimator does.
  void firstRead() {
    const TagRead read{1.0, "0C000621A5", false};
    tags.observe(read, {0, 0, 0}, 0.0);
    edges.observe(read, graph, 0, tags.tagPositionFor({0, 0, 0}), 0.0);
  }
};

TEST(TagConsistency, AReadWhereTheTagWasStaysALoopClosure) {
  Rig rig;
  rig.firstRead();
  const TagRead again{20.0, "0C000621A5", false};
  EXPECT_FALSE(rig.gate.relocateIfMoved(again, {0.1, 0.05, 0}, rig.context(8.0)));
  EXPECT_EQ(rig.gate.movesFound(), 0);
  EXPECT_TRUE(rig.tags.landmarks(nullptr).at(0).moves.empty());
}

TEST(TagConsistency, AMovedTagIsRelocatedWithItsHistoryAndGivesNoEdge) {
  Rig rig;
  rig.firstRead();
  const Pose2D before = *rig.tags.storedTag("0C000621A5");
  const TagRead again{20.0, "0C000621A5", false};
  const Pose2D robot{1.2, 0.0, 0.0};
  ASSERT_TRUE(rig.gate.relocateIfMoved(again, robot, rig.context(8.0)));
  EXPECT_EQ(rig.gate.movesFound(), 1);
  const Pose2D now = *rig.tags.storedTag("0C000621A5");
  const Pose2D expected = rig.tags.tagPositionFor(robot);
  EXPECT_NEAR(now.x_m, expected.x_m, 1e-9);
  EXPECT_NEAR(now.y_m, expected.y_m, 1e-9);
  const Landmark l = rig.tags.landmarks(nullptr).at(0);
  ASSERT_EQ(l.moves.size(), 1u);
  EXPECT_DOUBLE_EQ(l.moves[0].time_s, 20.0);
  EXPECT_NEAR(l.moves[0].from_x_m, before.x_m, 1e-9);
  EXPECT_NEAR(l.moves[0].distance_m(), 1.2, 1e-9);
  EXPECT_EQ(l.reads, 2);
  // The next return, after a journey, closes a loop against the new place (not the old one).
  const int node = rig.graph.addNode({1.22, 0, 0});
  const TagRead later{40.0, "0C000621A5", false};
  const auto edge = rig.edges.observe(later, rig.graph, node, rig.tags.tagPositionFor({1.22, 0, 0}), 20.0);
  ASSERT_TRUE(edge);
  EXPECT_EQ(edge->from, 1);  // the keyframe of the relocating read
}

TEST(TagConsistency, ARereadInTheSameVisitIsNeverAMove) {
  Rig rig;
  rig.firstRead();
  EXPECT_FALSE(rig.gate.relocateIfMoved({1.1, "0C000621A5", true}, {2.0, 0, 0}, rig.context(0.1)));
}

TEST(TagConsistency, OnOdometryAloneADisagreementIsDriftNotAMove) {
  Rig rig;
  rig.firstRead();
  TagRereadContext context = rig.context(8.0);
  context.laser_supported = false;
  EXPECT_FALSE(rig.gate.relocateIfMoved({20.0, "0C000621A5", false}, {1.2, 0, 0}, context));
}

TEST(TagConsistency, AnUnknownTagIsNotAMove) {
  Rig rig;
  EXPECT_FALSE(rig.gate.relocateIfMoved({1.0, "0C000621A5", false}, {0, 0, 0}, rig.context(0.0)));
}

}  // namespace
}  // namespace slamr
