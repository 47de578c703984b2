#include "app/slamr/navigate_job.h"

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>

#include "app/slamr/navigate_goal.h"
#include "app/slamr/navigate_trace.h"
#include "app/slamr/run_outputs.h"
#include "core/io/map_export.h"
#include "core/nav/navigator.h"
#include "core/sim/drive_follower.h"
#include "core/sim/sim_recording.h"
#include "core/sim/sim_world_runner.h"
#include "core/slam/estimator_factory.h"
#include "core/types/slam_estimator.h"

namespace slamr::cli {

namespace {

constexpr double kLapLimit_s = 1200.0;  // a drive script that has not ended by then is broken

// The simulator and the estimator in one thread: every output goes to the estimator as a device's would.
class InProcessRobot {
 public:
  InProcessRobot(const sim::World& world, const NavigateOptions& options)
      : m_start(world.start), m_runner(world, runnerOptions(options)), m_estimator(createSlamEstimator(options.slam)) {}

  // One scan period; true when a scan arrived. The monitor, when given, sees every true pose.
  bool advance(TruthMonitor* monitor) {
    bool scanned = false;
    for (const sim::SimOutput& output : m_runner.advance(m_runner.options().scan_period_s)) {
      const Measurement m = sim::toMeasurement(output, m_runner.options().laser);
      if (const auto* odometry = std::get_if<sim::SimOdometryOutput>(&output)) {
        m_estimator->addOdometry(std::get<OdometryReading>(m));
        if (monitor) monitor->add(odometry->true_pose, odometry->stalled);
      } else if (const auto* scan = std::get_if<sim::SimScanOutput>(&output)) {
        m_scan = std::get<LaserScan>(m);
        const ScanUpdate update = m_estimator->addScan(m_scan);
        if (!update.rejected) m_poses.push_back({m_scan.time_s, update.pose});
        m_truth[m_scan.time_s] = m_start.inverse() * scan->true_pose;
        scanned = true;
      } else {
        m_estimator->addTagRead(std::get<TagRead>(m));
      }
    }
    // The workstation's worker publishes map snapshots at a few Hz; once a second is what the navigator uses.
    if (m_runner.time_s() - m_snapshot_s >= 1.0 || !m_grid) snapshot();
    return scanned;
  }
  void snapshot() {
    m_grid = std::make_shared<const GridSnapshot>(m_estimator->mapSnapshot());
    m_snapshot_s = m_runner.time_s();
  }

  std::optional<std::pair<double, double>> landmarkOf(const std::string& tag_id) const {
    for (const Landmark& l : m_estimator->landmarks())
      if (l.tag_id == tag_id) return std::pair{l.x_m, l.y_m};
    return std::nullopt;
  }
  // The estimator's (optimised) trajectory and the truth at each of its poses.
  std::vector<TimedPose> trajectory() const {
    std::vector<TimedPose> out;
    for (const auto& [t, pose] : m_estimator->trajectory()) out.push_back({t, pose});
    return out.empty() ? m_poses : out;
  }
  std::vector<TimedPose> truthAt(const std::vector<TimedPose>& trajectory) const {
    std::vector<TimedPose> out;
    for (const TimedPose& p : trajectory)
      if (const auto it = m_truth.find(p.time_s); it != m_truth.end()) out.push_back({p.time_s, it->second});
    return out;
  }

  sim::SimWorldRunner& runner() { return m_runner; }
  const SlamEstimator& estimator() const { return *m_estimator; }
  const LaserScan& scan() const { return m_scan; }
  std::shared_ptr<const GridSnapshot> grid() const { return m_grid; }

 private:
  static sim::SimRunnerOptions runnerOptions(const NavigateOptions& options) {
    sim::SimRunnerOptions o;
    o.seed = options.sim_seed;
    sim::applyNoiseProfile(options.noise, o);
    return o;
  }

