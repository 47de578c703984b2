#pragma once
// One measurement as a (type, time_s, blob) row. The blob is little-endian binary (byte_codec.h) so a
// session gives back exactly what was recorded: CARMEN text would round ranges to mm and drop NaNs and
// the device clock. Layout per type in docs/session_format.md.
#include <cstdint>
#include <span>
#include <vector>

#include "core/common/result.h"
#include "core/types/measurements.h"

namespace slamr {

enum class MeasurementType : int { Laser = 1, Odometry = 2, Tag = 3 };

MeasurementType measurementType(const Measurement& m);
std::vector<std::uint8_t> encodeMeasurement(const Measurement& m);
// The error text names the byte offset; the caller adds the row.
Result<Measurement> decodeMeasurement(int type, double time_s, std::span<const std::uint8_t> blob);

}  // namespace slamr
