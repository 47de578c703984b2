#include "core/sim/urg_model.h"

#include <cmath>

namespace slamr::sim {

UrgModel::UrgModel(const UrgOptions& options, std::uint64_t seed) : m_options(options), m_rng(seed) {}

UrgRawScan UrgModel::scan(const WorldGeometry& world, const Pose2D& robot_pose, double time_s) {
  const Pose2D laser = robot_pose * m_options.mount;
  UrgRawScan raw;
  raw.time_s = time_s;
  const auto ms = static_cast<std::uint64_t>(std::llround(std::max(0.0, time_s) * 1000.0));
  raw.timestamp_ms = static_cast<std::uint32_t>((ms + m_options.timestamp_offset_ms) & 0xFFFFFFu);
  raw.first_step = m_options.first_step;
  raw.ranges_mm.reserve(urgStepCount(m_options));
  for (int step = m_options.first_step; step <= m_options.last_step; ++step) {
    const double angle = laser.heading_rad + urgStepAngle_rad(m_options, step);
    raw.ranges_mm.push_back(measure(world, {laser.x_m, laser.y_m}, angle));
  }
  return raw;
}

std::uint32_t UrgModel::measure(const WorldGeometry& world, Vec2 origin, double angle_rad) {
  // Random draws happen for every ray, hit or not, so one change in the world does not reshuffle the
  // noise of every later ray (runs stay comparable).
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double dropout = uniform(m_rng);
  const double noise = normal(m_rng);
  if (dropout < m_options.dropout_probability) return m_options.dropout_code;

  const double max_m = m_options.max_range_mm / 1000.0;
  const RayHit hit = world.castRay(origin, angle_rad, max_m * 1.05);
  if (!hit.hit) return m_options.no_return_code;
  const double sigma = hit.range_m < 1.0 ? m_options.sigma_near_m : m_options.sigma_far_fraction * hit.range_m;
  const long long mm = std::llround((hit.range_m + sigma * noise) * 1000.0);
  if (mm < m_options.min_range_mm) return m_options.too_near_code;
  if (mm > m_options.max_range_mm) return m_options.no_return_code;
  return static_cast<std::uint32_t>(mm);
}

LaserScan toLaserScan(const UrgRawScan& raw, const UrgOptions& options) {
  LaserScan scan;
  scan.time_s = raw.time_s;
  scan.sensor_time_s = raw.timestamp_ms / 1000.0;
  scan.angle_min_rad = urgStepAngle_rad(options, raw.first_step);
  scan.angle_increment_rad = 2.0 * std::numbers::pi / options.steps_per_turn;
  scan.range_min_m = static_cast<float>(options.min_range_mm / 1000.0);
  // "at or above range_max is no return": put the limit just past DMAX so a 5600 mm reading stays a hit.
  scan.range_max_m = static_cast<float>((options.max_range_mm + 1) / 1000.0);
  scan.laser_offset = options.mount;
  scan.ranges_m.reserve(raw.ranges_mm.size());
  for (std::uint32_t mm : raw.ranges_mm)
    scan.ranges_m.push_back(mm < 20 ? 0.0f : static_cast<float>(mm / 1000.0));
  return scan;
}

}  // namespace slamr::sim
