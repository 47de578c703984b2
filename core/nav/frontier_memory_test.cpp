#include "core/nav/frontier_memory.h"

#include <gtest/gtest.h>

namespace slamr::nav {
namespace {

Frontier frontierAt(double goal_x_m, double goal_y_m, double centroid_x_m, double centroid_y_m) {
  Frontier f;
  f.goal_x_m = goal_x_m;
  f.goal_y_m = goal_y_m;
  f.centroid_x_m = centroid_x_m;
  f.centroid_y_m = centroid_y_m;
  return f;
}

TEST(FrontierMemory, AFrontierWhoseGoalMovedIsStillTheOneGivenUp) {
  FrontierMemory memory;
  memory.giveUp(3.0, 2.0, std::pair{4.2, 2.0});
  // The map filled in: the same frontier's in-sight goal is now 0.8 m further along the wall.
  EXPECT_TRUE(memory.givenUp(frontierAt(3.0, 2.8, 4.2, 2.1)));
  // The same goal for another frontier is given up too (standing there showed nothing new).
  EXPECT_TRUE(memory.givenUp(frontierAt(3.1, 2.0, 6.0, 5.0)));
  // Another frontier, elsewhere, is not.
  EXPECT_FALSE(memory.givenUp(frontierAt(1.0, 5.0, 0.5, 6.0)));
}

TEST(FrontierMemory, AGoalWithoutAFrontierIsMatchedByTheGoalAloneAndClearForgets) {
  FrontierMemory memory;
  memory.giveUp(3.0, 2.0, std::nullopt);
  EXPECT_FALSE(memory.givenUp(frontierAt(3.0, 2.8, 3.0, 2.0)));  // only the goal was known, and it moved
  EXPECT_TRUE(memory.givenUp(frontierAt(3.0, 2.3, 9.0, 9.0)));
  memory.clear();
  EXPECT_FALSE(memory.givenUp(frontierAt(3.0, 2.3, 9.0, 9.0)));
}

}  // namespace
}  // namespace slamr::nav
