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

// A continued run whose clock started again: its poses pair with the same run's, not with the earlier run's at the
// same times.
TEST(TrajectoryCompare, ARepeatedTimePairsRunWithRun) {
  const std::vector<std::pair<double, Pose2D>> two_runs{{0.0, {0, 0, 0}},
                                                        {0.1, {1, 0, 0}},
                                                        {0.0, {5, 5, 2}},
                                                        {0.1, {6, 5, 2}}};
  EXPECT_TRUE(compareByTime(two_runs, two_runs).within(kSameRunPosition_m, kSameRunHeading_rad));
  EXPECT_EQ(compareByTime(two_runs, two_runs).matched, 4u);
  const std::vector<std::pair<double, Pose2D>> first_run_only(two_runs.begin(), two_runs.begin() + 2);
  const TrajectoryDifference d = compareByTime(two_runs, first_run_only);
  EXPECT_EQ(d.matched, 2u);
  EXPECT_TRUE(d.within(kSameRunPosition_m, kSameRunHeading_rad));
}

TEST(TrajectoryCompare, NothingInCommonIsNotTheSame) {
  const TrajectoryDifference d = compareByTime({{1.0, {}}}, {{2.0, {}}});
  EXPECT_EQ(d.matched, 0u);
  EXPECT_FALSE(d.within(1.0, 1.0));
}

}  // namespace
}  // namespace slamr
