#pragma once
// Shared by the fuzz targets: invariant checks that abort (libFuzzer then saves the input), and the
// ways a byte stream is cut into pieces to test that the streaming decoders are fragment-safe.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

// An invariant the parser promises; on failure libFuzzer writes the input as a crash artifact.
#define SLAMR_FUZZ_CHECK(condition)                                                                   \
  do {                                                                                              \
    if (!(condition)) {                                                                             \
      std::fprintf(stderr, "fuzz invariant failed: %s at %s:%d\n", #condition, __FILE__, __LINE__); \
      std::abort();                                                                                 \
    }                                                                                               \
  } while (0)

namespace slamr::fuzz {

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Cuts `bytes` into pieces of 1..17 bytes from a fixed sequence seeded by the size, so every run of the same
// input cuts it the same way while different inputs split terminators and frames at different places.
inline std::vector<std::string_view> pieces(std::string_view bytes) {
  std::vector<std::string_view> out;
  std::uint32_t state = 0x9E3779B9u ^ static_cast<std::uint32_t>(bytes.size());
  for (std::size_t pos = 0; pos < bytes.size();) {
    state = state * 1664525u + 1013904223u;
    const std::size_t n = std::min<std::size_t>(1 + (state >> 24) % 17, bytes.size() - pos);
    out.push_back(bytes.substr(pos, n));
    pos += n;
  }
  return out;
}

// One piece per byte: the most fragmented delivery a serial port can make.
inline std::vector<std::string_view> singleBytes(std::string_view bytes) {
  std::vector<std::string_view> out;
  for (std::size_t i = 0; i < bytes.size(); ++i) out.push_back(bytes.substr(i, 1));
  return out;
}

}  // namespace slamr::fuzz
