#pragma once
// Hokuyo URG-04LX as the SCIP emulator needs it: raw millimetres per step (error codes < 20 for
// no-return rays), plus a converter to slamr::LaserScan. Deterministic for a fixed seed.
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "core/common/pose2d.h"
#include "core/types/measurements.h"
#include "core/sim/world_geometry.h"

namespace slamr::sim {

struct UrgOptions {
  int first_step = 44;        // AMIN
  int last_step = 725;        // AMAX
  int front_step = 384;       // AFRT: straight ahead
  int steps_per_turn = 1024;  // ARES; steps run counter-clockwise seen from above
  int min_range_mm = 20;      // DMIN
  int max_range_mm = 5600;    // DMAX
  double sigma_near_m = 0.010;          // range noise below 1 m
  double sigma_far_fraction = 0.01;     // range noise beyond 1 m, as a fraction of the range
  double dropout_probability = 0.002;   // a ray that returns an error code at random
  std::uint32_t no_return_code = 1;     // nothing within DMAX ("reflected light has low intensity")
  std::uint32_t dropout_code = 7;       // random dropout ("preceding and succeeding steps have errors")
  std::uint32_t too_near_code = 19;     // closer than DMIN ("non-measurable step")
  // The realistic profile's extras (noise_profile.h); all off by default, which keeps the model as it was.
  // Mixed pixels: where the beam's footprint straddles an edge the URG reports a range between the two faces.
  bool mixed_pixels = false;
  double beam_half_width_rad = 2.0 * std::numbers::pi / 1024.0;  // one step each side of the ray
  double mixed_pixel_min_jump_m = 0.05;  // a depth step smaller than this blends into plain range noise
  double mixed_pixel_probability = 0.5;  // of an edge ray coming back mixed rather than on either face
  // Surface dropouts (Surface in world.h): dark faces lose the return with range, shiny ones at a slant.
  bool surface_dropouts = false;
  double dark_dropout_per_m = 0.12;          // no-return probability per metre of range on a dark face
  double shiny_dropout_probability = 0.03;   // shiny face, near head-on
  double shiny_grazing_cos = 0.5;            // beyond 60 degrees from the normal the mirror sends it away
  double shiny_grazing_dropout_probability = 0.7;
  Pose2D mount{0.16, 0.0, 0.0};         // laser in the robot frame (P3-AT: on the top plate, forward)
  std::uint32_t timestamp_offset_ms = 0; // the sensor's own clock at sim time 0
};

struct UrgRawScan {
  double time_s = 0.0;             // sim time of the scan
  std::uint32_t timestamp_ms = 0;  // sensor clock, 24 bits, wraps
  int first_step = 44;
  std::vector<std::uint32_t> ranges_mm;  // one per step first_step..last_step; values < 20 are error codes
};

class UrgModel {
 public:
  UrgModel(const UrgOptions& options, std::uint64_t seed);

  // One scan with the robot at robot_pose (world frame). All rays are cast from that one pose.
  UrgRawScan scan(const WorldGeometry& world, const Pose2D& robot_pose, double time_s);

  const UrgOptions& options() const { return m_options; }

 private:
  std::uint32_t measure(const WorldGeometry& world, Vec2 origin, double angle_rad);
  // The realistic extras on one ray's true range; nullopt = no return. Draws only from m_extra_rng.
  std::optional<double> realisticRange(const WorldGeometry& world, Vec2 origin, double angle_rad, const RayHit& hit);
  std::optional<double> mixedPixel(const WorldGeometry& world, Vec2 origin, double angle_rad, double range_m);
  bool surfaceDropout(const RayHit& hit);

  UrgOptions m_options;
  std::mt19937_64 m_rng;
  std::mt19937_64 m_extra_rng;  // a stream of its own, so the extras off leave every earlier draw unchanged
};

// Bearing of a step in the laser frame: (step - front) * 2π / steps_per_turn.
inline double urgStepAngle_rad(const UrgOptions& options, int step) {
  return (step - options.front_step) * 2.0 * std::numbers::pi / options.steps_per_turn;
}

inline std::size_t urgStepCount(const UrgOptions& options) {
  return static_cast<std::size_t>(options.last_step - options.first_step + 1);
}

// The scan as SLAM consumes it; error codes become 0 (no return, as the URG driver reports them).
LaserScan toLaserScan(const UrgRawScan& raw, const UrgOptions& options);

}  // namespace slamr::sim
