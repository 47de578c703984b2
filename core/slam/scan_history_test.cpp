// The history's packed scans: a rebuild replays exactly what was integrated, and pruning drops only its anchor.
#include "core/slam/scan_history.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

ScanPoints roomScan(const Pose2D& pose) {
  LaserScan scan = testing::scanFrom(testing::syntheticRoom(), pose, 0.0, pose);
  for (std::size_t i = 0; i < scan.ranges_m.size(); i += 7) scan.ranges_m[i] = 100.0f;  // no-return rays too
  scan.laser_offset = {0.1, 0.0, 0.0};
  ScanPointOptions options;
  options.max_range_m = 30.0;
  return makeScanPoints(scan, options);
}

TEST(ScanHistory, RebuildFromPackedScansIsBitIdenticalToTheLiveUpdate) {
  PoseGraph graph;
  const Pose2D a{0.0, 0.0, 0.1}, b{0.8, 0.3, -0.4};
  graph.addNode(a);
  ScanHistory history;
  OccupancyGrid live(0.05, 12.0, 0.0, 0.0);
  const MapUpdateOptions update{};
  for (const Pose2D& pose : {a, b}) {
    const ScanPoints points = roomScan(pose);
    ASSERT_LT(std::count_if(points.rays.begin(), points.rays.end(), [](const ScanRay& r) { return r.hit; }),
              static_cast<long>(points.rays.size()));  // the scan has no-return rays to pack
    integrateScan(live, pose, points, update);
    history.addIntegrated(0, relativePose(graph.node(0), pose), points);
  }
  const OccupancyGrid rebuilt = history.rebuild(graph, 0.05, 12.0, 0.0, 0.0, update);
  EXPECT_EQ(rebuilt.snapshot().cells, live.snapshot().cells);
}

TEST(ScanHistory, DropIntegratedForgetsOnlyThatKeyframesScans) {
  PoseGraph graph;
  for (int k = 0; k < 3; ++k) graph.addNode({0.5 * k, 0.0, 0.0});
  ScanHistory history;
  const ScanPoints points = roomScan({});
  history.addIntegrated(-1, {}, points);
  for (int node : {0, 1, 1, 2}) history.addIntegrated(node, {}, points);
  EXPECT_EQ(history.dropIntegrated(1), 2u);
  EXPECT_EQ(history.integratedCount(), 3u);
  EXPECT_EQ(history.dropIntegrated(1), 0u);
  EXPECT_EQ(history.dropIntegrated(2), 1u);
  EXPECT_EQ(history.integratedCount(), 2u);
  // What remains rebuilds as if only those scans had been drawn.
  OccupancyGrid expected(0.05, 12.0, 0.0, 0.0);
  integrateScan(expected, {}, points, MapUpdateOptions{});
  integrateScan(expected, graph.node(0), points, MapUpdateOptions{});
  EXPECT_EQ(history.rebuild(graph, 0.05, 12.0, 0.0, 0.0, MapUpdateOptions{}).snapshot().cells,
            expected.snapshot().cells);
}

}  // namespace
}  // namespace slamr
