// The navigator end to end on the in-process simulator: square_8_objects is mapped by the SLAM-R estimator
// while the shipped drive script does a lap (so the tags are read), then the navigator, fed only what a real
// robot has (the estimator's pose and map, the latest scan), drives to a tag's approach pose. Checked against
// the simulator's ground truth: where the robot ends up, how it faces the object, and that it never touched
// anything.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "core/nav/navigator.h"
#include "core/nav/truth_measures.h"
#include "core/sim/sim_recording.h"
#include "core/sim/sim_world_runner.h"
#include "core/sim/true_grid.h"
#include "core/sim/world_catalog.h"
#include "core/slam/estimator_factory.h"
#include "core/types/slam_estimator.h"

namespace slamr::nav {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// From the robot's centre to the object's surface (the shipped objects are axis-aligned boxes and cylinders).
double surfaceDistance_m(const sim::WorldObject& object, const Pose2D& robot) {
  const double dx = robot.x_m - object.centre.x_m, dy = robot.y_m - object.centre.y_m;
  if (object.shape == sim::ShapeKind::Cylinder) return std::hypot(dx, dy) - object.radius_m;
  return std::hypot(std::max(std::abs(dx) - 0.5 * object.width_m, 0.0), std::max(std::abs(dy) - 0.5 * object.height_m, 0.0));
}

class SimSession {
 public:
  explicit SimSession(sim::World world)
      : m_world(world), m_runner(std::move(world), sim::SimRunnerOptions{}), m_estimator(createSlamEstimator(SlamOptions{})) {}

  // One scan period of simulation, every output fed to the estimator; true when a scan arrived.
  bool advance() {
    bool scanned = false;
    for (const sim::SimOutput& output : m_runner.advance(m_runner.options().scan_period_s)) {
      const Measurement m = sim::toMeasurement(output, m_runner.options().laser);
      if (const auto* odometry = std::get_if<sim::SimOdometryOutput>(&output)) {
        m_estimator->addOdometry(std::get<OdometryReading>(m));
        if (odometry->stalled && !m_was_stalled) ++m_contacts;
        m_was_stalled = odometry->stalled;
      } else if (std::holds_alternative<sim::SimScanOutput>(output)) {
        m_scan = std::get<LaserScan>(m);
        m_estimator->addScan(m_scan);
        scanned = true;
      } else {
        m_estimator->addTagRead(std::get<TagRead>(m));
      }
    }
    // The workstation's worker publishes map snapshots at a few Hz; once a second is enough here.
    if (m_runner.time_s() - m_snapshot_s >= 1.0 || !m_grid) {
      m_grid = std::make_shared<const GridSnapshot>(m_estimator->mapSnapshot());
      m_snapshot_s = m_runner.time_s();
    }
    return scanned;
  }

  // The map frame is the odometry frame, which starts at the robot's start pose: world = start ⊕ map.
  Pose2D toWorld(const Pose2D& map_pose) const { return m_world.start * map_pose; }
  std::optional<std::pair<double, double>> landmarkOf(const std::string& label) const {
    for (const sim::WorldTag& tag : m_world.tags) {
      if (tag.label != label) continue;
      for (const Landmark& l : m_estimator->landmarks())
        if (l.tag_id == tag.id) return std::pair{l.x_m, l.y_m};
    }
    return std::nullopt;
  }

  sim::SimWorldRunner& runner() { return m_runner; }
  const sim::World& world() const { return m_world; }
  const LaserScan& scan() const { return m_scan; }
  std::shared_ptr<const GridSnapshot> grid() const { return m_grid; }
  Pose2D estimate() const { return m_estimator->pose(); }
  int contacts() const { return m_contacts; }

