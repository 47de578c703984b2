#include "core/nav/navigator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/nav/testing/fake_scan.h"
#include "core/nav/testing/synthetic_grid.h"
#include "core/nav/testing/unicycle.h"

namespace slamr::nav {
namespace {

using testing::Segment;

constexpr double kDt_s = 0.05;
constexpr double kDeg = std::numbers::pi / 180.0;

// A little world for the navigator: boxes that are on the map and/or seen by the laser, a base that ramps
// towards its command within the Pioneer's accelerations, and the navigator stepped at 20 Hz.
class Harness {
 public:
  explicit Harness(Pose2D start, double side_m = 8.0, const NavigatorOptions& options = {})
      : m_navigator(options), m_pose(start) {
    auto grid = testing::makeGrid(static_cast<int>(side_m / 0.05), static_cast<int>(side_m / 0.05), 0.05);
    testing::paintBorderWalls(grid);
    m_grid = std::make_shared<GridSnapshot>(std::move(grid));
    const double s = side_m - 0.025;
    m_seen = {{0.025, 0.025, s, 0.025}, {s, 0.025, s, s}, {s, s, 0.025, s}, {0.025, s, 0.025, 0.025}};
  }

  void addBox(double x0, double y0, double x1, double y1, bool on_map, bool seen) {
    if (on_map) {
      auto grid = std::make_shared<GridSnapshot>(*m_grid);  // a new snapshot: the map changed
      testing::paintOccupied(*grid, x0, y0, x1, y1);
      m_grid = std::move(grid);
    }
    if (seen) {
      m_seen.push_back({x0, y0, x1, y0});
      m_seen.push_back({x1, y0, x1, y1});
      m_seen.push_back({x1, y1, x0, y1});
      m_seen.push_back({x0, y1, x0, y0});
      m_boxes.push_back({x0, y0, x1, y1});
    }
  }
  void paintUnknown(double x0, double y0, double x1, double y1) {
    auto grid = std::make_shared<GridSnapshot>(*m_grid);
    testing::paintBox(*grid, x0, y0, x1, y1, GridSnapshot::kUnknown);
    m_grid = std::move(grid);
  }

  NavOutput stepOnce() {
    const LaserScan scan = testing::fakeScan(m_pose, m_seen, m_time_s);
    const NavOutput out = m_navigator.step({m_time_s, m_pose, &scan, m_grid});
    const auto towards = [](double from, double to, double rate) { return std::clamp(to, from - rate * kDt_s, from + rate * kDt_s); };
    m_velocity = {towards(m_velocity.linear_mps, out.command.linear_mps, 0.3),
                  towards(m_velocity.angular_radps, out.command.angular_radps, 100.0 * kDeg)};
    m_pose = testing::integrate(m_pose, m_velocity, kDt_s);
    m_time_s += kDt_s;
    for (const Segment& b : m_boxes) m_min_gap_m = std::min(m_min_gap_m, gapToBox(b));
    m_last = out;
    return out;
  }

  // Steps until the navigator is done (Reached, Failed, Idle) and the base has stopped, or max_time_s passes.
  NavOutput run(double max_time_s = 120.0) {
    const double end = m_time_s + max_time_s;
    while (m_time_s < end) {
      const NavOutput out = stepOnce();
      const bool done = out.state == NavState::Reached || out.state == NavState::Failed || out.state == NavState::Idle;
      if (done && m_velocity.isStop()) return out;
    }
    return m_last;
  }
  void runFor(double seconds) {
    for (double t = 0.0; t < seconds; t += kDt_s) stepOnce();
  }

  Navigator& navigator() { return m_navigator; }
  const Pose2D& pose() const { return m_pose; }
  const VelocityCommand& velocity() const { return m_velocity; }
  double minGapToBoxes_m() const { return m_min_gap_m; }
  double time_s() const { return m_time_s; }

 private:
  // Distance from the robot's body to a box given as its corners (x0, y0, x1, y1).
  double gapToBox(const Segment& b) const {
    const double dx = std::max({b.x0_m - m_pose.x_m, 0.0, m_pose.x_m - b.x1_m});
    const double dy = std::max({b.y0_m - m_pose.y_m, 0.0, m_pose.y_m - b.y1_m});
    return std::hypot(dx, dy) - SafetyOptions{}.robot_radius_m;
  }

