#include "core/slam/cell_samples.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace slamr {
namespace {

// A small grid of arbitrary cell values (so every interpolation term matters) and hits spread over it, its edges
// and beyond, with a few that are not numbers.
class CellSamples : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> value(0, 65535);
    for (int row = 0; row < grid.height(); ++row) {
      for (int col = 0; col < grid.width(); ++col) grid.at(col, row) = static_cast<std::uint16_t>(value(rng));
    }
    std::uniform_real_distribution<float> spread(-2.0f, 2.0f);  // the grid spans ±1.5 m: some fall outside
    for (int k = 0; k < 1001; ++k) hits.push_back({spread(rng), spread(rng)});
    hits[17] = {std::numeric_limits<float>::quiet_NaN(), 0.5f};
    hits[500] = {0.0f, std::numeric_limits<float>::infinity()};
  }

  // Bit for bit: EXPECT_EQ on doubles would call two NaNs different and -0 equal to +0.
  static std::vector<std::uint64_t> bits(const std::vector<double>& values) {
    std::vector<std::uint64_t> out;
    for (const double v : values) out.push_back(std::bit_cast<std::uint64_t>(v));
    return out;
  }

  OccupancyGrid grid{0.1, 3.0, 0.0, 0.0};
  std::vector<Point2f> hits;
};

TEST_F(CellSamples, EqualsTheGridsOwnSampleBitForBitAtEveryPoseAndCount) {
  for (const Pose2D& pose : {Pose2D{0, 0, 0}, Pose2D{0.3, -0.2, 0.7}, Pose2D{-1.2, 1.1, -2.5}, Pose2D{5, 5, 1}}) {
    const CellPlacement placement = cellPlacement(grid, pose);
    std::vector<double> expected;
    for (const Point2f& p : hits) {
      expected.push_back(grid.sample(placement.ox + placement.cr * p.x_m - placement.sr * p.y_m,
                                     placement.oy + placement.sr * p.x_m + placement.cr * p.y_m));
    }
    // Every count, so the four-wide groups and the scalar tail both meet every alignment.
    for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{3}, std::size_t{4}, std::size_t{7},
                                    std::size_t{32}, hits.size()}) {
      std::vector<double> fast(count, -1.0), plain(count, -1.0);
      sampleHits(grid, hits.data(), count, placement, fast.data());
      sampleHitsPlain(grid, hits.data(), count, placement, plain.data());
      const std::vector<double> want(expected.begin(), expected.begin() + static_cast<std::ptrdiff_t>(count));
      EXPECT_EQ(bits(fast), bits(want)) << "count " << count;
      EXPECT_EQ(bits(plain), bits(want)) << "count " << count;
    }
  }
}

TEST_F(CellSamples, ThePlacementIsTheWorldToCellConversion) {
  const Pose2D pose{0.4, -0.3, 0.9};
  const CellPlacement placement = cellPlacement(grid, pose);
  const Point2f p{1.0f, 0.5f};
  double wx = 0.0, wy = 0.0;
  pose.transformPoint(p.x_m, p.y_m, wx, wy);
  EXPECT_NEAR(placement.ox + placement.cr * p.x_m - placement.sr * p.y_m, grid.cellX(wx), 1e-9);
  EXPECT_NEAR(placement.oy + placement.sr * p.x_m + placement.cr * p.y_m, grid.cellY(wy), 1e-9);
}

TEST(CellSamplesCpu, ReportsWhichPathRuns) {
  // Not an assertion on the machine: it records in the test log whether the vectorised path was the one tested.
  std::printf("sampleHits vectorised: %s\n", sampleHitsVectorised() ? "yes (AVX2)" : "no (plain loop)");
  SUCCEED();
}

}  // namespace
}  // namespace slamr
