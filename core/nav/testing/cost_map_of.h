#pragma once
// The cost map of a test grid, as every navigation test builds it: a failure to build is a test failure (with
// the reason), not a crash. Header-only test helper.
#include <gtest/gtest.h>

#include <utility>

#include "core/nav/cost_map.h"

namespace slamr::nav::testing {

inline CostMap costMapOf(const GridSnapshot& grid, const CostMapOptions& options = {}) {
  auto map = CostMap::build(grid, options);
  EXPECT_TRUE(map) << map.error().message;
  return std::move(*map);
}

}  // namespace slamr::nav::testing
