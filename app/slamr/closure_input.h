#pragma once
// Where the cycle-closure test gets its readings: a CARMEN log, or a world driven along a script in-process
// (which also gives the ground truth). Shared by `slamr closure` and the workstation's Evaluate menu.
#include <cstdint>
#include <string>

#include "app/slamr/closure_job.h"
#include "app/slamr/tag_outputs.h"
#include "core/common/log_sink.h"
#include "core/common/result.h"
#include "core/sim/drive_script.h"
#include "core/sim/world.h"
#include "core/slam/odometry_track.h"
#include "core/sim/noise_profile.h"

namespace slamr::cli {

// A shipped name, or a file path (anything with '/' or '.').
Result<sim::World> loadWorld(const std::string& name_or_path);
Result<sim::DriveScript> loadDrive(const std::string& name_or_path);

// world_arg / drive_arg: a shipped name, or a file path (anything with '/' or '.'). The world's tag labels go
// into names (when given) so outputs can show them.
// noise: the simulator's noise profile (core/sim/noise_profile.h); ideal is the simulator as it always was.
Result<ClosureInput> simulatedClosureInput(const std::string& world_arg, const std::string& drive_arg,
                                           std::uint64_t seed, TagNames* names = nullptr,
                                           sim::NoiseProfile noise = sim::NoiseProfile::Ideal);

// Every measurement of the log, in file order; reader warnings go to log.
Result<ClosureInput> loggedClosureInput(const std::string& path, const LogSink& log);

// The true pose at every scan of a recorded run, interpolated in `truth` (the simulator's samples, one per SIP):
// at the scan's sensor time when `by_sensor_time` (a live recording: the URG emulator's clock is sim time, the
// truth `slamr sim --ground-truth` writes), else at its time_s (a truth file on the log's own clock, as `slamr live`
// writes). Fails, saying which scan, when a scan lies outside the truth.
Result<void> attachGroundTruth(ClosureInput& input, const std::vector<TimedPose>& truth, bool by_sensor_time);

// Ground-truth samples (anything with time_s and pose: TimedPose, the simulator's GroundTruthSample) as a track
// that interpolates between them, and carries the nearest one up to 0.2 s past either end.
template <typename Samples>
OdometryTrack truthTrack(const Samples& truth) {
  OdometryTrack track({.max_extrapolation_s = 0.2, .keep_s = 1e12});
  for (const auto& t : truth) {
    OdometryReading r;
    r.time_s = t.time_s;
    r.pose = t.pose;
    track.add(t.time_s, r);
  }
  return track;
}
// The world's tagged objects as the true tag positions (and their labels into names when given).
Result<void> attachWorldTags(ClosureInput& input, const std::string& world_arg, TagNames* names = nullptr);

}  // namespace slamr::cli