  Navigator m_navigator;
  std::shared_ptr<const GridSnapshot> m_grid;
  std::vector<Segment> m_seen;
  std::vector<Segment> m_boxes;
  Pose2D m_pose;
  VelocityCommand m_velocity;
  double m_time_s = 0.0;
  double m_min_gap_m = 1e9;
  NavOutput m_last;
};

TEST(Navigator, GoesAroundAWallToAPointAndTurnsToTheHeading) {
  Harness h({1.0, 1.0, 0.0});
  h.addBox(3.5, 0.0, 3.7, 5.5, true, true);
  h.navigator().setGoal(NavGoal::point(6.0, 1.0, 90.0 * kDeg));
  const NavOutput out = h.run();
  ASSERT_EQ(out.state, NavState::Reached) << out.reason;
  EXPECT_LT(std::hypot(h.pose().x_m - 6.0, h.pose().y_m - 1.0), 0.15);
  EXPECT_LT(std::abs(normalizeAngle(h.pose().heading_rad - 90.0 * kDeg)), 10.0 * kDeg);
  EXPECT_GT(h.minGapToBoxes_m(), 0.0);
}

TEST(Navigator, FailsAtOnceForAGoalInUnknownSpace) {
  Harness h({1.0, 1.0, 0.0});
  h.paintUnknown(5.0, 5.0, 7.9, 7.9);
  h.navigator().setGoal(NavGoal::point(6.5, 6.5));
  const NavOutput out = h.run(5.0);
  EXPECT_EQ(out.state, NavState::Failed);
  EXPECT_EQ(out.reason, "no path: the goal is in unknown space");
}

TEST(Navigator, FailsForATagNotOnTheMapYet) {
  Harness h({1.0, 1.0, 0.0});
  h.navigator().setGoal(NavGoal::tag("planta", std::nullopt));
  const NavOutput out = h.run(5.0);
  EXPECT_EQ(out.state, NavState::Failed);
  EXPECT_EQ(out.reason, "tag not on the map yet: planta");
}

TEST(Navigator, DrivesToATagsApproachPoseFacingTheObject) {
  Harness h({1.0, 1.0, 0.0});
  h.addBox(5.8, 5.8, 6.2, 6.2, true, true);  // the tagged object, its landmark at the centre
  h.navigator().setGoal(NavGoal::tag("planta", std::pair{6.0, 6.0}));
  const NavOutput out = h.run();
  ASSERT_EQ(out.state, NavState::Reached) << out.reason;
  const Pose2D target = *h.navigator().target();
  EXPECT_LT(std::hypot(h.pose().x_m - target.x_m, h.pose().y_m - target.y_m), 0.15);
  EXPECT_LT(std::abs(normalizeAngle(h.pose().heading_rad - target.heading_rad)), 10.0 * kDeg);
  const double to_object = std::atan2(6.0 - h.pose().y_m, 6.0 - h.pose().x_m);
  EXPECT_LT(std::abs(normalizeAngle(h.pose().heading_rad - to_object)), 10.0 * kDeg);
  EXPECT_GT(h.minGapToBoxes_m(), 0.0);
}

TEST(Navigator, CancelMidPathStopsAndForgetsTheGoal) {
  Harness h({1.0, 1.0, 0.0});
  h.navigator().setGoal(NavGoal::point(7.0, 7.0));
  h.runFor(4.0);
  ASSERT_EQ(h.navigator().state(), NavState::Following);
  ASSERT_GT(h.velocity().linear_mps, 0.2);
  h.navigator().cancel();
  const NavOutput out = h.stepOnce();
  EXPECT_EQ(out.state, NavState::Idle);
  EXPECT_TRUE(out.command.isStop());
  EXPECT_FALSE(h.navigator().goal().has_value());
  h.runFor(3.0);
  EXPECT_TRUE(h.velocity().isStop());
}

TEST(Navigator, EmergencyStopMidPathHoldsUntilANewGoal) {
  Harness h({1.0, 1.0, 0.0});
  h.navigator().setGoal(NavGoal::point(7.0, 7.0));
  h.runFor(4.0);
  ASSERT_EQ(h.navigator().state(), NavState::Following);
  h.navigator().emergencyStop();
  const NavOutput out = h.stepOnce();
  EXPECT_EQ(out.state, NavState::Failed);
  EXPECT_EQ(out.reason, "emergency stop");
  EXPECT_TRUE(out.command.isStop());
  h.runFor(5.0);
  EXPECT_TRUE(h.velocity().isStop());
  const Pose2D stopped = h.pose();
  h.runFor(2.0);
  EXPECT_EQ(h.pose().x_m, stopped.x_m);
  h.navigator().setGoal(NavGoal::point(7.0, 7.0));
  const NavOutput resumed = h.run();
  EXPECT_EQ(resumed.state, NavState::Reached) << resumed.reason;
}

TEST(Navigator, AnObstacleOnlyTheLaserSeesStopsTheRobotThenItFailsBlocked) {
  // A corridor 1.2 m wide, blocked by something the map does not have (a person, a box put down since).
  Harness h({1.0, 4.0, 0.0});
  h.addBox(0.0, 0.0, 7.95, 3.4, true, true);
  h.addBox(0.0, 4.6, 7.95, 7.95, true, true);
  h.addBox(4.0, 3.4, 4.3, 4.6, false, true);
  h.navigator().setGoal(NavGoal::point(7.0, 4.0));
  const NavOutput out = h.run(60.0);
  EXPECT_EQ(out.state, NavState::Failed);
  EXPECT_EQ(out.reason, "blocked for 10 s");
  EXPECT_LT(h.pose().x_m, 4.0 - 0.26);
  EXPECT_GT(h.minGapToBoxes_m(), 0.0);  // never touched it
}

// Driving in, the robot sees more of the tagged object and of what stands beside it: the object's inflation grows
// over the approach it chose, and the sides next to it narrow. The approach steps back on its own side; chosen
// afresh it would go to the object's far side (and the robot would drive round the object).
TEST(Navigator, AKeptTagApproachTheInflationGrowsOverStepsBackOnItsSide) {
  const auto approachAfterTheMapFillsIn = [](double step_back_m, Pose2D& first) {
    NavigatorOptions options;
    options.approach_step_back_m = step_back_m;
    Harness h({1.0, 6.0, 0.0}, 10.0, options);
    h.addBox(5.8, 5.8, 6.2, 6.2, true, true);
    h.navigator().setGoal(NavGoal::tag("planta", std::pair{6.0, 6.0}));
    h.runFor(2.0);
    first = *h.navigator().target();
    h.addBox(5.55, 5.55, 6.45, 6.45, true, true);  // the whole outline: 0.25 m larger all round
    h.addBox(4.9, 6.6, 5.5, 7.2, true, true);      // and two cabinets beside the approach
    h.addBox(4.9, 4.8, 5.5, 5.4, true, true);
    h.runFor(2.0);
    return *h.navigator().target();
  };
  Pose2D first;
  const Pose2D kept = approachAfterTheMapFillsIn(NavigatorOptions{}.approach_step_back_m, first);
  EXPECT_LT(first.x_m, 6.0);  // the near (west) side
  EXPECT_NEAR(kept.heading_rad, first.heading_rad, 1e-9);
  EXPECT_LT(kept.x_m, first.x_m);  // further out on the same line
  EXPECT_NEAR(kept.y_m, first.y_m + (kept.x_m - first.x_m) * std::tan(first.heading_rad), 1e-6);
  const Pose2D afresh = approachAfterTheMapFillsIn(0.0, first);
  EXPECT_GT(afresh.x_m, 6.0);  // without it: the far side
}

TEST(Navigator, ReplansWhenTheMapShowsANewWall) {
  Harness h({1.0, 4.0, 0.0});
  h.navigator().setGoal(NavGoal::point(7.0, 4.0));
  h.runFor(2.0);
  ASSERT_EQ(h.navigator().state(), NavState::Following);
  // The map now shows a wall across the straight line, with a way round to the north.
  h.addBox(4.0, 0.0, 4.2, 5.5, true, true);
  const NavOutput out = h.run();
  ASSERT_EQ(out.state, NavState::Reached) << out.reason;
  EXPECT_GT(h.minGapToBoxes_m(), 0.0);
}

// Recovery backs off blind (the laser does not see behind): not into what the map shows there. Boxes on both
// sides of the robot, a wall ahead only the laser sees: it stops, turns towards either box, and must not back into
// the other one.
TEST(Navigator, RecoveryDoesNotBackIntoWhatTheMapShowsBehind) {
  Harness h({2.0, 3.0, 0.0});
  h.addBox(1.0, 3.30, 3.0, 3.6, true, true);   // 0.04 m above the body
  h.addBox(1.0, 2.4, 3.0, 2.70, true, true);   // 0.04 m below it
  h.addBox(2.45, 0.0, 2.6, 8.0, false, true);  // ahead, not on the map
  h.navigator().setGoal(NavGoal::point(5.0, 3.0));
  h.run(60.0);
  EXPECT_GT(h.minGapToBoxes_m(), 0.0);
}

// Stopped by something only the laser sees, with an object on the map right behind: recovery turns, and since it
// may not back off it replans at once instead of waiting out the back-off phase while the blocked clock runs.
TEST(Navigator, RecoveryThatMayNotBackOffReplansRightAfterTheTurn) {
  Harness h({2.0, 3.0, 0.0});
  h.addBox(1.2, 2.5, 1.68, 3.5, true, true);   // behind: 6 cm from the body
  h.addBox(2.32, 2.0, 2.5, 4.0, false, true);  // ahead, not on the map: 6 cm from the body
  h.navigator().setGoal(NavGoal::point(6.0, 3.0));
  double recovering_s = 0.0;
  while (h.time_s() < 20.0 && h.navigator().state() != NavState::Failed) {
    h.stepOnce();
    if (h.navigator().state() == NavState::Recovering) recovering_s += kDt_s;
  }
  EXPECT_GT(recovering_s, 0.0);
  // A quarter turn at 0.5 rad/s is about 3.2 s; with the back-off phase waited out it was over 8 s per recovery.
  EXPECT_LT(recovering_s, 7.0);
  EXPECT_GT(h.minGapToBoxes_m(), 0.0);
}

// The laser's ray update leaves free cells just behind a wall it hit, beside the unknown beyond: a frontier whose
// goal is on the floor inside. Once the robot has stood there it is done with: explore ends back at the start
// instead of returning to the wall for ever.
TEST(Navigator, ExploreGivesUpAFrontierBehindAWallOnceItsGoalIsReached) {
  Harness h({1.0, 3.0, 0.0}, 6.0);
  h.addBox(4.0, 0.0, 4.1, 6.0, true, true);
  h.paintUnknown(4.3, 0.05, 5.95, 5.95);  // never seen: only the band x = 4.1 .. 4.3 behind the wall is free
  h.navigator().setGoal(NavGoal::explore());
  const NavOutput out = h.run(300.0);
  ASSERT_EQ(out.state, NavState::Reached) << out.reason << " at t = " << h.time_s();
  EXPECT_LT(std::hypot(h.pose().x_m - 1.0, h.pose().y_m - 3.0), 0.15);
  EXPECT_GT(h.minGapToBoxes_m(), 0.0);
}

// The map fills in while the robot drives to a frontier: an object appears beside the goal, whose inflation now
// covers it. The goal moves to the nearest cell the robot can stand on; planning to the old one failed "inside an
// obstacle" and the frontier was given up half way (57 of office_loop's 120 frontier choices).
TEST(Navigator, ExploreMovesAKeptFrontierGoalTheInflationGrowsOver) {
  Harness h({1.0, 3.0, 0.0}, 6.0);
  h.paintUnknown(4.5, 0.05, 5.95, 5.95);  // unmapped beyond x = 4.5: one long frontier
  h.navigator().setGoal(NavGoal::explore());
  h.runFor(1.0);
  ASSERT_EQ(h.navigator().state(), NavState::Following);
  ASSERT_TRUE(h.navigator().target().has_value());
  const Pose2D before = *h.navigator().target();
  const auto object = [&] {
    h.addBox(before.x_m - 0.2, before.y_m + 0.05, before.x_m + 0.02, before.y_m + 0.25, true, false);
  };
  object();
  h.runFor(2.5);
  object();  // a later snapshot (the map changes every second while the robot drives): the replan is due
  h.runFor(0.5);
  ASSERT_TRUE(h.navigator().target().has_value());
  const Pose2D after = *h.navigator().target();
  EXPECT_NE(h.navigator().state(), NavState::Failed) << h.navigator().reason();
  EXPECT_LT(std::hypot(after.x_m - before.x_m, after.y_m - before.y_m), NavigatorOptions{}.return_search_m)
      << "target moved from " << before.x_m << ", " << before.y_m << " to " << after.x_m << ", " << after.y_m;
  EXPECT_TRUE(h.navigator().costMap()->traversableAt(after.x_m, after.y_m));
}

// Explore ends back at its start; when the start lies inside an object's inflation (gen_mixed_4's and
// gen_mixed_10's do: the robot stood there, the inflation keeps a margin beyond the body), the return goal is the
// traversable cell nearest it, which the planner can reach and the robot can stop at.
TEST(Navigator, ExploreReturnsToTheNearestFreeCellWhenItsStartLiesInAnInflation) {
  Harness h({1.0, 3.0, 0.0}, 6.0);
  h.addBox(1.3, 2.5, 1.5, 3.5, true, true);  // 0.04 m from the body: inside the 0.36 m inflation
  h.navigator().setGoal(NavGoal::explore());
  const NavOutput out = h.run(60.0);
  ASSERT_EQ(out.state, NavState::Reached) << out.reason;
  ASSERT_TRUE(h.navigator().target().has_value());
  const Pose2D target = *h.navigator().target();
  ASSERT_NE(h.navigator().costMap(), nullptr);
  EXPECT_TRUE(h.navigator().costMap()->traversableAt(target.x_m, target.y_m));
  EXPECT_LT(std::hypot(target.x_m - 1.0, target.y_m - 3.0), NavigatorOptions{}.return_search_m);
  EXPECT_LT(std::hypot(h.pose().x_m - target.x_m, h.pose().y_m - target.y_m), 0.15);
  EXPECT_GT(h.minGapToBoxes_m(), 0.0);
}

// Explore on a map that is only known where a 2 m, 360° range sensor has looked (ray-cast on the true grid each
// second): frontier after frontier, then back to the start; nearly all the reachable floor ends up known.
constexpr double kRange_m = 2.0;

class RevealedMap {
 public:
  explicit RevealedMap(const GridSnapshot& truth) : m_truth(truth), m_known(truth) {
    std::fill(m_known.cells.begin(), m_known.cells.end(), GridSnapshot::kUnknown);
  }
  std::shared_ptr<const GridSnapshot> look(const Pose2D& from) {
    const double res = m_truth.resolution_m;
    for (int k = 0; k < 720; ++k) {
      const double a = k * std::numbers::pi / 360.0;
      for (double d = 0.0; d < kRange_m; d += 0.5 * res) {
        const int c = static_cast<int>((from.x_m + d * std::cos(a)) / res), r = static_cast<int>((from.y_m + d * std::sin(a)) / res);
        if (c < 0 || r < 0 || c >= m_truth.width_cells || r >= m_truth.height_cells) break;
        const std::size_t i = static_cast<std::size_t>(r * m_truth.width_cells + c);
        m_known.cells[i] = m_truth.cells[i];
        if (m_truth.cells[i] == GridSnapshot::kOccupied) break;
      }
    }
    return std::make_shared<const GridSnapshot>(m_known);
  }
  const GridSnapshot& known() const { return m_known; }

