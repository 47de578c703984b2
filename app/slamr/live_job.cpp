#include "app/slamr/live_job.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <algorithm>
#include <filesystem>
#include <mutex>

#include "app/slamr/closure_input.h"
#include "app/slamr/live_parts.h"
#include "app/slamr/run_outputs.h"
#include "core/devices/device_hub.h"
#include "core/io/carmen_writer.h"
#include "core/io/map_export.h"
#include "core/io/session/session_writer.h"
#include "core/io/tag_csv.h"
#include "core/runtime/device_feed.h"
#include "core/runtime/slam_worker_host.h"
#include "core/sim/emulators/sim_device_server.h"
#include "core/slam/estimator_factory.h"
#include "core/slam/measurement_pairing.h"

namespace slamr::cli {

namespace {

// What the device threads hand over, kept as it arrives (the session's measurement table) and as the estimator
// takes it (the log): one lock, as the three drivers call in from their own threads.
class LiveTap {
 public:
  LiveTap() : m_pairing([this](const Measurement& m) { m_paired.push_back(m); }) {}
  void operator()(const Measurement& m) {
    std::lock_guard lock(m_mutex);
    m_recorded.push_back(m);
    m_pairing.push(m);
  }
  void finish(LiveResult& out) {
    std::lock_guard lock(m_mutex);
    m_pairing.finish();
    out.recorded = m_recorded;
    out.paired = m_paired;
  }

 private:
  std::mutex m_mutex;
  std::vector<Measurement> m_recorded;
  std::vector<Measurement> m_paired;
  MeasurementPairing m_pairing;
};

}  // namespace

Result<LiveResult> runLive(const LiveOptions& options, const LiveProgress& progress) {
  registerRuntimeMetaTypes();
  devices::registerDeviceMetaTypes();
  auto world = loadWorld(options.world);
  if (!world) return std::unexpected(world.error());
  auto drive = loadDrive(options.drive);
  if (!drive) return std::unexpected(drive.error());
  if (!(options.time_scale > 0.0)) return makeError("--time-scale must be positive");
  sim::SimServerOptions server_options;
  server_options.time_scale = options.time_scale;
  server_options.seed = options.sim_seed;
  server_options.drive = *drive;
  auto server = sim::SimDeviceServer::start(*world, server_options);
  if (!server) return std::unexpected(server.error());

  LiveResult result;
  for (const sim::WorldTag& tag : world->tags)
    if (!tag.label.empty()) result.names[tag.id] = tag.label;
  QElapsedTimer wall;
  wall.start();
  SlamWorkerHost host(&createSlamEstimator, options.slam);
  TrajectoryPtr trajectory;
  GridSnapshotPtr map;
  LandmarksPtr landmarks;
  QObject context;
  SlamWorker* worker = host.worker();
  QObject::connect(worker, &SlamWorker::trajectoryUpdated, &context, [&](TrajectoryPtr t) { trajectory = t; });
  QObject::connect(worker, &SlamWorker::mapUpdated, &context, [&](GridSnapshotPtr m) { map = m; });
  QObject::connect(worker, &SlamWorker::landmarksUpdated, &context, [&](LandmarksPtr l) { landmarks = l; });
  host.start();
  auto tap = std::make_shared<LiveTap>();
  {
    devices::DeviceHub hub(simHubOptions(**server, options.time_scale));
    feedWorkerFromHub(hub, *worker, [tap](const Measurement& m) { (*tap)(m); });
    hub.start();
    QEventLoop loop;
    QTimer tick;
    std::optional<double> finished_at_s;
    QObject::connect(&tick, &QTimer::timeout, &loop, [&] {
      const double sim_s = (*server)->simTime_s();
      if (progress) progress(sim_s, worker->stats());
      if (!finished_at_s && (*server)->driveFinished()) finished_at_s = sim_s;
      if ((finished_at_s && sim_s >= *finished_at_s + options.settle_s) || sim_s >= options.max_sim_s) loop.quit();
    });
    tick.start(50);
    loop.exec();
    result.drive_finished = finished_at_s.has_value();
    result.sim_s = (*server)->simTime_s();
    hub.stop();  // the base says goodbye; nothing more arrives
  }
  // The input has ended: what the runner holds for pairing is mapped, then everything is published.
  QMetaObject::invokeMethod(worker, &SlamWorker::finishInput, Qt::BlockingQueuedConnection);
  QCoreApplication::sendPostedEvents(&context);  // the snapshots finishInput published
  result.worker = worker->stats();
  host.stop();
  tap->finish(result);
  const auto truth = (*server)->groundTruth();
  (*server)->stop();
  result.trajectory = timedPoses(trajectory);
  result.ground_truth = groundTruthFor(result.trajectory, result.recorded, truth).poses;
  if (map) result.map = *map;
  if (landmarks) result.landmarks = *landmarks;
  result.wall_s = static_cast<double>(wall.elapsed()) * 1e-3;
  if (!result.drive_finished) return makeError("the drive did not finish within " + std::to_string(options.max_sim_s) + " s");
  return result;
}

Result<void> writeLiveOutputs(const std::string& dir, const LiveResult& r, const SlamOptions& options) {
  const FileSinkFactory sinks = diskSinkFactory();
  if (auto w = writeRunOutputs(dir, r.trajectory, r.ground_truth, r.map, sinks); !w) return w;
  const std::filesystem::path base(dir);
  if (auto w = exportMapPng(r.map, (base / "map.png").string(), sinks); !w) return w;
  {
    auto sink = sinks((base / "recording.clf").string());
    if (!sink) return std::unexpected(sink.error());
    CarmenWriteOptions carmen;
    carmen.scan_line = CarmenScanLine::RobotLaser;  // keeps the URG's own angles, to the bit
    if (auto w = writeCarmenLog(**sink, r.paired, {}, carmen); !w) return w;
  }
  const std::string session_path = (base / "session.slamr").string();
  std::error_code ec;
  std::filesystem::remove(session_path, ec);  // a fresh session; a missing file is no error
  auto session = SessionWriter::create(session_path);
  if (!session) return std::unexpected(session.error());
  for (const Measurement& m : r.recorded)
    if (auto w = (*session)->append(m); !w) return w;
  const std::vector<TagRecord> tags = tagTable(r.landmarks, r.names);
  if (auto w = (*session)->setTags(tags); !w) return w;
  if (auto w = (*session)->setTrajectory(r.trajectory); !w) return w;
  if (auto w = (*session)->setMap(r.map); !w) return w;
  if (auto w = (*session)->setOptions(options); !w) return w;
  if (auto w = (*session)->close(); !w) return w;
  if (tags.empty()) return {};
  return writeWholeFile(sinks, (base / "tags.csv").string(), formatTagCsv(tags));
}

Result<void> writeLivePictures(const std::string& dir, const LiveResult& r, const std::string& title) {
  return writeMapPictures(dir, r.map, r.trajectory, tagTable(r.landmarks, r.names), title);
}

}  // namespace slamr::cli
