#pragma once
// The pieces of the live path that `slamr live` and `slamr navigate --ptys` share: the devices connected to the
// simulator's pseudo-terminals as the workstation connects them, and the simulator's truth at each pose of the
// trajectory the worker published.
#include <optional>
#include <vector>

#include "core/devices/device_hub.h"
#include "core/io/trajectory_io.h"
#include "core/runtime/runtime_types.h"
#include "core/sim/emulators/sim_device_server.h"
#include "core/types/measurements.h"

namespace slamr::cli {

// The devices as the workstation connects them to its simulator (DeviceController::onSimulatorReady).
devices::DeviceHubOptions simHubOptions(const sim::SimDeviceServer& server, double time_scale);

struct TruthAtPoses {
  std::vector<TimedPose> poses;          // the true pose at each trajectory pose, in the trajectory's frame
  std::optional<Pose2D> map_from_world;  // that frame: the trajectory's first pose against its true pose
};

// The simulator's true pose at each trajectory pose. A scan's sensor clock is the URG emulator's millisecond
// counter, which is sim time: so each pose's truth is found through its scan's own sensor time (from `recorded`,
// the scans as they arrived), whatever the host clock did. Then expressed in the frame of the trajectory's first
// pose, as a comparison at the start would be.
TruthAtPoses groundTruthFor(const std::vector<TimedPose>& trajectory, const std::vector<Measurement>& recorded,
                            const std::vector<sim::GroundTruthSample>& truth);

// The worker's published trajectory as the outputs write it (empty for none).
std::vector<TimedPose> timedPoses(const TrajectoryPtr& trajectory);

}  // namespace slamr::cli
