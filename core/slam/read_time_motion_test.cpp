#include "core/slam/read_time_motion.h"

#include <gtest/gtest.h>

namespace slamr {
namespace {

TEST(ReadTimeMotion, ReadBetweenScansIsMovedOnByTheOdometryRate) {
  ReadTimeMotion motion;
  motion.addScan(1.0, Pose2D{0.0, 0.0, 0.0});
  motion.addScan(1.1, Pose2D{0.06, 0.0, 0.02});  // 0.6 m/s, turning slowly
  const Pose2D d = motion.sinceLastScan(1.15);
  EXPECT_NEAR(d.x_m, 0.03, 1e-9);
  EXPECT_NEAR(d.heading_rad, 0.01, 1e-9);
  // The step is expressed in the robot's own frame: the same motion seen from an odometry frame turned by 90°.
  ReadTimeMotion turned;
  turned.addScan(1.0, Pose2D{5.0, 5.0, 1.5707963267948966});
  turned.addScan(1.1, Pose2D{5.0, 5.06, 1.5707963267948966});
  EXPECT_NEAR(turned.sinceLastScan(1.15).x_m, 0.03, 1e-9);
  EXPECT_NEAR(turned.sinceLastScan(1.15).y_m, 0.0, 1e-9);
}

TEST(ReadTimeMotion, ReversedReplayMovesTheReadBackwards) {
  // Readings replayed in reverse: time runs down, the robot seems to drive backwards; a read processed after the
  // scan at 1.1 s happened before it, and lies behind it in the replay's own direction of motion.
  ReadTimeMotion motion;
  motion.addScan(1.2, Pose2D{0.12, 0.0, 0.0});
  motion.addScan(1.1, Pose2D{0.06, 0.0, 0.0});
  EXPECT_NEAR(motion.lastStep().x_m, -0.06, 1e-9);
  EXPECT_NEAR(motion.sinceLastScan(1.05).x_m, -0.03, 1e-9);
}

TEST(ReadTimeMotion, ForwardSpeedIsInPhysicalTimeInEitherReplayDirection) {
  // Driving forwards at 0.5 m/s: positive, replayed forwards or reversed (where the steps run back in time).
  ReadTimeMotion forwards, reversed;
  for (int i = 0; i < 3; ++i) forwards.addScan(1.0 + 0.1 * i, Pose2D{0.05 * i, 0.0, 0.0});
  for (int i = 2; i >= 0; --i) reversed.addScan(1.0 + 0.1 * i, Pose2D{0.05 * i, 0.0, 0.0});
  EXPECT_NEAR(forwards.forwardSpeedAt_mps(1.25), 0.5, 1e-9);
  EXPECT_NEAR(reversed.forwardSpeedAt_mps(0.95), 0.5, 1e-9);
  // Backing up is negative.
  ReadTimeMotion backing;
  for (int i = 0; i < 3; ++i) backing.addScan(1.0 + 0.1 * i, Pose2D{-0.05 * i, 0.0, 0.0});
  EXPECT_NEAR(backing.forwardSpeedAt_mps(1.25), -0.5, 1e-9);
  EXPECT_EQ(ReadTimeMotion{}.forwardSpeedAt_mps(1.0), 0.0);  // no scans: unknown
}

TEST(ReadTimeMotion, AReversedReplayReachingAStandingStartSlowsToAStop) {
  // The robot stood at the start and accelerated at 1 m/s² from t = 0; the reversed replay sees it brake. A tag
  // read at 0.01 s, before the first scan, was read all but standing: the speed carried on from the last two
  // steps is the true 0.01 m/s there, not the last step's 0.15 m/s (which would place the tag 6.6 cm off).
  ReadTimeMotion motion;
  for (int i = 3; i >= 1; --i) {
    const double t = 0.1 * i;
    motion.addScan(t, Pose2D{0.5 * t * t, 0.0, 0.0});
  }
  EXPECT_NEAR(motion.lastStep().x_m / -0.1, 0.15, 1e-9);
  EXPECT_NEAR(motion.forwardSpeedAt_mps(0.01), 0.01, 1e-9);
  EXPECT_EQ(motion.forwardSpeedAt_mps(-0.02), 0.0);  // carried on past the stop: stopped, never turned round
  // While still well under way the speed is carried on by the change: 1 m/s² × the 0.1 s to the read.
  EXPECT_NEAR(motion.forwardSpeedAt_mps(0.1), 0.1, 1e-9);
}

TEST(ReadTimeMotion, UnknownRateOrFarReadLeavesThePose) {
  ReadTimeMotion motion;
  EXPECT_EQ(motion.sinceLastScan(1.0), Pose2D{});
  motion.addScan(1.0, Pose2D{0.0, 0.0, 0.0});
  EXPECT_EQ(motion.sinceLastScan(1.05), Pose2D{});  // one scan: no rate yet
  motion.addScan(1.0, Pose2D{0.1, 0.0, 0.0});       // same time stamp twice: no rate, never a division by zero
  EXPECT_EQ(motion.sinceLastScan(1.05), Pose2D{});
  motion.addScan(3.0, Pose2D{0.2, 0.0, 0.0});       // scans two seconds apart: a gap, not a rate
  EXPECT_EQ(motion.sinceLastScan(3.05), Pose2D{});
  motion.addScan(3.1, Pose2D{0.26, 0.0, 0.0});
  EXPECT_NEAR(motion.sinceLastScan(3.15).x_m, 0.03, 1e-9);
  EXPECT_EQ(motion.sinceLastScan(5.0), Pose2D{});   // a read long after the last scan is not extrapolated
}

}  // namespace
}  // namespace slamr
