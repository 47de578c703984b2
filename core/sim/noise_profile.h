#pragma once
// Named sets of the simulator's noise options. "ideal" is the model as it has always been (Gaussian range noise
// at the URG-04LX datasheet figures, rare random dropouts, wheel odometry without slip, every pass read) and
// stays the default; "realistic" adds what a real P3-AT with a URG-04LX and an ID-12 shows (docs/simulator.md,
// "Noise profiles"): mixed pixels at edges, dropouts on dark and shiny faces, skid-steer slip that differs from
// turn to turn, and tag passes the reader misses.
#include <optional>
#include <string_view>

#include "core/sim/sim_world_runner.h"

namespace slamr::sim {

enum class NoiseProfile { Ideal, Realistic };

std::string_view noiseProfileName(NoiseProfile profile);
std::optional<NoiseProfile> noiseProfileFromName(std::string_view name);  // "ideal" | "realistic"

// Sets the profile's options on top of options (Ideal leaves them untouched); robot geometry and limits stay.
void applyNoiseProfile(NoiseProfile profile, SimRunnerOptions& options);

}  // namespace slamr::sim
