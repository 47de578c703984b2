#include "core/sim/urg_model.h"

#include <algorithm>
#include <cmath>

namespace slamr::sim {

UrgModel::UrgModel(const UrgOptions& options, std::uint64_t seed)
    : m_options(options), m_rng(seed), m_extra_rng(seed ^ 0xA5A5F00DD00DF00Dull) {}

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
  const std::optional<double> range = realisticRange(world, origin, angle_rad, hit);
  if (!range) return m_options.no_return_code;
  const double sigma = *range < 1.0 ? m_options.sigma_near_m : m_options.sigma_far_fraction * *range;
  const long long mm = std::llround((*range + sigma * noise) * 1000.0);
  if (mm < m_options.min_range_mm) return m_options.too_near_code;
  if (mm > m_options.max_range_mm) return m_options.no_return_code;
  return static_cast<std::uint32_t>(mm);
}

std::optional<double> UrgModel::realisticRange(const WorldGeometry& world, Vec2 origin, double angle_rad,
                                               const RayHit& hit) {
  if (m_options.surface_dropouts && surfaceDropout(hit)) return std::nullopt;
  if (m_options.mixed_pixels) return mixedPixel(world, origin, angle_rad, hit.range_m);
  return hit.range_m;
}

// The footprint's two edges are cast as rays of their own; a depth step between them is an edge in the beam,
// and the sensor's phase measurement then averages the two returns into a point floating between the faces.
std::optional<double> UrgModel::mixedPixel(const WorldGeometry& world, Vec2 origin, double angle_rad,
                                           double range_m) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double mixed = uniform(m_extra_rng);
  const double blend = uniform(m_extra_rng);
  const double max_m = m_options.max_range_mm / 1000.0;
  double near_m = range_m, far_m = range_m;
  for (double side : {-1.0, 1.0}) {
    const RayHit edge = world.castRay(origin, angle_rad + side * m_options.beam_half_width_rad, max_m * 1.05);
    if (!edge.hit) continue;  // nothing behind the edge to blend with: the near face alone answers
    near_m = std::min(near_m, edge.range_m);
    far_m = std::max(far_m, edge.range_m);
  }
  if (far_m - near_m < m_options.mixed_pixel_min_jump_m || mixed >= m_options.mixed_pixel_probability) return range_m;
  return near_m + blend * (far_m - near_m);
}

bool UrgModel::surfaceDropout(const RayHit& hit) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double u = uniform(m_extra_rng);
  switch (hit.surface) {
    case Surface::Dark: return u < m_options.dark_dropout_per_m * hit.range_m;
    case Surface::Shiny:
      return u < (hit.incidence_cos < m_options.shiny_grazing_cos ? m_options.shiny_grazing_dropout_probability
                                                                  : m_options.shiny_dropout_probability);
    case Surface::Matte: break;
  }
  return false;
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
