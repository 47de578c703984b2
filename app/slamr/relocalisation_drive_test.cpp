// The relocalisation trial's drive (relocalisation_drive.h): it goes somewhere (a turn on the spot gave the
// symmetric rooms and the office one viewpoint only), stays clear of every surface, fills its time and is the same
// for the same start.
#include "app/slamr/relocalisation_drive.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slamr::cli {
namespace {

// A walled rectangle w × h with its corner at the origin.
sim::World box(double w_m, double h_m) {
  sim::World world;
  world.name = "box";
  const sim::Vec2 a{0, 0}, b{w_m, 0}, c{w_m, h_m}, d{0, h_m};
  world.walls = {{a, b}, {b, c}, {c, d}, {d, a}};
  return world;
}

struct Replayed {
  double duration_s = 0.0;
  double travel_m = 0.0;
  double closest_m = 1e9;
  Pose2D end;
};

// Integrates the velocity steps as a perfect unicycle, checking the clearance every 5 cm of travel.
Replayed replay(const sim::DriveScript& script, const sim::WorldGeometry& geometry, Pose2D pose) {
  Replayed out;
  constexpr double kDt_s = 0.01;
  for (const sim::DriveStep& step : script.steps) {
    EXPECT_EQ(step.kind, sim::DriveStepKind::Velocity);
    out.duration_s += step.c;
    for (double t = 0.0; t < step.c; t += kDt_s) {
      const double dt = std::min(kDt_s, step.c - t);
      pose.heading_rad = normalizeAngle(pose.heading_rad + step.b * dt);
      pose.x_m += std::cos(pose.heading_rad) * step.a * dt;
      pose.y_m += std::sin(pose.heading_rad) * step.a * dt;
      out.travel_m += std::abs(step.a) * dt;
      out.closest_m = std::min(out.closest_m, geometry.clearance_m({pose.x_m, pose.y_m}));
    }
  }
  out.end = pose;
  return out;
}

TEST(RelocalisationDrive, DrivesAcrossTheRoomKeepingClearOfTheWalls) {
  const sim::WorldGeometry geometry(box(6.0, 4.0));
  const Pose2D start{1.0, 1.0, 3.0};  // facing the near wall: the long way is behind-left, inside the view
  const ExploringDriveOptions options;
  const sim::DriveScript script = exploringDrive(geometry, start, options);
  const Replayed r = replay(script, geometry, start);
  EXPECT_NEAR(r.duration_s, options.duration_s, 1e-6);
  EXPECT_GT(r.travel_m, 2.0);  // a turn on the spot travels 0
  EXPECT_GE(r.closest_m, options.body_clearance_m - 0.06);
}

TEST(RelocalisationDrive, TheSameStartMakesTheSameDrive) {
  const sim::WorldGeometry geometry(box(5.0, 5.0));
  const Pose2D start{2.2, 1.3, 0.4};
  EXPECT_EQ(exploringDrive(geometry, start), exploringDrive(geometry, start));
}

TEST(RelocalisationDrive, WithNowhereToGoItTurnsOnTheSpot) {
  const sim::WorldGeometry geometry(box(1.0, 1.0));
  const Pose2D start{0.5, 0.5, 0.0};
  const Replayed r = replay(exploringDrive(geometry, start), geometry, start);
  EXPECT_DOUBLE_EQ(r.travel_m, 0.0);
  EXPECT_NEAR(r.duration_s, ExploringDriveOptions{}.duration_s, 1e-6);
}

TEST(RelocalisationDrive, AFreeRunStopsShortOfTheWallAhead) {
  const sim::WorldGeometry geometry(box(3.0, 3.0));
  const ExploringDriveOptions options;
  // From x = 1 towards the wall at x = 3: free until x = 3 - 0.45 = 2.55, in 5 cm steps.
  EXPECT_NEAR(freeRun_m(geometry, Pose2D{1.0, 1.5, 0.0}, 0.0, options), 1.55, 0.051);
  EXPECT_NEAR(freeRun_m(geometry, Pose2D{1.0, 1.5, 0.0}, 3.141592653589793, options), 0.55, 0.051);
}

}  // namespace
}  // namespace slamr::cli
