// A session's measurement rows: byte 0 picks the row type, the rest is the blob. Invariants: decoding never
// crashes, and what decodes encodes to a blob that decodes to the same encoding again (flags normalise to 0/1,
// float bits survive, NaN payloads included).
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/io/session/measurement_blob.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int type = data[0] % 5;  // 0 and 4 are not types: they must be refused, not guessed
  const std::span<const std::uint8_t> blob(data + 1, size - 1);
  const auto decoded = slamr::decodeMeasurement(type, 1.5, blob);
  if (!decoded) {
    SLAMR_FUZZ_CHECK(!decoded.error().message.empty());
    return 0;
  }
  SLAMR_FUZZ_CHECK(type >= 1 && type <= 3);
  SLAMR_FUZZ_CHECK(static_cast<int>(slamr::measurementType(*decoded)) == type);
  const auto encoded = slamr::encodeMeasurement(*decoded);
  const auto again = slamr::decodeMeasurement(type, 1.5, encoded);
  SLAMR_FUZZ_CHECK(again.has_value());
  SLAMR_FUZZ_CHECK(slamr::encodeMeasurement(*again) == encoded);
  return 0;
}
