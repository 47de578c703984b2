#include "core/nav/path_follower.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/nav/testing/unicycle.h"

namespace slamr::nav {
namespace {

constexpr double kDt_s = 0.05;

NavPath straightPath(double x0, double y0, double x1, double y1, double spacing_m = 0.05) {
  NavPath path;
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, static_cast<int>(length / spacing_m));
  for (int i = 0; i <= n; ++i) path.points.push_back({x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n});
  return path;
}

NavPath lPath() {
  NavPath path = straightPath(0.0, 0.0, 2.0, 0.0);
  const NavPath up = straightPath(2.0, 0.0, 2.0, 1.5);
  path.points.insert(path.points.end(), up.points.begin() + 1, up.points.end());
  return path;
}

struct DriveRun {
  Pose2D final_pose;
  FollowStatus status = FollowStatus::NoPath;
  double max_linear_mps = 0.0;
  double max_angular_radps = 0.0;
  double max_linear_accel_mps2 = 0.0;
  double max_angular_accel_radps2 = 0.0;
  double time_s = 0.0;
};

DriveRun drive(PathFollower& follower, Pose2D pose, double max_time_s = 60.0) {
  DriveRun run;
  VelocityCommand last;
  for (double t = 0.0; t < max_time_s; t += kDt_s) {
    const FollowStep step = follower.step(t, pose);
    run.max_linear_mps = std::max(run.max_linear_mps, std::abs(step.command.linear_mps));
    run.max_angular_radps = std::max(run.max_angular_radps, std::abs(step.command.angular_radps));
    if (t > 0.0) {
      run.max_linear_accel_mps2 = std::max(run.max_linear_accel_mps2, std::abs(step.command.linear_mps - last.linear_mps) / kDt_s);
      run.max_angular_accel_radps2 =
          std::max(run.max_angular_accel_radps2, std::abs(step.command.angular_radps - last.angular_radps) / kDt_s);
    }
    last = step.command;
    pose = testing::integrate(pose, step.command, kDt_s);
    run.status = step.status;
    run.time_s = t;
    if (step.status == FollowStatus::Done && step.command.isStop()) break;
  }
  run.final_pose = pose;
  return run;
}

TEST(PathFollower, DrivesAStraightPathToItsEndWithinTheLimits) {
  PathFollower follower;
  follower.setPath(straightPath(0.0, 0.0, 4.0, 0.0), std::nullopt);
  const DriveRun run = drive(follower, {0.0, 0.0, 0.0});
  EXPECT_EQ(run.status, FollowStatus::Done);
  EXPECT_LT(std::hypot(run.final_pose.x_m - 4.0, run.final_pose.y_m), 0.15);
  const BaseLimits limits;
  EXPECT_LE(run.max_linear_mps, limits.max_linear_mps + 1e-9);
  EXPECT_GT(run.max_linear_mps, 0.5 * limits.max_linear_mps);  // it does speed up on a 4 m leg
  EXPECT_LE(run.max_linear_accel_mps2, limits.linear_accel_mps2 + 1e-6);
}

TEST(PathFollower, FollowsACornerAndEndsAtTheFinalHeading) {
  PathFollower follower;
  const double final_heading = std::numbers::pi;  // face back along -x at the end
  follower.setPath(lPath(), final_heading);
  const DriveRun run = drive(follower, {0.0, 0.0, 0.0});
  ASSERT_EQ(run.status, FollowStatus::Done);
  EXPECT_LT(std::hypot(run.final_pose.x_m - 2.0, run.final_pose.y_m - 1.5), 0.15);
  EXPECT_LT(std::abs(normalizeAngle(run.final_pose.heading_rad - final_heading)), 10.0 * std::numbers::pi / 180.0);
  const BaseLimits limits;
  EXPECT_LE(run.max_angular_radps, limits.max_angular_radps + 1e-9);
  EXPECT_LE(run.max_angular_accel_radps2, limits.angular_accel_radps2 + 1e-6);
}

TEST(PathFollower, TurnsOnTheSpotWhenThePathStartsBehind) {
  PathFollower follower;
  follower.setPath(straightPath(0.0, 0.0, -3.0, 0.0), std::nullopt);
  Pose2D pose{0.0, 0.0, 0.0};
  const FollowStep first = follower.step(0.0, pose);
  EXPECT_EQ(first.command.linear_mps, 0.0);
  EXPECT_NE(first.command.angular_radps, 0.0);
  const DriveRun run = drive(follower, pose);
  EXPECT_EQ(run.status, FollowStatus::Done);
  EXPECT_LT(std::hypot(run.final_pose.x_m + 3.0, run.final_pose.y_m), 0.15);
}

TEST(PathFollower, StaysCloseToThePath) {
  PathFollower follower;
  follower.setPath(lPath(), std::nullopt);
  Pose2D pose{0.0, 0.0, 0.0};
  double worst_m = 0.0;
  for (double t = 0.0; t < 40.0; t += kDt_s) {
    const FollowStep step = follower.step(t, pose);
    pose = testing::integrate(pose, step.command, kDt_s);
    // Distance to the L: to the x axis leg or the x = 2 leg, whichever is nearer.
    const double to_first = pose.x_m <= 2.0 ? std::abs(pose.y_m) : std::hypot(pose.x_m - 2.0, pose.y_m);
    const double to_second = pose.y_m >= 0.0 ? std::abs(pose.x_m - 2.0) : std::hypot(pose.x_m - 2.0, pose.y_m);
    worst_m = std::max(worst_m, std::min(to_first, to_second));
    if (step.status == FollowStatus::Done) break;
  }
  EXPECT_LT(worst_m, 0.15);  // the corner is cut by less than the inflation margin
}

// How far the robot runs on past the corner at x = 5 m of a path along +x that turns there.
double overshoot_m(PathFollower& follower, Pose2D pose) {
  double furthest_x_m = pose.x_m;
  for (double t = 0.0; t < 60.0; t += kDt_s) {
    const FollowStep step = follower.step(t, pose);
    pose = testing::integrate(pose, step.command, kDt_s);
    furthest_x_m = std::max(furthest_x_m, pose.x_m);
    if (step.status == FollowStatus::Done) break;
  }
  return furthest_x_m - 5.0;
}

// A long straight at full speed into a sharp right turn (gen_mixed_6, 4CC398AF8D: at 0.6 m/s the robot cannot
// turn tighter than 0.8 m, and its turn rate ramps up at 1 rad/s², so it ran wide into an object): the follower
// looks along the path and has slowed enough by the corner not to run on past it.
TEST(PathFollower, SlowsBeforeATurnItCannotMakeAtFullSpeed) {
  for (const double turn_rad : {-0.5 * std::numbers::pi, -0.75 * std::numbers::pi}) {
    NavPath path = straightPath(0.0, 0.0, 5.0, 0.0);
    const NavPath out = straightPath(5.0, 0.0, 5.0 + 2.0 * std::cos(turn_rad), 2.0 * std::sin(turn_rad));
    path.points.insert(path.points.end(), out.points.begin() + 1, out.points.end());
    PathFollower follower;
    follower.setPath(path, std::nullopt);
    // Without the look along the path: 0.12 m past a right angle, 0.08 m past 135°.
    EXPECT_LT(overshoot_m(follower, {0.0, 0.0, 0.0}), 0.06) << "turn " << turn_rad;
  }
}

TEST(PathFollower, NoPathMeansStop) {
  PathFollower follower;
  const FollowStep step = follower.step(0.0, {});
  EXPECT_EQ(step.status, FollowStatus::NoPath);
  EXPECT_TRUE(step.command.isStop());
}

}  // namespace
}  // namespace slamr::nav
