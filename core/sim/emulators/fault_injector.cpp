#include "core/sim/emulators/fault_injector.h"

#include <algorithm>

namespace slamr::sim {

FaultInjector::FaultInjector(const FaultOptions& options, std::uint64_t seed) : m_options(options), m_rng(seed) {}

std::string FaultInjector::apply(std::string_view bytes) {
  m_last_fate = FrameFate::Intact;
  if (!active() || bytes.empty()) return std::string(bytes);
  std::uniform_real_distribution<double> chance(0.0, 1.0);
  std::uniform_int_distribution<int> byte_value(0, 255);
  std::uniform_int_distribution<int> nonzero(1, 255);
  std::string out;
  if (chance(m_rng) < m_options.garbage_probability) {
    const auto max_burst = std::max<std::size_t>(1, m_options.garbage_burst_max_bytes);
    std::uniform_int_distribution<std::size_t> burst(1, max_burst);
    const std::size_t n = burst(m_rng);
    for (std::size_t i = 0; i < n; ++i) out.push_back(static_cast<char>(byte_value(m_rng)));
    m_garbage += n;
    m_last_fate = FrameFate::AfterGarbage;
  }
  out.append(bytes);
  if (m_options.corrupt_fraction > 0.0) {
    for (std::size_t i = out.size() - bytes.size(); i < out.size(); ++i) {
      if (chance(m_rng) >= m_options.corrupt_fraction) continue;
      // XOR with a non-zero value: the byte always changes, so every corruption counts.
      out[i] = static_cast<char>(static_cast<unsigned char>(out[i]) ^ nonzero(m_rng));
      ++m_corrupted;
      m_last_fate = FrameFate::Corrupted;
    }
  }
  return out;
}

}  // namespace slamr::sim