 private:
  sim::World m_world;
  sim::SimWorldRunner m_runner;
  std::unique_ptr<SlamEstimator> m_estimator;
  LaserScan m_scan;
  std::shared_ptr<const GridSnapshot> m_grid;
  double m_snapshot_s = -1e9;
  int m_contacts = 0;
  bool m_was_stalled = false;
};

// Every tag of the world the lap reads (tag 8 faces the wall in a gap the robot cannot enter).
class NavigatorInSimulator : public ::testing::TestWithParam<const char*> {};

TEST_P(NavigatorInSimulator, DrivesToATagOfSquare8ObjectsOnTheMapItBuilt) {
  const std::string label = GetParam();
  auto world = sim::loadWorldByName("square_8_objects");
  ASSERT_TRUE(world) << world.error().message;
  auto drive = sim::loadDriveByName("square_8_objects");
  ASSERT_TRUE(drive) << drive.error().message;
  SimSession session(*world);

  // Mapping lap: the script drives, the estimator maps and reads the tags.
  session.runner().setAutopilot(std::make_unique<sim::DriveFollower>(*drive));
  while (!session.runner().autopilotFinished() && session.runner().time_s() < 120.0) session.advance();
  ASSERT_TRUE(session.runner().autopilotFinished());
  session.runner().setAutopilot(nullptr);
  for (int i = 0; i < 20; ++i) session.advance();  // coast to a stop, a fresh snapshot

  const auto landmark = session.landmarkOf(label);
  ASSERT_TRUE(landmark) << "tag " << label << " was not read during the lap";
  Navigator navigator;
  navigator.setGoal(NavGoal::tag(label, landmark));
  NavOutput out;
  const double deadline_s = session.runner().time_s() + 120.0;
  while (session.runner().time_s() < deadline_s) {
    if (!session.advance()) continue;
    out = navigator.step({session.runner().time_s(), session.estimate(), &session.scan(), session.grid()});
    session.runner().setVelocityCommand(out.command.linear_mps, out.command.angular_radps);
    if ((out.state == NavState::Reached || out.state == NavState::Failed) && !session.runner().robot().moving()) break;
  }
  ASSERT_EQ(out.state, NavState::Reached) << out.reason;
  EXPECT_EQ(session.contacts(), 0);

  // Against ground truth: the robot stands where the approach pose is (mapped into the world frame)...
  const Pose2D truth = session.runner().robot().truePose();
  const Pose2D approach = session.toWorld(*navigator.target());
  EXPECT_LT(std::hypot(truth.x_m - approach.x_m, truth.y_m - approach.y_m), 0.15);
  EXPECT_LT(std::abs(normalizeAngle(truth.heading_rad - approach.heading_rad)), 10.0 * kDeg);
  // ...which is on the true object's free side, about 0.4 m off its surface, facing it.
  const sim::WorldObject* object = sim::findObject(session.world(), "obj" + label);
  ASSERT_NE(object, nullptr);
  EXPECT_NEAR(surfaceDistance_m(*object, truth), 0.4, 0.15);
  const double to_object = std::atan2(object->centre.y_m - truth.y_m, object->centre.x_m - truth.x_m);
  EXPECT_LT(std::abs(normalizeAngle(truth.heading_rad - to_object)), 15.0 * kDeg);
}

// Explore from the start with nothing mapped: frontier after frontier, then back to the start. Coverage is
// measured on the true world (core/nav/truth_measures.h): of the floor the robot's centre can reach from the start
// (0.36 m or more from every surface), the share the estimator's map has classified (free or occupied, not unknown).
TEST(NavigatorInSimulatorExplore, MapsSquare8ObjectsAndReturnsToTheStart) {
  auto world = sim::loadWorldByName("square_8_objects");
  ASSERT_TRUE(world) << world.error().message;
  SimSession session(*world);
  for (int i = 0; i < 5; ++i) session.advance();  // a first scan and snapshot
  Navigator navigator;
  navigator.setGoal(NavGoal::explore());
  NavOutput out;
  while (session.runner().time_s() < 600.0) {
    if (!session.advance()) continue;
    out = navigator.step({session.runner().time_s(), session.estimate(), &session.scan(), session.grid()});
    session.runner().setVelocityCommand(out.command.linear_mps, out.command.angular_radps);
    if ((out.state == NavState::Reached || out.state == NavState::Failed) && !session.runner().robot().moving()) break;
  }
  ASSERT_EQ(out.state, NavState::Reached) << out.reason;
  EXPECT_EQ(session.contacts(), 0);
  const Pose2D truth = session.runner().robot().truePose();
  EXPECT_LT(std::hypot(truth.x_m - session.world().start.x_m, truth.y_m - session.world().start.y_m), 0.15);
  const Coverage coverage = reachableCoverage(sim::trueOccupancyGrid(session.world()), session.world().start.x_m,
                                              session.world().start.y_m, *session.grid(), session.world().start);
  EXPECT_GE(coverage.fraction(), 0.95) << coverage.known_cells << " of " << coverage.reachable_cells
                                       << " reachable cells known";
}

INSTANTIATE_TEST_SUITE_P(Square8Objects, NavigatorInSimulator, ::testing::Values("1", "2", "3", "4", "5", "6", "7"));
}  // namespace
}  // namespace slamr::nav
