#include "bench/synthetic_overlays.h"

#include <cmath>
#include <numbers>

namespace slamr::bench {

LaserScanPtr makeSyntheticScan() {
  auto scan = std::make_shared<LaserScan>();
  constexpr int kBeams = 682;
  scan->angle_min_rad = -120.0 * std::numbers::pi / 180.0;
  scan->angle_increment_rad = 240.0 * std::numbers::pi / 180.0 / (kBeams - 1);
  scan->range_min_m = 0.02f;
  scan->range_max_m = 5.6f;
  scan->ranges_m.resize(kBeams);
  for (int i = 0; i < kBeams; ++i) scan->ranges_m[std::size_t(i)] = float(2.5 + 2.0 * std::abs(std::sin(i * 0.02)));
  return scan;
}

TrajectoryPtr makeSyntheticTrajectory(int poses, double radius_m) {
  auto trajectory = std::make_shared<std::vector<TrajectoryPoint>>();
  trajectory->reserve(std::size_t(poses));
  for (int i = 0; i < poses; ++i) {
    const double a = 2.0 * std::numbers::pi * i / poses;
    const double wobble = 1.0 + 0.1 * std::sin(17.0 * a);  // not a perfect circle: corridors, rooms
    trajectory->push_back({0.1 * i, Pose2D{radius_m * wobble * std::cos(a), radius_m * wobble * std::sin(a), a}});
  }
  return trajectory;
}

std::vector<TagMarker> makeSyntheticTags(int count, double radius_m) {
  std::vector<TagMarker> tags;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * std::numbers::pi * i / count;
    const QString id = QStringLiteral("04%1").arg(i, 8, 16, QLatin1Char('0')).toUpper();
    tags.push_back({id, QStringLiteral("object %1").arg(i + 1), radius_m * std::cos(a), radius_m * std::sin(a)});
  }
  return tags;
}

}  // namespace slamr::bench
