// `slamr navigate --ptys`: the same goal through the simulator's pseudo-terminals, the real drivers and the
// workstation's SLAM worker (the pieces `slamr live` uses, live_parts.h), in sim time scaled to the wall clock.
// The navigator steps on each pose the worker publishes (one a scan), with the latest scan the laser driver
// delivered, and commands the base through the hub.
#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>

#include <chrono>
#include <mutex>

#include "app/slamr/live_parts.h"
#include "app/slamr/navigate_goal.h"
#include "app/slamr/navigate_job.h"
#include "core/nav/navigator.h"
#include "core/nav/scan_age.h"
#include "core/runtime/device_feed.h"
#include "core/runtime/slam_worker_host.h"
#include "core/sim/world_geometry.h"
#include "core/slam/estimator_factory.h"

namespace slamr::cli {

namespace {

constexpr double kLapLimit_s = 1200.0;
constexpr double kSettle_s = 2.0;  // after the lap, and after the goal's end (the base decelerates)

// The scans as they arrive, for their sensor (sim) times: the truth is looked up by them.
class ScanTap {
 public:
  void operator()(const Measurement& m) {
    if (!std::holds_alternative<LaserScan>(m)) return;
    std::lock_guard lock(m_mutex);
    m_scans.push_back(m);
    m_latest = std::make_shared<const LaserScan>(std::get<LaserScan>(m));
  }
  LaserScanPtr latest() {
    std::lock_guard lock(m_mutex);
    return m_latest;
  }
  std::vector<Measurement> copy() {
    std::lock_guard lock(m_mutex);
    return m_scans;
  }

 private:
  std::mutex m_mutex;
  std::vector<Measurement> m_scans;
  LaserScanPtr m_latest;
};

// What the worker last published, on this thread: the pose at every scan it processed (not throttled, so the
// navigator steps at the scan rate whatever the time scale), the map, landmarks and trajectory at a few Hz.
struct WorkerView {
  Pose2D pose;
  bool fresh_pose = false;
  GridSnapshotPtr map;
  LandmarksPtr landmarks;
  TrajectoryPtr trajectory;

