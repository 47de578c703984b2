#include "core/sim/noise_profile.h"

namespace slamr::sim {

std::string_view noiseProfileName(NoiseProfile profile) {
  return profile == NoiseProfile::Realistic ? "realistic" : "ideal";
}

std::optional<NoiseProfile> noiseProfileFromName(std::string_view name) {
  if (name == "ideal") return NoiseProfile::Ideal;
  if (name == "realistic") return NoiseProfile::Realistic;
  return std::nullopt;
}

// The figures and where they come from are in docs/simulator.md ("Noise profiles").
void applyNoiseProfile(NoiseProfile profile, SimRunnerOptions& options) {
  if (profile == NoiseProfile::Ideal) return;
  UrgOptions& laser = options.laser;
  laser.sigma_near_m = 0.010;      // datasheet: +-10 mm from 60 mm to 1 m
  laser.sigma_far_fraction = 0.01; // datasheet: 1 % of the distance beyond
  laser.mixed_pixels = true;
  laser.surface_dropouts = true;
  OdometryNoise& odometry = options.robot.odometry;
  odometry.turn_slip_mean = 0.04;  // a skid-steer P3-AT counts a few per cent more rotation than it turns
  odometry.turn_slip_sigma = 0.02; // and the floor, speed and load change it from one turn to the next
  options.rfid.pass_miss_probability = 0.1;
}

}  // namespace slamr::sim
