#include "core/nav/base_motion.h"

#include <gtest/gtest.h>

namespace slamr::nav {
namespace {

TEST(BaseMotion, AStopCommandedAtSpeedLeavesTheBaseCoastingAtItsDeceleration) {
  BaseMotion base;  // 0.3 m/s² each way, 1 rad/s² for turning
  base.sent({0.4, 0.0}, 0.0);
  EXPECT_NEAR(base.velocityAt(1.0).linear_mps, 0.3, 1e-12);  // still accelerating
  base.sent({0.4, 0.0}, 2.0);
  base.sent({0.0, -0.75}, 3.0);  // a turn on the spot at 0.4 m/s
  const VelocityCommand later = base.velocityAt(3.5);
  EXPECT_NEAR(later.linear_mps, 0.25, 1e-12);
  EXPECT_NEAR(later.angular_radps, -0.5, 1e-12);
  EXPECT_NEAR(base.velocityAt(10.0).linear_mps, 0.0, 1e-12);
  EXPECT_NEAR(base.velocityAt(10.0).angular_radps, -0.75, 1e-12);
}

TEST(BaseMotion, AStandingBaseStandsAndTimeNeverRunsBack) {
  BaseMotion base;
  EXPECT_TRUE(base.velocityAt(5.0).isStop());
  base.sent({0.3, 0.0}, 5.0);
  EXPECT_TRUE(base.velocityAt(4.0).isStop());
}

}  // namespace
}  // namespace slamr::nav