  std::optional<std::pair<double, double>> landmarkOf(const std::string& tag_id) const {
    if (landmarks)
      for (const Landmark& l : *landmarks)
        if (l.tag_id == tag_id) return std::pair{l.x_m, l.y_m};
    return std::nullopt;
  }
};

void listen(SlamWorker* worker, QObject* context, WorkerView& view) {
  QObject::connect(worker, &SlamWorker::poseUpdated, context,
                   [&view](double, Pose2D pose) { view.pose = pose, view.fresh_pose = true; });
  QObject::connect(worker, &SlamWorker::mapUpdated, context, [&view](GridSnapshotPtr m) { view.map = m; });
  QObject::connect(worker, &SlamWorker::landmarksUpdated, context, [&view](LandmarksPtr l) { view.landmarks = l; });
  QObject::connect(worker, &SlamWorker::trajectoryUpdated, context, [&view](TrajectoryPtr t) { view.trajectory = t; });
}

// The run's phases on the sim clock: the lap (until the drive ends and settles), the goal, the settling after it.
struct PtyRun {
  std::optional<double> lap_end_s;
  std::optional<double> goal_start_s;
  std::optional<double> goal_end_s;
  nav::NavOutput last;
  nav::ScanAgeMeter scan_age;  // how old the scan was at each step (sim time): the measured part of the latency
  bool timed_out = false;
  std::string error;
};

// The command's way to the base: the event loop's tick (20 ms), the serial link and the ARCOS emulator's cycle,
// about 50 ms of wall time, so time_scale times that in sim time; plus the one scan period a command holds.
// The scan's own age is measured at each step and added by the safety layer.
nav::NavigatorOptions ptyNavigatorOptions(double time_scale) {
  nav::NavigatorOptions o;
  o.safety.control_latency_s = 0.1 + 0.05 * time_scale;
  return o;
}

bool terminal(nav::NavState s) { return s == nav::NavState::Reached || s == nav::NavState::Failed; }

// One tick of the event loop: moves the run on; false when it is over.
// Where the map frame lies in the world: the truth at the trajectory's first pose (the base's odometry starts
// when the driver opens it, which may be after the lap has begun).
Pose2D worldFromMap(const WorkerView& view, ScanTap& tap, const sim::SimDeviceServer& server, const Pose2D& fallback) {
  const TruthAtPoses at = groundTruthFor(timedPoses(view.trajectory), tap.copy(), server.groundTruth());
  return at.map_from_world ? at.map_from_world->inverse() : fallback;
}

bool tick(PtyRun& run, const NavigateSetup& setup, sim::SimDeviceServer& server, devices::DeviceHub& hub,
          WorkerView& view, ScanTap& tap, nav::Navigator& navigator) {
  const double sim_s = server.simTime_s();
  if (!run.goal_start_s) {
    if (!run.lap_end_s && server.driveFinished()) run.lap_end_s = sim_s;
    if (!run.lap_end_s && sim_s > kLapLimit_s) return run.error = "the mapping lap did not end within 1200 s", false;
    const bool ready =
        view.fresh_pose && view.map && run.lap_end_s && sim_s >= *run.lap_end_s + (setup.lap ? kSettle_s : 0.0);
    if (!ready) return true;
    const Pose2D world_from_map = worldFromMap(view, tap, server, setup.world.start);
    navigator.setGoal(navGoal(setup.goal, world_from_map, view.landmarkOf(setup.goal.tag_id)));
    run.goal_start_s = sim_s;
  }
  if (run.goal_end_s) return sim_s < *run.goal_end_s + kSettle_s;
  if (sim_s - *run.goal_start_s >= setup.timeout_s) {
    run.timed_out = true;
    run.goal_end_s = sim_s;
    hub.stopRobot();
    return true;
  }
  const LaserScanPtr scan = tap.latest();
  if (!view.fresh_pose || !scan) return true;
  view.fresh_pose = false;
  // Stepped at the sim clock's now, not the scan's time: the scan's age (serial link, the worker's queue and
  // matching) is then part of the safety layer's latency, as it is of the robot's motion.
  // scan->time_s is the host's stamp (on the workstation's clock, scaled); the sensor's own stamp is sim time.
  const double age_s = run.scan_age.measure(sim_s, scan->sensor_time_s);
  run.last = navigator.step({nav::agedStepTime_s(*scan, age_s), view.pose, scan.get(), view.map});
  hub.setVelocity(run.last.command.linear_mps, run.last.command.angular_radps);
  if (terminal(run.last.state)) run.goal_end_s = sim_s;
  return true;
}

// The goal's stretch of the simulator's truth through the monitor, then the end measures.
NavigateMeasures measure(const PtyRun& run, const NavigateSetup& setup, const nav::Navigator& navigator,
                         const std::vector<sim::GroundTruthSample>& truth, const Pose2D& world_from_map,
                         const GridSnapshotPtr& map) {
  const sim::WorldGeometry geometry(setup.world);
  const double radius_m = 0.26;  // the P3-AT the server simulates (sim::pioneer3AtOptions)
  TruthMonitor monitor(geometry, radius_m);
  const double from_s = run.goal_start_s.value_or(0.0), to_s = run.goal_end_s.value_or(from_s) + kSettle_s;
  for (const sim::GroundTruthSample& t : truth)
    if (t.time_s >= from_s && t.time_s <= to_s) monitor.add(t.pose, t.stalled);
  NavigateMeasures m;
  m.time_s = run.goal_end_s.value_or(from_s) - from_s;
  m.reached = !run.timed_out && run.last.state == nav::NavState::Reached;
  m.reason = run.timed_out ? "timeout" : run.last.reason;
  std::optional<Pose2D> target_world;
  if (navigator.target()) target_world = world_from_map * *navigator.target();
  measureEnd(m, monitor, setup.true_grid, radius_m, target_world, setup.goal.kind == GoalSpec::Kind::Tag);
  if (setup.goal.kind == GoalSpec::Kind::Explore && map)
    m.coverage = exploreCoverage(setup.true_grid, setup.world.start, world_from_map, *map);
  return m;
}

}  // namespace

Result<NavigateResult> runNavigateOverPtys(const NavigateOptions& options) {
  registerRuntimeMetaTypes();
  devices::registerDeviceMetaTypes();
  const auto wall_start = std::chrono::steady_clock::now();
  auto setup = prepareNavigate(options.world, options.to, options.drive, options.timeout_s);
  if (!setup) return std::unexpected(setup.error());
  if (!(options.time_scale > 0.0)) return makeError("--time-scale must be positive");
  sim::SimServerOptions server_options;
  server_options.time_scale = options.time_scale;
  server_options.seed = options.sim_seed;
  server_options.noise = options.noise;
  server_options.drive = setup->lap;
  auto server = sim::SimDeviceServer::start(setup->world, server_options);
  if (!server) return std::unexpected(server.error());

  SlamWorkerHost host(&createSlamEstimator, options.slam);
  WorkerView view;
  QObject context;
  SlamWorker* worker = host.worker();
  listen(worker, &context, view);
  host.start();
  ScanTap tap;
  nav::Navigator navigator(ptyNavigatorOptions(options.time_scale));
  PtyRun run;
  {
    devices::DeviceHub hub(simHubOptions(**server, options.time_scale));
    feedWorkerFromHub(hub, *worker, [&tap](const Measurement& m) { tap(m); });
    hub.start();
    QEventLoop loop;
    QTimer timer;
    QObject::connect(&timer, &QTimer::timeout, &loop, [&] {
      if (!tick(run, *setup, **server, hub, view, tap, navigator)) loop.quit();
    });
    timer.start(20);
    loop.exec();
    hub.stopRobot();
    hub.stop();
  }
  QMetaObject::invokeMethod(worker, &SlamWorker::finishInput, Qt::BlockingQueuedConnection);
  QCoreApplication::sendPostedEvents(&context);
  host.stop();
  const auto truth = (*server)->groundTruth();
  (*server)->stop();
  if (!run.error.empty()) return makeError(run.error);

  NavigateResult result;
  result.names = setup->names;
  result.lap = setup->lap_name;
  result.lap_s = run.lap_end_s.value_or(0.0);
  result.timeout_s = setup->timeout_s;
  result.trajectory = timedPoses(view.trajectory);
  const TruthAtPoses at_poses = groundTruthFor(result.trajectory, tap.copy(), truth);
  result.ground_truth = at_poses.poses;
  const Pose2D world_from_map = at_poses.map_from_world ? at_poses.map_from_world->inverse() : setup->world.start;
  result.measures = measure(run, *setup, navigator, truth, world_from_map, view.map);
  if (view.map) result.map = *view.map;
  if (view.landmarks) result.landmarks = *view.landmarks;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (run.scan_age.count() > 0) result.scan_age_s = std::pair{run.scan_age.mean_s(), run.scan_age.max_s()};
  return result;
}

}  // namespace slamr::cli
