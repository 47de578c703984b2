#pragma once
// How live devices feed the SLAM worker, the same for the workstation and `slamr live`: each measurement goes from
// the device thread straight into the worker's thread-safe queue (the GUI thread never carries them), and first to
// the tap (the session recorder), so the raw stream is recorded even when SLAM's bounded queue drops one.
#include <functional>

#include "core/types/measurements.h"

namespace slamr {

namespace devices {
class DeviceHub;
}
class SlamWorker;

using MeasurementTap = std::function<void(const Measurement&)>;

void feedWorkerFromHub(devices::DeviceHub& hub, SlamWorker& worker, const MeasurementTap& tap = {});

}  // namespace slamr
