#pragma once
// SLAM-R: the tinySLAM-shaped estimator. One hypothesis of the pose S, the map M, and the RFID landmarks R; a
// keyframe pose graph with loop closures keeps M globally consistent. This class is the thin builder (as
// Cartographer's GlobalTrajectoryBuilder) joining the front end (local_trajectory_builder.h: prediction,
// matching, integration) to the back end (pose_graph_back_end.h: keyframes, loops, tag constraints,
// optimisation); it also holds what both read: the input guard, the tag tracker and the read-time motion.
// See docs/algorithm.md for how each term of the paper's equations maps to this code.
#include <optional>
#include <utility>
#include <vector>

#include "core/slam/back_end_stats.h"
#include "core/slam/estimator_factory.h"
#include "core/slam/input_guard.h"
#include "core/slam/local_trajectory_builder.h"
#include "core/slam/pose_graph_back_end.h"
#include "core/slam/read_time_motion.h"
#include "core/slam/rfid_landmarks.h"
#include "core/types/slam_estimator.h"
#include "core/slam/tag_consistency.h"

namespace slamr {

class SlamREstimator final : public SlamEstimator {
 public:
  explicit SlamREstimator(const SlamOptions& options);

  void addOdometry(const OdometryReading& odometry) override;
  ScanUpdate addScan(const LaserScan& scan) override;
  void addTagRead(const TagRead& read) override;
  bool continueAt(const Pose2D& map_pose) override;

  Pose2D pose() const override { return m_front.pose(); }
  GridSnapshot mapSnapshot() const override { return m_front.grid().snapshot(); }
  std::vector<Landmark> landmarks() const override { return m_tags.landmarks(&m_front.grid()); }
  const SlamOptions& options() const override { return m_options; }
  std::vector<std::pair<double, Pose2D>> trajectory() const override;
  void setLogSink(LogSink sink) override { m_guard.setLogSink(std::move(sink)); }
  BadInputStats badInputs() const override { return m_guard.stats(); }

  const OccupancyGrid& grid() const { return m_front.grid(); }
  const PoseGraph& poseGraph() const { return m_back.graph(); }
  const std::vector<Keyframe>& keyframes() const { return m_back.keyframes(); }
  const BackEndStats& backEndStats() const { return m_back.stats(); }
  const ScanHistory& history() const { return m_back.history(); }

  // Adds an external constraint between two keyframe nodes (the RFID re-read hook) and re-optimises.
  void addConstraint(const PoseGraphEdge& edge);
  // Optimises the graph now and, if it moved, rebuilds the map and re-anchors the current pose.
  void optimizeNow();

 private:
  void keyframeIfNeeded(double time_s, const ScanPoints& points);
  void follow(std::optional<GraphCorrection> correction);
  void anchorNewTag(const std::string& tag_id);

  SlamOptions m_options;
  InputGuard m_guard;  // validates every measurement at the entry points
  LocalTrajectoryBuilder m_front;
  PoseGraphBackEnd m_back;
  LandmarkTracker m_tags;            // R: RFID landmarks (rfid_landmarks.h)
  MovedTagGate m_moved_tags;         // a re-read the laser places elsewhere is a moved object (tag_consistency.h)
  bool m_last_scan_matched = false;  // the pose is laser-supported (the gate's condition), not odometry alone
  ReadTimeMotion m_read_motion;  // moves a tag read's pose from the last scan to the read's own time
  std::optional<Pose2D> m_latest_odometry;  // newest ODOM reading, for scans that carry none
};

}  // namespace slamr
