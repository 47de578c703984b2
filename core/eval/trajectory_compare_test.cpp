#include "core/eval/trajectory_compare.h"

#include <gtest/gtest.h>

namespace slamr {
namespace {

TEST(TrajectoryCompare, PairsPosesByTimeAndReportsTheWorst) {
  const std::vector<std::pair<double, Pose2D>> live{{1.0, {0, 0, 0}}, {1.1, {1, 0, 0.1}}, {1.2, {2, 0, 0}}};
  const std::vector<std::pair<double, Pose2D>> rebuilt{{1.1, {1.003, 0.004, 0.1}}, {1.2, {2, 0, -0.2}}, {1.3, {9, 9, 9}}};
  const TrajectoryDifference d = compareByTime(live, rebuilt);
  EXPECT_EQ(d.matched, 2u);
  EXPECT_NEAR(d.max_position_m, 0.005, 1e-12);
  EXPECT_NEAR(d.max_heading_rad, 0.2, 1e-12);
  EXPECT_FALSE(d.within(kSameRunPosition_m, kSameRunHeading_rad));
  EXPECT_TRUE(compareByTime(live, live).within(kSameRunPosition_m, kSameRunHeading_rad));
}

TEST(TrajectoryCompare, NothingInCommonIsNotTheSame) {
  const TrajectoryDifference d = compareByTime({{1.0, {}}}, {{2.0, {}}});
  EXPECT_EQ(d.matched, 0u);
  EXPECT_FALSE(d.within(1.0, 1.0));
}

}  // namespace
}  // namespace slamr
