#pragma once
// Value types the SLAM worker hands to the GUI, and their Qt metatype declarations so they can
// travel through queued signals. Snapshots are immutable and shared: the worker never edits one it sent.
#include <QMetaType>

#include <cstdint>
#include <memory>
#include <vector>

#include "core/common/pose2d.h"
#include "core/types/grid_snapshot.h"
#include "core/types/landmark.h"
#include "core/types/measurements.h"
#include "core/types/slam_estimator.h"

namespace slamr {

struct TrajectoryPoint {
  double time_s = 0.0;
  Pose2D pose;
};

using GridSnapshotPtr = std::shared_ptr<const GridSnapshot>;
using LandmarksPtr = std::shared_ptr<const std::vector<Landmark>>;
using TrajectoryPtr = std::shared_ptr<const std::vector<TrajectoryPoint>>;
using LaserScanPtr = std::shared_ptr<const LaserScan>;

// Counters of the worker's input queue and of what it processed since the last reset.
struct WorkerStats {
  std::size_t queued = 0;          // waiting in the input queue now
  std::size_t queue_capacity = 0;  // the bound; beyond it the oldest measurement is dropped
  std::uint64_t dropped = 0;       // measurements dropped because the queue was full
  std::uint64_t scans = 0;         // scans processed
  std::uint64_t integrated_scans = 0;
  std::uint64_t odometry = 0;
  std::uint64_t tag_reads = 0;
  std::uint64_t bad_inputs = 0;    // measurements the estimator refused or repaired (see BadInputStats)
  double last_time_s = 0.0;        // time of the newest processed measurement
};

// Call once before the first cross-thread connection (idempotent).
void registerRuntimeMetaTypes();

}  // namespace slamr

Q_DECLARE_METATYPE(slamr::Pose2D)
Q_DECLARE_METATYPE(slamr::LaserScan)
Q_DECLARE_METATYPE(slamr::OdometryReading)
Q_DECLARE_METATYPE(slamr::TagRead)
Q_DECLARE_METATYPE(slamr::ScanUpdate)
Q_DECLARE_METATYPE(slamr::WorkerStats)
Q_DECLARE_METATYPE(slamr::GridSnapshotPtr)
Q_DECLARE_METATYPE(slamr::LandmarksPtr)
Q_DECLARE_METATYPE(slamr::TrajectoryPtr)
Q_DECLARE_METATYPE(slamr::LaserScanPtr)
