#pragma once
// Order statistics of a batch of timings (milliseconds) for the benchmark reports.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace slamr::bench {

struct SampleStats {
  std::size_t count = 0;
  double median_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
  std::size_t over_threshold = 0;  // samples strictly above the threshold given to summarize()
};

// Nearest-rank percentiles; `samples` is copied so the caller's order is kept.
inline SampleStats summarize(std::vector<double> samples, double threshold_ms) {
  SampleStats stats;
  stats.count = samples.size();
  if (samples.empty()) return stats;
  std::sort(samples.begin(), samples.end());
  const auto rank = [&](double q) {
    const auto i = static_cast<std::size_t>(q * static_cast<double>(samples.size() - 1) + 0.5);
    return samples[std::min(i, samples.size() - 1)];
  };
  stats.median_ms = rank(0.5);
  stats.p99_ms = rank(0.99);
  stats.max_ms = samples.back();
  stats.over_threshold = static_cast<std::size_t>(
      samples.end() - std::upper_bound(samples.begin(), samples.end(), threshold_ms));
  return stats;
}

// "median 0.12 p99 3.40 max 18.20 ms, 0 > 20 ms (n=1234)"
std::string describe(const SampleStats& stats, double threshold_ms);

}  // namespace slamr::bench
