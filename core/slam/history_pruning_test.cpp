// The pruning policy on hand-made keyframe paths: what a revisit drops, what a single pass keeps.
#include "core/slam/history_pruning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace slamr {
namespace {

// Keyframes every 0.2 m round a circle of radius 3 m (about 94 per lap); each pass starts at angle 0 and
// `direction` -1 drives it clockwise.
struct CirclePath {
  std::vector<Keyframe> keyframes;
  PoseGraph graph;
  std::vector<int> dropped;
  HistoryPruner pruner;

  explicit CirclePath(const HistoryPruningOptions& options) : pruner(options) {}

  void drive(double laps, double direction = 1.0) {
    const double radius_m = 3.0, step_m = 0.2;
    const int steps = static_cast<int>(laps * 2.0 * std::numbers::pi * radius_m / step_m);
    for (int i = 0; i < steps; ++i) {
      const double travel_m = keyframes.empty() ? 0.0 : keyframes.back().travel_m + step_m;
      const double a = direction * step_m * i / radius_m;
      const Pose2D pose{radius_m * std::cos(a), radius_m * std::sin(a),
                        normalizeAngle(a + direction * std::numbers::pi / 2.0)};
      const int node = graph.addNode(pose);
      keyframes.push_back({travel_m, node, travel_m, {{1.0f, 0.0f}}});
      for (const int k : pruner.update(keyframes, graph)) dropped.push_back(k);
    }
  }
};

TEST(HistoryPruner, ASinglePassKeepsEverything) {
  HistoryPruningOptions options;
  options.max_covering = 1;  // the most eager setting still needs an earlier pass
  CirclePath path{options};
  path.drive(0.95);
  EXPECT_TRUE(path.dropped.empty());
  EXPECT_GT(path.pruner.retainedCount(), 70u);
}

TEST(HistoryPruner, RetainedKeyframesStopGrowingWithLaps) {
  HistoryPruningOptions options;
  options.max_covering = 2;
  CirclePath path{options};
  path.drive(3.0);
  const std::size_t after_three = path.pruner.retainedCount();
  path.drive(5.0);
  // Only the first max_covering laps (plus the settle window at the end) are kept, however long it drives.
  EXPECT_EQ(path.pruner.retainedCount(), after_three);
  EXPECT_LE(after_three, static_cast<std::size_t>(2 * 95));
  EXPECT_GT(path.dropped.size(), static_cast<std::size_t>(5 * 90));
  // The first lap is never pruned: nothing covered it.
  for (const int k : path.dropped) EXPECT_GE(path.keyframes[static_cast<std::size_t>(k)].travel_m, 18.0);
}

TEST(HistoryPruner, MoreCoveringKeepsMoreLaps) {
  HistoryPruningOptions options;
  options.max_covering = 3;
  CirclePath path{options};
  path.drive(6.0);
  EXPECT_GE(path.pruner.retainedCount(), static_cast<std::size_t>(3 * 90));
  EXPECT_LE(path.pruner.retainedCount(), static_cast<std::size_t>(3 * 95));
}

TEST(HistoryPruner, AViewFromTheOtherDirectionIsNotRedundant) {
  HistoryPruningOptions options;
  options.max_covering = 2;
  CirclePath path{options};
  // 0.9 of a lap each, so that no pass meets its own start.
  path.drive(0.9, +1.0);
  path.drive(0.9, -1.0);  // the same places, facing the other way
  path.drive(0.9, +1.0);  // only one earlier pass faces this way: not yet covered twice
  EXPECT_TRUE(path.dropped.empty());
  path.drive(0.9, +1.0);  // now two do
  EXPECT_GT(path.dropped.size(), 50u);
}

TEST(HistoryPruner, KeyframesInsideTheSettleWindowAreNotDecided) {
  HistoryPruningOptions options;
  options.settle_travel_m = 100.0;
  CirclePath path{options};
  path.drive(4.0);
  EXPECT_TRUE(path.dropped.empty());
  EXPECT_EQ(path.pruner.retainedCount(), 0u);
}

TEST(HistoryPruner, DisabledKeepsEverything) {
  HistoryPruningOptions options;
  options.enabled = false;
  CirclePath path{options};
  path.drive(4.0);
  EXPECT_TRUE(path.dropped.empty());
  EXPECT_GT(path.pruner.retainedCount(), static_cast<std::size_t>(4 * 90));
}

}  // namespace
}  // namespace slamr
