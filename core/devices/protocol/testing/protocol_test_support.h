#pragma once
// Test helpers shared by the codec tests: byte-stream fragmentation and corruption with a fixed seed.
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace slamr::protocol::testing {

// Splits `bytes` into pieces of 1..max_piece bytes (max_piece 1 gives single bytes).
inline std::vector<std::string> fragments(std::string_view bytes, std::size_t max_piece, std::mt19937& rng) {
  std::vector<std::string> pieces;
  std::uniform_int_distribution<std::size_t> size(1, max_piece);
  for (std::size_t pos = 0; pos < bytes.size();) {
    const std::size_t n = std::min(size(rng), bytes.size() - pos);
    pieces.emplace_back(bytes.substr(pos, n));
    pos += n;
  }
  return pieces;
}

inline std::string randomBytes(std::size_t n, std::mt19937& rng) {
  std::uniform_int_distribution<int> byte(0, 255);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(byte(rng));
  return s;
}

// Replaces about `rate` of the bytes with a different value; returns the corrupted positions.
inline std::vector<std::size_t> corrupt(std::string& bytes, double rate, std::mt19937& rng) {
  std::bernoulli_distribution hit(rate);
  std::uniform_int_distribution<int> delta(1, 255);
  std::vector<std::size_t> positions;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (!hit(rng)) continue;
    bytes[i] = static_cast<char>(static_cast<unsigned char>(bytes[i]) + delta(rng));
    positions.push_back(i);
  }
  return positions;
}

// True when no corrupted position falls in [begin, end).
inline bool intact(const std::vector<std::size_t>& corrupted, std::size_t begin, std::size_t end) {
  for (const std::size_t p : corrupted)
    if (p >= begin && p < end) return false;
  return true;
}

inline std::span<const std::uint8_t> asBytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}
inline std::string asString(std::span<const std::uint8_t> b) {
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

}  // namespace slamr::protocol::testing
