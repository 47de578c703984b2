// The realistic noise profile: each extra does what docs/simulator.md says, and the ideal profile (the default)
// leaves the simulator exactly as it was.
#include "core/sim/noise_profile.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "core/sim/sim_recording.h"
#include "core/sim/world_catalog.h"

namespace slamr::sim {
namespace {

constexpr double kPi = std::numbers::pi;

UrgOptions noiselessAtCentre() {
  UrgOptions o;
  o.sigma_near_m = 0.0;
  o.sigma_far_fraction = 0.0;
  o.dropout_probability = 0.0;
  o.mount = Pose2D{};
  return o;
}

// What a run gave, reduced to comparable numbers: every range, odometry pose and tag read in order.
std::vector<double> fingerprint(const SimRecording& rec) {
  std::vector<double> out;
  for (const Measurement& m : rec.measurements) {
    if (const auto* s = std::get_if<LaserScan>(&m)) {
      out.insert(out.end(), s->ranges_m.begin(), s->ranges_m.end());
      out.push_back(s->odometry_pose.heading_rad);
    } else if (const auto* o = std::get_if<OdometryReading>(&m)) {
      out.push_back(o->pose.x_m);
      out.push_back(o->pose.heading_rad);
    } else {
      out.push_back(std::get<TagRead>(m).time_s);
    }
  }
  return out;
}

// Integer sums of a recording: ranges and odometry in mm (headings in µrad), the tag reads, the measurements.
std::array<long long, 4> checksum(const SimRecording& rec) {
  std::array<long long, 4> sum{0, 0, 0, static_cast<long long>(rec.measurements.size())};
  for (const Measurement& m : rec.measurements) {
    if (const auto* s = std::get_if<LaserScan>(&m)) {
      for (float r : s->ranges_m) sum[0] += std::llround(r * 1000.0);
      sum[1] += std::llround(s->odometry_pose.heading_rad * 1e6);
    } else if (const auto* o = std::get_if<OdometryReading>(&m)) {
      sum[1] += std::llround(o->pose.x_m * 1000.0) + std::llround(o->pose.y_m * 1000.0);
    } else {
      ++sum[2];
    }
  }
  return sum;
}

// The default options (the ideal profile) give exactly the recording the simulator gave before the realistic
// extras existed: the sums below were taken from the simulator of commit 8e1572e on this lap.
TEST(NoiseProfile, DefaultsGiveTheSimulatorAsItWas) {
  auto world = loadWorldByName("square_8_objects");
  auto drive = loadDriveByName("square_8_objects_cycle");
  ASSERT_TRUE(world && drive);
  const std::array<long long, 4> before{264613336, 32064644, 8, 486};
  EXPECT_EQ(checksum(recordDrive(*world, *drive, SimRunnerOptions{})), before);
}

TEST(NoiseProfile, NamesReadBack) {
  for (NoiseProfile p : {NoiseProfile::Ideal, NoiseProfile::Realistic})
    EXPECT_EQ(noiseProfileFromName(noiseProfileName(p)), p);
  EXPECT_FALSE(noiseProfileFromName("noisy"));
}

TEST(NoiseProfile, IdealIsTodaysSimulatorByteForByte) {
  auto world = loadWorldByName("square_8_objects");
  auto drive = loadDriveByName("square_8_objects");
  ASSERT_TRUE(world && drive);
  SimRunnerOptions ideal;
  applyNoiseProfile(NoiseProfile::Ideal, ideal);
  const SimRecording a = recordDrive(*world, *drive, SimRunnerOptions{});
  const SimRecording b = recordDrive(*world, *drive, ideal);
  EXPECT_EQ(fingerprint(a), fingerprint(b));
  SimRunnerOptions realistic;
  applyNoiseProfile(NoiseProfile::Realistic, realistic);
  const SimRecording c = recordDrive(*world, *drive, realistic);
  EXPECT_NE(fingerprint(a), fingerprint(c));
}

// A box standing 1 m in front of a wall 3 m away: rays along the box's edge see both faces in their beam.
TEST(UrgModel, MixedPixelsFloatBetweenTheFacesOnlyAtEdges) {
  World w;
  w.walls = {{{3, -5}, {3, 5}}};
  w.objects.push_back({"box", ShapeKind::Box, {1.1, 1.0}, 0.2, 2.0, 0.0, 0.0});  // its lower edge at y = 0
  UrgOptions o = noiselessAtCentre();
  o.mixed_pixels = true;
  o.mixed_pixel_probability = 1.0;
  UrgModel urg(o, 3);
  const WorldGeometry g(w);
  int between = 0, elsewhere_changed = 0;
  for (int i = 0; i < 50; ++i) {
    const UrgRawScan scan = urg.scan(g, {0, 0, 0}, 0.0);
    const std::uint32_t front = scan.ranges_mm[384 - 44];  // bearing 0: grazes the box's lower edge
    between += front > 1050 && front < 2950;
    const std::uint32_t right = scan.ranges_mm[384 - 100 - 44];  // well clear of the edge: the wall
    elsewhere_changed += std::abs(static_cast<double>(right) - 3000.0 / std::cos(100 * 2 * kPi / 1024)) > 2.0;
  }
  EXPECT_GT(between, 40);
  EXPECT_EQ(elsewhere_changed, 0);
}

TEST(UrgModel, DarkFacesDropWithRangeAndShinyOnesAtASlant) {
  auto rate = [](Surface surface, Pose2D pose, double bearing_rad) {
    World w;
    w.walls = {{{4, -20}, {4, 20}, surface}};
    UrgOptions o = noiselessAtCentre();
    o.surface_dropouts = true;
    UrgModel urg(o, 11);
    const WorldGeometry g(w);
    const int step = 384 + static_cast<int>(std::lround(bearing_rad * 1024 / (2 * kPi))) - 44;
    int lost = 0;
    for (int i = 0; i < 400; ++i) lost += urg.scan(g, pose, 0.0).ranges_mm[static_cast<std::size_t>(step)] < 20;
    return lost / 400.0;
  };
  EXPECT_EQ(rate(Surface::Matte, {0, 0, 0}, 0.0), 0.0);
  EXPECT_NEAR(rate(Surface::Dark, {3, 0, 0}, 0.0), 0.12, 0.05);  // 1 m
  EXPECT_NEAR(rate(Surface::Dark, {0, 0, 0}, 0.0), 0.48, 0.08);  // 4 m
  EXPECT_LT(rate(Surface::Shiny, {2, 0, 0}, 0.0), 0.08);         // head-on
  EXPECT_NEAR(rate(Surface::Shiny, {2, 0, 0}, 1.2), 0.7, 0.08);  // 69 degrees from the normal
}

TEST(DiffDriveRobot, SkidSteerSlipDiffersFromTurnToTurn) {
  DiffDriveOptions o = pioneer3AtOptions();
  o.odometry = OdometryNoise{1.0, 1.0, 0.0, 0.0, 0.0};
  o.odometry.turn_slip_mean = 0.05;
  o.odometry.turn_slip_sigma = 0.02;
  DiffDriveRobot robot(o, Pose2D{}, 4);
  std::vector<double> ratios;
  for (int turn = 0; turn < 4; ++turn) {
    const double true_before = robot.truePose().heading_rad, odo_before = robot.odometryPose().heading_rad;
    for (int i = 0; i < 100; ++i) {  // about 0.5 rad, then a pause so the next turn draws afresh
      robot.command(0.0, 0.8);
      robot.step(0.01);
    }
    for (int i = 0; i < 200; ++i) {
      robot.command(0.0, 0.0);
      robot.step(0.01);
    }
    ratios.push_back(normalizeAngle(robot.odometryPose().heading_rad - odo_before) /
                     normalizeAngle(robot.truePose().heading_rad - true_before));
  }
  for (double r : ratios) {
    EXPECT_GT(r, 1.0 - 0.03);
    EXPECT_LT(r, 1.0 + 0.13);
  }
  EXPECT_NE(ratios[0], ratios[1]);
  EXPECT_NE(ratios[1], ratios[2]);
}

TEST(Id12Model, AMissedPassStaysMissedUntilTheTagLeaves) {
  World w;
  w.objects.push_back({"a", ShapeKind::Box, {1.0, -0.1}, 0.2, 0.2, 0.0, 0.0});
  w.tags.push_back({"00000000AA", "a", "", Vec2{0.0, 0.1}});
  const WorldGeometry g(w);
  Id12Options o;
  o.mount = Pose2D{};
  o.pass_miss_probability = 0.5;
  Id12Model reader(o, 8);
  int passes_read = 0;
  const int passes = 200;
  for (int pass = 0; pass < passes; ++pass) {
    int reads = 0;
    for (int poll = 0; poll < 20; ++poll) reads += reader.update(g, {1.0, 0.05, 0}, pass * 10.0 + poll * 0.01).has_value();
    EXPECT_FALSE(reader.update(g, {5.0, 5.0, 0}, pass * 10.0 + 5.0));  // out of the field
    EXPECT_LE(reads, 1);
    passes_read += reads;
  }
  EXPECT_NEAR(passes_read / static_cast<double>(passes), 0.5, 0.1);
}

}  // namespace
}  // namespace slamr::sim
