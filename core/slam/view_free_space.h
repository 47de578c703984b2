#pragma once
// The floor one old scan saw through: for each bearing from the laser, the nearest hit. A point closer to the laser
// than that hit, on a bearing whose neighbours agree, lay on open floor when the scan was taken. The loop search's
// likelihood field knows only where hits were, so a query that puts a wall on such open floor scores no worse there
// than in space no scan ever covered; this is what tells the two apart (loop_closure.h).
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/scan_points.h"

namespace slamr {

struct ViewFreeSpaceOptions {
  // Bearing bins at least this wide, and at least bins_per_beam × the scan's own spacing between beams (the median
  // gap between neighbouring hits): every bin on a wall then holds a hit, on a 0.35° URG as on a 1° SICK log.
  double min_bin_rad = 0.5 * 3.14159265358979323846 / 180.0;
  double bins_per_beam = 1.25;
  // A point counts only this much short of the nearest hit in its bin and both neighbours: the hit's own blur,
  // a grazing wall and the edge of an object beside the ray are not open floor.
  double margin_m = 0.15;
  double min_range_m = 0.1;  // nearer than this to the laser a bearing means little
};

class ViewFreeSpace {
 public:
  // hits_robot in the scan's robot frame; the rays start at laser_offset (the laser's mount in that frame).
  ViewFreeSpace(const std::vector<Point2f>& hits_robot, const Pose2D& laser_offset,
                const ViewFreeSpaceOptions& options = {});

  // Whether (x_m, y_m), in the same robot frame, lay on floor this scan saw free.
  bool sawThrough(double x_m, double y_m) const;

 private:
  int binOf(double bearing_rad) const;

  ViewFreeSpaceOptions m_options;
  double m_bin_rad = 0.0;
  Pose2D m_laser_inverse;
  std::vector<float> m_nearest_m;  // per bin; 0 where no hit fell (nothing seen: not free)
};

}  // namespace slamr
