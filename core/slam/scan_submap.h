#pragma once
// The local submap a relocalisation searches with: the hits of the first seconds' scans, each placed by the local
// tinySLAM pose of its scan, kept one per small cell so a robot standing still adds nothing and a long drive
// stays a few hundred points. More of the room than one scan sees is what breaks a symmetric room's tie.
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/scan_points.h"

namespace slamr {

class ScanSubmap {
 public:
  explicit ScanSubmap(double cell_m) : m_cell_m(cell_m) {}

  // hits_robot seen from pose (the submap's frame).
  void addScan(const Pose2D& pose, const std::vector<Point2f>& hits_robot);
  // Every kept point, in the frame of a robot standing at pose (the submap's frame).
  std::vector<Point2f> pointsFrom(const Pose2D& pose) const;
  std::size_t size() const { return m_points.size(); }

 private:
  std::int64_t cellKey(double x_m, double y_m) const;

  double m_cell_m;
  std::unordered_set<std::int64_t> m_cells;
  std::vector<Point2f> m_points;  // the submap's frame, first hit of each cell
};

}  // namespace slamr