  Pose2D m_start;
  sim::SimWorldRunner m_runner;
  std::unique_ptr<SlamEstimator> m_estimator;
  LaserScan m_scan;
  std::shared_ptr<const GridSnapshot> m_grid;
  double m_snapshot_s = -1e9;
  std::vector<TimedPose> m_poses;
  std::map<double, Pose2D> m_truth;
};

Result<double> runLap(InProcessRobot& robot, const sim::DriveScript& drive) {
  robot.runner().setAutopilot(std::make_unique<sim::DriveFollower>(drive));
  while (!robot.runner().autopilotFinished() && robot.runner().time_s() < kLapLimit_s) robot.advance(nullptr);
  if (!robot.runner().autopilotFinished()) return makeError("the mapping lap did not end within 1200 s");
  robot.runner().setAutopilot(nullptr);
  for (int i = 0; i < 20; ++i) robot.advance(nullptr);  // coast to a stop; a fresh snapshot follows
  robot.snapshot();
  return robot.runner().time_s();
}

bool terminal(nav::NavState s) { return s == nav::NavState::Reached || s == nav::NavState::Failed; }

void traceStep(NavTrace& trace, InProcessRobot& robot, const nav::Navigator& navigator, const nav::NavOutput& out,
               double radius_m) {
  const sim::DiffDriveRobot& base = robot.runner().robot();
  const Pose2D truth = base.truePose();
  const double clearance_m = robot.runner().geometry().clearance_m({truth.x_m, truth.y_m}) - radius_m;
  trace.add({robot.runner().time_s(), truth, robot.estimator().pose(), out, base.linear_mps(), base.angular_radps(),
             clearance_m, navigator.target(), static_cast<int>(navigator.frontiers().size())},
            &robot.scan());
}

// Drives the goal to its end (reached, failed, or the timeout) and scores it.
NavigateMeasures runGoal(InProcessRobot& robot, const NavigateSetup& setup, nav::Navigator& navigator,
                         NavTrace* trace) {
  sim::SimWorldRunner& runner = robot.runner();
  const double radius_m = runner.options().robot.body_radius_m;
  TruthMonitor monitor(runner.geometry(), radius_m);
  monitor.add(runner.robot().truePose(), false);
  navigator.setGoal(navGoal(setup.goal, setup.world.start, robot.landmarkOf(setup.goal.tag_id)));
  const double start_s = runner.time_s();
  nav::NavOutput out;
  while (runner.time_s() - start_s < setup.timeout_s) {
    if (!robot.advance(&monitor)) continue;
    out = navigator.step({runner.time_s(), robot.estimator().pose(), &robot.scan(), robot.grid()});
    runner.setVelocityCommand(out.command.linear_mps, out.command.angular_radps);
    if (trace) traceStep(*trace, robot, navigator, out, radius_m);
    if (terminal(out.state) && !runner.robot().moving()) break;
  }
  runner.setVelocityCommand(0.0, 0.0);
  NavigateMeasures m;
  m.time_s = runner.time_s() - start_s;
  m.reached = out.state == nav::NavState::Reached;
  m.reason = terminal(out.state) ? out.reason : "timeout";
  std::optional<Pose2D> target_world;
  if (navigator.target()) target_world = setup.world.start * *navigator.target();
  measureEnd(m, monitor, setup.true_grid, radius_m, target_world, setup.goal.kind == GoalSpec::Kind::Tag);
  if (setup.goal.kind == GoalSpec::Kind::Explore) {
    robot.snapshot();
    m.coverage = exploreCoverage(setup.true_grid, setup.world.start, setup.world.start, *robot.grid());
  }
  return m;
}

}  // namespace

Result<NavigateResult> runNavigate(const NavigateOptions& options) {
  if (options.ptys) return runNavigateOverPtys(options);
  const auto wall_start = std::chrono::steady_clock::now();
  auto setup = prepareNavigate(options.world, options.to, options.drive, options.timeout_s);
  if (!setup) return std::unexpected(setup.error());
  NavigateResult result;
  result.names = setup->names;
  result.lap = setup->lap_name;
  result.timeout_s = setup->timeout_s;
  InProcessRobot robot(setup->world, options);
  for (int i = 0; i < 5; ++i) robot.advance(nullptr);  // a first scan and snapshot
  if (setup->lap) {
    auto lap_s = runLap(robot, *setup->lap);
    if (!lap_s) return std::unexpected(lap_s.error());
    result.lap_s = *lap_s;
  }
  nav::Navigator navigator;
  NavTrace trace;
  result.measures = runGoal(robot, *setup, navigator, options.trace ? &trace : nullptr);
  if (options.trace) result.trace = trace.text();
  result.trajectory = robot.trajectory();
  result.ground_truth = robot.truthAt(result.trajectory);
  result.map = robot.estimator().mapSnapshot();
  result.landmarks = robot.estimator().landmarks();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

Result<void> writeNavigateOutputs(const std::string& dir, const NavigateResult& r, const std::string& title) {
  const FileSinkFactory sinks = diskSinkFactory();
  if (auto w = writeRunOutputs(dir, r.trajectory, r.ground_truth, r.map, sinks); !w) return w;
  const std::filesystem::path base(dir);
  if (auto w = writeWholeFile(sinks, (base / "result.txt").string(),
                              std::string(kResultHeader) + "\n" + resultLine(r.measures) + "\n");
      !w)
    return w;
  if (!r.trace.empty())
    if (auto w = writeWholeFile(sinks, (base / "trace.txt").string(), r.trace); !w) return w;
  return writeTagOutputs(dir, r.map, r.trajectory, tagTable(r.landmarks, r.names), title);
}

}  // namespace slamr::cli
