#pragma once
// Where the cycle-closure test gets its readings: a CARMEN log, or a world driven along a script in-process
// (which also gives the ground truth). Shared by `slamr closure` and the workstation's Evaluate menu.
#include <cstdint>
#include <string>

#include "app/slamr/closure_job.h"
#include "app/slamr/tag_outputs.h"
#include "core/common/log_sink.h"
#include "core/common/result.h"
#include "core/sim/noise_profile.h"

namespace slamr::cli {

// world_arg / drive_arg: a shipped name, or a file path (anything with '/' or '.'). The world's tag labels go
// into names (when given) so outputs can show them.
// noise: the simulator's noise profile (core/sim/noise_profile.h); ideal is the simulator as it always was.
Result<ClosureInput> simulatedClosureInput(const std::string& world_arg, const std::string& drive_arg,
                                           std::uint64_t seed, TagNames* names = nullptr,
                                           sim::NoiseProfile noise = sim::NoiseProfile::Ideal);

// Every measurement of the log, in file order; reader warnings go to log.
Result<ClosureInput> loggedClosureInput(const std::string& path, const LogSink& log);

}  // namespace slamr::cli
