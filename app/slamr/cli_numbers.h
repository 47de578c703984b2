#pragma once
// The numbers of `slamr`'s own options (those that are not SLAM options, which the option table reads): each
// read exactly as its kind and checked against its range, with a message naming the flag, so a typo or an
// overflow is refused rather than rounded or clamped. Qt-free; the CLI11 binding is in cli_options.h.
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace slamr::cli {

// An inclusive range for a real-valued option; `unit` ("m", "s (0 = until stopped)", "") follows the range in
// the message.
struct RealRange {
  double min;
  double max;
  std::string_view unit = "";
};

// A finite number within `range`: "--duration must be between 0 and 1e+07 s, got -3".
Result<double> readReal(std::string_view flag, std::string_view text, const RealRange& range);
// A whole number within [min, max]: "1.5", "1e3" and "0x10" are refused, not rounded or read as hex.
Result<long long> readWhole(std::string_view flag, std::string_view text, long long min, long long max);
// A seed: any unsigned 64-bit integer, read exactly (a double would round it above 2^53).
Result<std::uint64_t> readSeed(std::string_view flag, std::string_view text);
// "0.01..1000 times real time" for --help.
std::string realRangeText(const RealRange& range);

}  // namespace slamr::cli
