#pragma once
// A laser scan turned into the point sets the matcher and the map update use, in the robot frame.
#include <vector>

#include "core/common/pose2d.h"
#include "core/types/measurements.h"

namespace slamr {

struct Point2f {
  float x_m;
  float y_m;
};

struct ScanRay {
  float bearing_rad;  // in the laser frame
  float range_m;      // hit distance, or the clip distance for a no-return ray
  bool hit;
};

struct ScanPoints {
  Pose2D laser_offset;               // laser mount in the robot frame
  std::vector<Point2f> hits_robot;   // hit points in the robot frame, for matching
  std::vector<ScanRay> rays;         // every usable ray, for the map update
};

struct ScanPointOptions {
  double max_range_m = 30.0;       // hits beyond are treated as no-return
  double no_return_clip_m = 5.0;   // a no-return ray clears free space up to here
  double min_point_spacing_m = 0.0;  // drop hits closer than this to the previous kept hit (matching only)
};

ScanPoints makeScanPoints(const LaserScan& scan, const ScanPointOptions& options);

}  // namespace slamr