 private:
  GridSnapshot m_truth;
  GridSnapshot m_known;
};

TEST(Navigator, ExploresTwoRoomsThenReturnsToTheStart) {
  // Two 4 m x 6 m rooms joined by a 1.2 m door; the robot starts in the left one.
  GridSnapshot truth = testing::makeGrid(160, 120, 0.05);
  testing::paintBorderWalls(truth);
  testing::paintOccupied(truth, 4.0, 0.0, 4.1, 2.4);
  testing::paintOccupied(truth, 4.0, 3.6, 4.1, 6.0);
  testing::paintOccupied(truth, 6.0, 4.0, 6.6, 4.6);  // a cabinet in the right room
  RevealedMap map(truth);
  Navigator navigator;
  const Pose2D start{1.0, 1.0, 0.0};
  Pose2D pose = start;
  VelocityCommand velocity;
  auto grid = map.look(pose);
  navigator.setGoal(NavGoal::explore());
  NavOutput out;
  double t = 0.0;
  for (; t < 600.0; t += kDt_s) {
    if (std::fmod(t, 1.0) < kDt_s) grid = map.look(pose);
    const LaserScan scan = testing::fakeScan(pose, {}, t);  // the laser sees nothing unexpected here
    out = navigator.step({t, pose, &scan, grid});
    const auto towards = [](double from, double to, double rate) { return std::clamp(to, from - rate * kDt_s, from + rate * kDt_s); };
    velocity = {towards(velocity.linear_mps, out.command.linear_mps, 0.3), towards(velocity.angular_radps, out.command.angular_radps, 1.7)};
    pose = testing::integrate(pose, velocity, kDt_s);
    ASSERT_NE(truth.at(static_cast<int>(pose.x_m / 0.05), static_cast<int>(pose.y_m / 0.05)), GridSnapshot::kOccupied);
    if (out.state == NavState::Reached || out.state == NavState::Failed) break;
  }
  ASSERT_EQ(out.state, NavState::Reached) << out.reason << " at t = " << t;
  EXPECT_LT(std::hypot(pose.x_m - start.x_m, pose.y_m - start.y_m), 0.15);
  // Coverage of the floor the robot's centre could reach (free cells 0.3 m or more from the walls).
  const CostMap reachable = *CostMap::build(truth, {});
  int known = 0, total = 0;
  for (int r = 0; r < truth.height_cells; ++r)
    for (int c = 0; c < truth.width_cells; ++c)
      if (reachable.traversable(c, r)) {
        ++total;
        known += map.known().at(c, r) != GridSnapshot::kUnknown;
      }
  EXPECT_GE(known, 0.95 * total) << known << " of " << total;
}

}  // namespace
}  // namespace slamr::nav
