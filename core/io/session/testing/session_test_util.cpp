#include "core/io/session/testing/session_test_util.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/io/session/measurement_blob.h"

namespace slamr::testing {

LaserScan sampleScan(int i) {
  LaserScan s;
  s.time_s = 100.0 + i;
  s.sensor_time_s = i % 2 ? 7.125 + i : std::numeric_limits<double>::quiet_NaN();
  s.angle_min_rad = -1.5707963267948966;
  s.angle_increment_rad = 0.017453292519943295;
  s.range_min_m = 0.02f;
  s.range_max_m = 30.0f;
  for (int b = 0; b < 181; ++b)
    s.ranges_m.push_back(b == 7 ? std::numeric_limits<float>::quiet_NaN() : 1.0f + 0.001234f * b + i);
  s.laser_offset = {0.1, -0.02, 0.01};
  s.has_odometry = i % 3 != 0;
  s.odometry_pose = {0.3 * i, -0.1 * i, 0.05 * i};
  return s;
}

Measurement sampleMeasurement(int i) {
  const double t = 100.0 + i;
  switch (i % 3) {
    case 0: return sampleScan(i);
    case 1: return OdometryReading{t, Pose2D{0.1 * i, 0.2 * i, 0.3}, 0.5 + i, -0.25};
    default: return TagRead{t, "04" + std::to_string(10000000 + i), i % 2 == 0};
  }
}

std::vector<Measurement> sampleStream(int count) {
  std::vector<Measurement> out;
  for (int i = 0; i < count; ++i) out.push_back(sampleMeasurement(i));
  return out;
}

GridSnapshot sampleGrid() {
  GridSnapshot g;
  g.width_cells = 7;
  g.height_cells = 5;
  g.resolution_m = 0.05;
  g.origin_x_m = -1.25;
  g.origin_y_m = 3.5;
  for (int i = 0; i < g.width_cells * g.height_cells; ++i) g.cells.push_back(static_cast<std::uint16_t>(i * 1871));
  return g;
}

bool sameMeasurement(const Measurement& a, const Measurement& b) {
  return a.index() == b.index() && measurementTime_s(a) == measurementTime_s(b) &&
         encodeMeasurement(a) == encodeMeasurement(b);
}

}  // namespace slamr::testing
