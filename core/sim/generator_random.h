#pragma once
// The world generator's random numbers: a seeded mt19937_64 with draws written out by hand, because the
// standard distributions differ between standard libraries and a seed must give the same world everywhere.
#include <cstdint>
#include <random>

namespace slamr::sim {

// splitmix64: a well-mixed 64-bit value from a seed and a stream number (derived seeds, tag IDs).
inline std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class GeneratorRandom {
 public:
  explicit GeneratorRandom(std::uint64_t seed) : m_engine(mixSeed(seed, 0)) {}

  double unit() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  bool chance(double p) { return unit() < p; }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(m_engine() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  std::uint64_t bits() { return m_engine(); }

 private:
  std::mt19937_64 m_engine;
};

}  // namespace slamr::sim
