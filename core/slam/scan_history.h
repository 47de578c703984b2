#pragma once
// Every scan the estimator processed, stored relative to a keyframe so that an optimisation of the pose graph
// moves it along: the source of the per-scan trajectory and of map rebuilds.
#include <utility>
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/occupancy_grid.h"
#include "core/slam/pose_graph.h"
#include "core/slam/map_update.h"
#include "core/slam/scan_points.h"

namespace slamr {

class ScanHistory {
 public:
  // keyframe_node < 0: no keyframe yet, `relative` is then the absolute pose.
  void addPose(double time_s, int keyframe_node, const Pose2D& relative);
  // A scan that was written into the map; its rays are kept (packed) to rebuild the map later.
  void addIntegrated(int keyframe_node, const Pose2D& relative, const ScanPoints& points);
  // Forgets the integrated scans anchored to a keyframe (history pruning); returns how many went.
  std::size_t dropIntegrated(int keyframe_node);

  std::size_t size() const { return m_poses.size(); }
  std::size_t integratedCount() const { return m_integrated.size(); }
  std::size_t storedRays() const;  // rays allocated for the integrated scans (their memory, 8 bytes each)
  std::vector<std::pair<double, Pose2D>> trajectory(const PoseGraph& graph) const;

  // A fresh tinySLAM map from every integrated scan at its corrected pose (eq. 3 replayed).
  // The grid starts as the original did (same size and centre) so cells keep their lattice.
  OccupancyGrid rebuild(const PoseGraph& graph, double resolution_m, double initial_size_m, double centre_x_m,
                        double centre_y_m, const MapUpdateOptions& options) const;

 private:
  struct Anchored {
    int keyframe_node;
    Pose2D relative;
  };
  // A ray in 8 bytes instead of 12: a no-return ray is stored with a negated range (ranges are > 0), so the
  // unpacked scan is bit-identical to the one that was integrated.
  struct PackedRay {
    float bearing_rad;
    float signed_range_m;
  };
  struct Integrated {
    Anchored anchor;
    Pose2D laser_offset;
    std::vector<PackedRay> rays;
  };
  static Pose2D resolve(const PoseGraph& graph, const Anchored& a);

  std::vector<std::pair<double, Anchored>> m_poses;
  std::vector<Integrated> m_integrated;  // in anchor order (anchors only grow)
};

}  // namespace slamr
