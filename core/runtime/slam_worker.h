#pragma once
// The SLAM estimator on its own thread. Producers hand measurements in through a bounded queue
// (thread-safe slots, never blocking); the GUI hears back only through queued signals carrying
// immutable snapshots. The pose goes out at scan rate, the map and the rest at a bounded rate.
#include <QElapsedTimer>
#include <QObject>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "core/runtime/bounded_measurement_queue.h"
#include "core/runtime/runtime_types.h"
#include "core/slam/estimator_runner.h"
#include "core/types/slam_estimator.h"

class QTimer;

namespace slamr {

class Relocaliser;

struct SlamWorkerConfig {
  std::size_t queue_capacity = 4096;
  int map_interval_ms = 200;    // map snapshots at most 5 Hz
  int view_interval_ms = 100;   // laser scan, trajectory and landmarks at most 10 Hz
  int stats_interval_ms = 500;
  int corrected_interval_ms = 1000;  // the back end's corrected trajectory at most 1 Hz (online poses between)
  int batch_size = 32;          // measurements processed before timers get a turn
};

using EstimatorFactory = std::function<std::unique_ptr<SlamEstimator>(const SlamOptions&)>;

class SlamWorker : public QObject {
  Q_OBJECT

 public:
  SlamWorker(EstimatorFactory factory, const SlamOptions& options, const SlamWorkerConfig& config = {},
             QObject* parent = nullptr);
  ~SlamWorker() override;

  // Thread-safe. Enqueues and returns at once; the oldest entry is dropped when the queue is full.
  void submit(Measurement measurement);
  // Thread-safe counters (queue part is live, processing part as of the last processed item).
  WorkerStats stats() const;
  // reset() on the worker's thread, returning once it is done: what is submitted afterwards is kept (a reset
  // queued behind it would throw it away). It blocks the caller for one estimator construction, so the worker's
  // thread must be running and must never be waiting on the caller; on the worker's own thread it resets at once.
  void resetAndWait(const SlamOptions& options);
  // The same blocking hand-over for beginRelocalisation(): what is submitted afterwards relocalises.
  void beginRelocalisationAndWait();
  // The same blocking hand-over for continueAt(): what was submitted before maps first, what is submitted
  // afterwards maps from start_map. For a rebuild's replay thread (the worker never waits on it); the worker's
  // thread must be running (false at once if it has stopped), so join the replay before stopping the worker.
  bool continueAtAndWait(const slamr::Pose2D& start_map);

 public slots:
  // Thread-safe; call directly or through a Qt::DirectConnection so the bound applies.
  void addScan(const slamr::LaserScan& scan) { submit(scan); }
  void addOdometry(const slamr::OdometryReading& odometry) { submit(odometry); }
  void addTagRead(const slamr::TagRead& read) { submit(read); }

  // Worker-thread slots (invoke through queued connections).
  void start();                                 // starts the publishing timers
  void stop();                                  // stops them; call before the thread quits
  void reset(const slamr::SlamOptions& options);  // new estimator, empty queue and trajectory
  void flush();                                 // process what is queued and publish everything now
  // The input has ended (a replay or rebuild finished, the devices stopped): what the runner still holds for
  // pairing goes to the estimator too, then everything is published. Live data keeps coming otherwise.
  void finishInput();
  void finishWhenIdle();                        // finishInput() once the queue runs dry (a replay's end)
  // A run starting anywhere in the current map (an opened session's): the next measurements relocalise it
  // (core/slam/relocaliser.h) and are held; localised, they map on from the pose found; not localised, they and
  // what follows are dropped until this is called again (Retry) or reset() (Start new map). Never a second copy.
  void beginRelocalisation();
  // A run already localised (a reopened session's record, issue 18): what is queued maps and ends the earlier
  // run, then the estimator continues at start_map, as settleRelocalisation() does once a search accepts.
  bool continueAt(const slamr::Pose2D& start_map);

 signals:
  void poseUpdated(double time_s, slamr::Pose2D pose);
  void scanProcessed(slamr::ScanUpdate update);
  // Every processed scan with the pose it was placed at, unthrottled: what navigation steps on (the view's
  // laserScanUpdated is rate-limited, too slow for a path follower on a faster-than-real-time simulator).
  void scanPosed(slamr::LaserScanPtr scan, slamr::ScanUpdate update);
  void laserScanUpdated(slamr::LaserScanPtr scan, slamr::Pose2D pose);
  void mapUpdated(slamr::GridSnapshotPtr map);
  void landmarksUpdated(slamr::LandmarksPtr landmarks);
  void trajectoryUpdated(slamr::TrajectoryPtr trajectory);
  void statsUpdated(slamr::WorkerStats stats);
  // Bad input the estimator refused or repaired (NaN, odometry jumps, ...), already rate-limited by it.
  void warning(const QString& message);
  // beginRelocalisation() decided: text is Relocalisation::describe() ("localised (score 0.81, …)" or why not).
  // Localised: the run's first scan (data time start_time_s) was taken at start_map, in the map's frame.
  void relocalisationFinished(bool localised, const QString& text, double score, slamr::Pose2D start_map,
                              double start_time_s);

 private:
  void drain();
  void process(const Measurement& measurement);
  void onScanProcessed(const LaserScan& scan, const ScanUpdate& update);
  std::vector<TrajectoryPoint> publishedTrajectory();
  void publishMap();
  void publishView();
  void publishStats();
  void publishAll();
  void adoptEstimator(std::unique_ptr<SlamEstimator> estimator);
  void relocalise(const Measurement& measurement);
  void settleRelocalisation();

  EstimatorFactory m_factory;
  std::unique_ptr<EstimatorRunner> m_runner;  // the estimator, fed on the data's own time (estimator_runner.h)
  SlamWorkerConfig m_config;
  BoundedMeasurementQueue m_queue;
  std::atomic<bool> m_drain_posted{false};

  // Worker-thread state.
  QTimer* m_map_timer = nullptr;
  QTimer* m_view_timer = nullptr;
  QTimer* m_stats_timer = nullptr;
  // What the view shows: the back end's corrected poses as of the last refresh, then the online poses since.
  std::vector<TrajectoryPoint> m_corrected;
  std::size_t m_corrected_scans = 0;  // online poses the corrected part covers
  QElapsedTimer m_corrected_age;
  LaserScanPtr m_last_scan;
  Pose2D m_last_scan_pose;
  bool m_map_dirty = false;
  bool m_view_dirty = false;
  bool m_landmarks_dirty = false;
  std::uint64_t m_tags_published = 0;  // tag reads the estimator had when landmarks were last published
  bool m_finish_when_idle = false;
  std::unique_ptr<Relocaliser> m_relocaliser;  // while localising
  std::vector<Measurement> m_held;             // what the relocaliser saw, mapped once it has localised
  bool m_not_localised = false;                // refused: nothing maps until Retry or Start new map

  // Counters read from other threads.
  std::atomic<std::uint64_t> m_scans{0};
  std::atomic<std::uint64_t> m_integrated{0};
  std::atomic<std::uint64_t> m_odometry{0};
  std::atomic<std::uint64_t> m_tag_reads{0};
  std::atomic<std::uint64_t> m_bad_inputs{0};
  std::atomic<double> m_last_time_s{0.0};
};

}  // namespace slamr
