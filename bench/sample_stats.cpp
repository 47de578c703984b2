#include "bench/sample_stats.h"

#include <cstdio>

namespace slamr::bench {

std::string describe(const SampleStats& stats, double threshold_ms) {
  char text[160];
  std::snprintf(text, sizeof text, "median %.3f p99 %.3f max %.3f ms, %zu > %g ms (n=%zu)", stats.median_ms,
                stats.p99_ms, stats.max_ms, stats.over_threshold, threshold_ms, stats.count);
  return text;
}

}  // namespace slamr::bench
