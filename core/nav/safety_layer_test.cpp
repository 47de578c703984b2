#include "core/nav/safety_layer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/nav/testing/fake_scan.h"
#include "core/nav/testing/unicycle.h"
#include "core/nav/velocity_ramp.h"

namespace slamr::nav {
namespace {

using testing::fakeScan;
using testing::Segment;

// A wall across the robot's path at x = wall_x (robot at the origin heading +x).
LaserScan wallAhead(double wall_x, double time_s = 0.0) {
  return fakeScan({0.0, 0.0, 0.0}, {{wall_x, -2.0, wall_x, 2.0}}, time_s);
}

TEST(SafetyLayer, LeavesACommandAloneInTheOpen) {
  const SafetyLayer safety;
  const LaserScan scan = fakeScan({}, {}, 0.0);
  const SafetyVerdict v = safety.apply({0.6, 0.2}, &scan, 0.0);
  EXPECT_FALSE(v.limited);
  EXPECT_DOUBLE_EQ(v.command.linear_mps, 0.6);
  EXPECT_DOUBLE_EQ(v.command.angular_radps, 0.2);
}

TEST(SafetyLayer, IgnoresAnObstacleBeyondTheStoppingDistance) {
  const SafetyLayer safety;
  const LaserScan scan = wallAhead(2.0);  // stopping from 0.6 m/s takes 0.6 m + 0.1 m margin
  const SafetyVerdict v = safety.apply({0.6, 0.0}, &scan, 0.0);
  EXPECT_FALSE(v.limited);
  EXPECT_NEAR(v.free_distance_m, 2.0 - 0.26, 0.02);  // the body's front touches the wall after this
}

TEST(SafetyLayer, SlowsDownInsideTheStoppingDistance) {
  const SafetyLayer safety;
  const LaserScan scan = wallAhead(0.8);
  const SafetyVerdict v = safety.apply({0.6, 0.3}, &scan, 0.0);
  ASSERT_TRUE(v.limited);
  EXPECT_FALSE(v.stopped);
  EXPECT_LT(v.command.linear_mps, 0.6);
  EXPECT_GT(v.command.linear_mps, 0.0);
  EXPECT_NEAR(v.command.angular_radps / v.command.linear_mps, 0.5, 1e-9);  // the same arc
}

TEST(SafetyLayer, StopsForAnObstacleJustAhead) {
  const SafetyLayer safety;
  const LaserScan scan = wallAhead(0.33);  // 7 cm in front of the body: less than the stop margin
  const SafetyVerdict v = safety.apply({0.3, 0.4}, &scan, 0.0);
  EXPECT_TRUE(v.stopped);
  EXPECT_EQ(v.command.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(v.command.angular_radps, 0.4);  // it may still turn away on the spot
}

TEST(SafetyLayer, AnObstacleBesideTheStraightPathDoesNotSlowItButOneOnTheArcDoes) {
  const SafetyLayer safety;
  // A shelf edge along the left side, 9 cm clear of the body: straight on passes it, a left turn does not.
  const LaserScan scan = fakeScan({}, {{0.0, 0.35, 1.5, 0.35}}, 0.0);
  EXPECT_FALSE(safety.apply({0.6, 0.0}, &scan, 0.0).limited);
  const SafetyVerdict turning_left = safety.apply({0.6, 0.75}, &scan, 0.0);
  EXPECT_TRUE(turning_left.limited);
  EXPECT_LT(turning_left.free_distance_m, 0.6);
  EXPECT_FALSE(safety.apply({0.6, -0.75}, &scan, 0.0).limited);
}

// The mapping lap can end with the body a few centimetres beside an object (gen_mixed_3's start is 6 cm from a
// cabinet; its face showed 4–5 cm off in the scan). The face lies in the swept band's lateral margin, alongside
// the body: no arc the robot can drive out on touches it, so it must not stop the robot (it did, free distance
// 0.01 m on every arc, until "blocked for 10 s"). Ahead of the body the margin still counts.
TEST(SafetyLayer, AnObjectAlongsideInTheLateralMarginDoesNotStopTheRobot) {
  const SafetyLayer safety;
  const LaserScan beside = fakeScan({}, {{-0.6, -0.30, 0.2, -0.30}}, 0.0);
  for (const VelocityCommand& c :
       {VelocityCommand{0.03, 0.0}, VelocityCommand{0.03, 0.068}, VelocityCommand{0.03, -0.02}}) {
    const SafetyVerdict v = safety.apply(c, &beside, 0.0);
    EXPECT_FALSE(v.stopped) << c.linear_mps << ", " << c.angular_radps << ": free " << v.free_distance_m;
    EXPECT_DOUBLE_EQ(v.command.linear_mps, c.linear_mps);
  }
  const LaserScan ahead = fakeScan({}, {{0.5, -0.30, 1.0, -0.30}}, 0.0);  // the same margin, 0.5 m on
  EXPECT_NEAR(safety.freeDistance_m(ahead, 0.3, 0.0), 0.5, 0.02);
}

// The exception: on the inner side of a tight arc the body does swing into the margin, since the base's turn rate
// ramps up faster than its speed and the path starts tighter than the arc (gen_mixed_2's explore touched a
// cabinet 9 cm to its right on a tight right arc out). The same face stops a tight arc towards it, not one away
// from it, nor a wide arc towards it.
TEST(SafetyLayer, AnObjectAlongsideOnTheInnerSideOfATightArcStopsIt) {
  const SafetyLayer safety;
  const LaserScan beside = fakeScan({}, {{-0.1, -0.31, 0.1, -0.31}}, 0.0);  // 5 cm right of the body
  const SafetyVerdict tight_towards = safety.apply({0.24, -0.4}, &beside, 0.0);  // radius 0.6 m, turning right
  EXPECT_TRUE(tight_towards.stopped) << "free " << tight_towards.free_distance_m;
  EXPECT_FALSE(safety.apply({0.24, 0.4}, &beside, 0.0).limited);   // the same arc turning left, away
  EXPECT_FALSE(safety.apply({0.24, -0.16}, &beside, 0.0).limited);  // radius 1.5 m towards it
}

// An arc tighter than the body is wide pivots the body about a point inside it: its side swings round the centre
// into what was behind on the circle (gen_mixed_2's explore, on a 0.15 m left arc out of a corner, closed 9 cm to
// 0.5 cm while the layer saw nothing in the way). The contact is exact there.
TEST(SafetyLayer, ATightPivotSeesWhatTheBodySwingsInto) {
  const SafetyLayer safety;
  const LaserScan behind_left = fakeScan({}, {{-0.03, 0.34, -0.01, 0.34}}, 0.0);  // 8 cm off the body's left side
  const double free_m = safety.freeDistance_m(behind_left, 0.09, 0.6);            // radius 0.15 m, turning left
  EXPECT_GT(free_m, 0.1);
  EXPECT_LT(free_m, 0.3);  // about 1.5 rad of the pivot, 0.23 m of the centre's arc
  const LaserScan far_left = fakeScan({}, {{-0.03, 0.70, -0.01, 0.70}}, 0.0);  // beyond all the body sweeps
  EXPECT_GT(safety.freeDistance_m(far_left, 0.09, 0.6), 10.0);
}

// The base goes on with a command until the next one takes effect: the stopping distance includes that stretch,
// v·latency, so a slower or later control loop (the live path's serial links) stops as short of a wall.
TEST(SafetyLayer, TheStoppingDistanceIncludesTheControlLatency) {
  const LaserScan scan = wallAhead(0.9);  // free 0.64 m: 0.54 m after the margin
  SafetyOptions none;
  none.control_latency_s = 0.0;
  SafetyOptions slow = none;
  slow.control_latency_s = 0.4;
  const double a = none.decel_mps2;
  const double v0 = SafetyLayer(none).apply({0.6, 0.0}, &scan, 0.0).command.linear_mps;
  const double v4 = SafetyLayer(slow).apply({0.6, 0.0}, &scan, 0.0).command.linear_mps;
  EXPECT_NEAR(v0, std::sqrt(2.0 * a * 0.54), 0.01);
  EXPECT_NEAR(v4 * 0.4 + v4 * v4 / (2.0 * a), 0.54, 0.01);  // goes on for the latency, then brakes
  // The scan's own age at the step counts as latency too: a scan 0.4 s old is as slow as a 0.4 s loop.
  const LaserScan old = wallAhead(0.9, -0.4);
  EXPECT_NEAR(SafetyLayer(none).apply({0.6, 0.0}, &old, 0.0).command.linear_mps, v4, 1e-9);
}

TEST(SafetyLayer, BackingOffIgnoresWhatIsAheadButStaysSlowWhereBlind) {
  const SafetyLayer safety;
  const LaserScan scan = wallAhead(0.40);
  const SafetyVerdict v = safety.apply({-0.3, 0.0}, &scan, 0.0);
  EXPECT_FALSE(v.stopped);
  EXPECT_NEAR(v.command.linear_mps, -SafetyOptions{}.blind_reverse_mps, 1e-9);
}

TEST(SafetyLayer, WithoutARecentScanOnlyTurning) {
  const SafetyLayer safety;
  const LaserScan old = fakeScan({}, {}, 0.0);
  EXPECT_TRUE(safety.apply({0.4, 0.1}, &old, 2.0).stopped);
  EXPECT_TRUE(safety.apply({0.4, 0.1}, nullptr, 2.0).stopped);
  EXPECT_FALSE(safety.apply({0.0, 0.5}, nullptr, 2.0).stopped);
}

// The base is still coasting forwards when the command changes: it brakes at decel_mps2 along the coast path, not
// along the commanded arc. office_loop explore (the centroid frontier rule, 134c07d), from the run's true
// trajectory: a new path began with a turn on the spot (v = 0, w = -0.75 rad/s) while the base coasted at
// 0.39 m/s, already turning right at 0.5 rad/s, the wall 0.20 m from the body and 50° right of the heading (free
// 0.28 m along the present arc, 0.23 m by the time the turn took hold); the base traced a forward right-hand arc
// for 0.13 m into the wall.
constexpr double kWallBearing_rad = -50.0 * std::numbers::pi / 180.0, kWallFromCentre_m = 0.46;

// That wall, as a world segment seen from the robot's start at the origin.
Segment obliqueWall() {
  const double nx = std::cos(kWallBearing_rad), ny = std::sin(kWallBearing_rad);
  const double cx = kWallFromCentre_m * nx, cy = kWallFromCentre_m * ny;
  return {cx + 3.0 * ny, cy - 3.0 * nx, cx - 3.0 * ny, cy + 3.0 * nx};
}

double bodyGapToWall_m(const Pose2D& robot) {
  const double along_normal = robot.x_m * std::cos(kWallBearing_rad) + robot.y_m * std::sin(kWallBearing_rad);
  return kWallFromCentre_m - along_normal - SafetyOptions{}.robot_radius_m;
}

TEST(SafetyLayer, ATurnOnTheSpotWhileCoastingTowardsAWallIsHeldUntilTheBaseHasSlowed) {
  const SafetyLayer safety;
  const VelocityCommand coasting{0.39, -0.5}, turn{0.0, -0.75};
  const LaserScan scan = fakeScan({}, {obliqueWall()}, 0.0);
  const double latency_s = SafetyOptions{}.control_latency_s;
  const SafetyVerdict v = safety.apply(turn, &scan, 0.0, coasting);
  EXPECT_TRUE(v.turn_held);
  EXPECT_DOUBLE_EQ(v.command.linear_mps, 0.0);
  EXPECT_GT(v.command.angular_radps, -0.5);  // not on into the wall
  EXPECT_GT(safety.coastClearance_m(scan, coasting, v.command, latency_s),
            safety.coastClearance_m(scan, coasting, turn, latency_s) + 0.02);

  // Closed loop: the navigator insists on the turn; the base ramps to each verdict at the simulated Pioneer's
  // limits (TransDecel 0.3 m/s², RotAccel 100°/s²). The body stays clear, and the turn is made once it stands.
  const double decel = SafetyOptions{}.decel_mps2, rot_accel = 100.0 * std::numbers::pi / 180.0, dt = 0.1;
  Pose2D pose;
  VelocityCommand actual = coasting;
  double least_m = 1.0;
  for (double t = 0.0; t < 4.0; t += dt) {
    const LaserScan seen = fakeScan(pose, {obliqueWall()}, t);
    const SafetyVerdict now = safety.apply(turn, &seen, t, actual);
    actual.linear_mps = rampTowards(actual.linear_mps, now.command.linear_mps, decel, decel, dt);
    actual.angular_radps = rampTowards(actual.angular_radps, now.command.angular_radps, rot_accel, rot_accel, dt);
    pose = testing::integrate(pose, actual, dt);
    least_m = std::min(least_m, bodyGapToWall_m(pose));
  }
  EXPECT_GT(least_m, 0.03);  // the commanded turn, passed as it was, left 7 mm
  EXPECT_EQ(actual.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(actual.angular_radps, -0.75);  // turning on the spot once standing
}

TEST(SafetyLayer, AStandingRobotMayStillTurnOnTheSpotBesideTheWall) {
  const SafetyLayer safety;
  const LaserScan scan = fakeScan({}, {obliqueWall()}, 0.0);
  for (const VelocityCommand& base : {VelocityCommand{}, VelocityCommand{0.02, 0.0}}) {
    const SafetyVerdict v = safety.apply({0.0, -0.75}, &scan, 0.0, base);
    EXPECT_FALSE(v.turn_held);
    EXPECT_FALSE(v.limited);
    EXPECT_DOUBLE_EQ(v.command.angular_radps, -0.75);
  }
}

// Braking straight at a wall: no turn rate brakes better, so the verdict is the one a standing base would get.
TEST(SafetyLayer, BrakingStraightWhileCoastingIsUnchanged) {
  const SafetyLayer safety;
  const LaserScan scan = wallAhead(0.49);  // the whole way across, 0.23 m ahead of the body
  const VelocityCommand coasting{0.39, 0.0};
  for (const VelocityCommand& c : {VelocityCommand{}, VelocityCommand{0.2, 0.0}, VelocityCommand{0.36, 0.0}}) {
    const SafetyVerdict standing = safety.apply(c, &scan, 0.0);
    const SafetyVerdict v = safety.apply(c, &scan, 0.0, coasting);
    EXPECT_FALSE(v.turn_held) << c.linear_mps;
    EXPECT_EQ(v.limited, standing.limited);
    EXPECT_DOUBLE_EQ(v.command.linear_mps, standing.command.linear_mps);
    EXPECT_DOUBLE_EQ(v.command.angular_radps, 0.0);
  }
}

// The test the issue asks for: the map is empty, the planner and follower would drive on at full speed, and a
// box that is on no map stands in the way. The robot stops short of it.
TEST(SafetyLayer, AnObstacleThatIsNotOnTheMapStopsTheRobot) {
  const SafetyLayer safety;
  const std::vector<Segment> box{{3.0, -0.3, 3.0, 0.3}, {3.0, 0.3, 3.4, 0.3}, {3.4, 0.3, 3.4, -0.3}, {3.4, -0.3, 3.0, -0.3}};
  Pose2D pose{0.0, 0.0, 0.0};
  VelocityCommand actual;
  const double dt = 0.05, decel = SafetyOptions{}.decel_mps2;
  for (double t = 0.0; t < 20.0; t += dt) {
    const LaserScan scan = fakeScan(pose, box, t);
    const SafetyVerdict v = safety.apply({0.6, 0.0}, &scan, t);  // the navigator insists on full speed
    // The base ramps towards the command within its deceleration, as the Pioneer does.
    actual.linear_mps = std::clamp(v.command.linear_mps, actual.linear_mps - decel * dt, actual.linear_mps + 0.3 * dt);
    pose = testing::integrate(pose, actual, dt);
  }
  EXPECT_EQ(actual.linear_mps, 0.0);
  const double gap_m = 3.0 - pose.x_m - SafetyOptions{}.robot_radius_m;
  EXPECT_GT(gap_m, 0.0);   // no contact
  EXPECT_LT(gap_m, 0.25);  // and it did drive up to the box rather than stop at the start
}

}  // namespace
}  // namespace slamr::nav
