#include "core/slam/outline_cells.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace slamr {
namespace {

// Range noise across a face: the sum of three uniform draws (σ = noise_m, bounded at 3σ). mt19937's output is
// fixed by the standard, so the grids below are the same on every platform.
class FaceNoise {
 public:
  explicit FaceNoise(std::uint32_t seed) : m_rng(seed) {}
  double draw_m(double noise_m) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) sum += uniform();
    // One hit in forty lands anywhere within 8 cm (a far-range return, a pose a little off): rare per cell, but
    // over many laps every cell of that band collects two of them.
    if (m_rng() % 40 == 0) return 0.08 * uniform();
    return sum * noise_m;
  }

 private:
  double uniform() { return 2.0 * (static_cast<double>(m_rng()) / 4294967296.0) - 1.0; }  // in [-1, 1)
  std::mt19937 m_rng;
};

void addHit(OccupancyGrid& hits, double x_m, double y_m) {
  const int col = static_cast<int>(std::floor(hits.cellX(x_m))), row = static_cast<int>(std::floor(hits.cellY(y_m)));
  if (hits.contains(col, row) && hits.at(col, row) < 65535) ++hits.at(col, row);
}

OccupancyGrid emptyHits() {
  OccupancyGrid hits(0.01, 2.0, 0.0, 0.0);
  for (int row = 0; row < hits.height(); ++row)
    for (int col = 0; col < hits.width(); ++col) hits.at(col, row) = 0;
  return hits;
}

// One pass by a face along x at y_m: `scans` scans, each a hit every 5 mm from x0_m to x1_m, with the range noise
// across the face and the pass's own pose offset (a lap's pose differs from the last one's by a centimetre or so).
void passFace(OccupancyGrid& hits, FaceNoise& noise, double x0_m, double x1_m, double y_m, double offset_m, int scans) {
  for (int s = 0; s < scans; ++s)
    for (double x = x0_m; x <= x1_m; x += 0.005) addHit(hits, x, y_m + offset_m + noise.draw_m(0.015));
}

// Two faces 12 cm apart (the sides of two boxes, or a box's back and its wall), driven past `laps` times.
constexpr double kGap_m = 0.12;

OccupancyGrid twoFacesAfter(int laps) {
  OccupancyGrid hits = emptyHits();
  FaceNoise noise(7);
  for (int lap = 0; lap < laps; ++lap) {
    const double offset_m = 0.01 * (lap % 3 - 1);
    passFace(hits, noise, -0.5, 0.5, 0.0, offset_m, 20);
    passFace(hits, noise, -0.5, 0.5, kGap_m, offset_m, 20);
  }
  return hits;
}

bool isObstacle(const OccupancyGrid& outline, double x_m, double y_m) {
  return outline.at(static_cast<int>(std::floor(outline.cellX(x_m))),
                    static_cast<int>(std::floor(outline.cellY(y_m)))) == OccupancyGrid::kObstacle;
}

// Rows between the faces where every column from -0.3 to 0.3 m is free: the gap that keeps the two apart.
int freeRowsBetween(const OccupancyGrid& outline) {
  int rows = 0;
  for (double y = 0.005; y < kGap_m; y += 0.01) {
    bool free = true;
    for (double x = -0.295; x < 0.3 && free; x += 0.01) free = !isObstacle(outline, x, y);
    rows += free ? 1 : 0;
  }
  return rows;
}

OccupancyGrid outlineOf(const OccupancyGrid& hits, const OutlineOptions& options) {
  bool any = false;
  OccupancyGrid outline = outlineFromHits(hits, options, any);
  EXPECT_TRUE(any);
  return outline;
}

TEST(OutlineCells, FacesDoNotThickenOverLaps) {
  const OccupancyGrid one = outlineOf(twoFacesAfter(1), OutlineOptions{});
  const OccupancyGrid eight = outlineOf(twoFacesAfter(8), OutlineOptions{});
  EXPECT_GE(freeRowsBetween(one), 3);
  EXPECT_GE(freeRowsBetween(eight), 2) << "the faces joined";
}

TEST(OutlineCells, CountingHitsAloneJoinsTheFacesOverLaps) {
  // The rule before: every cell hit twice is an obstacle (what a zero peak fraction leaves). One lap keeps the
  // faces apart; eight laps fill the gap, the failure the peak fraction removes.
  OutlineOptions counting;
  counting.peak_fraction = 0.0;
  EXPECT_GE(freeRowsBetween(outlineOf(twoFacesAfter(1), counting)), 3);
  EXPECT_EQ(freeRowsBetween(outlineOf(twoFacesAfter(8), counting)), 0);
}

TEST(OutlineCells, AFaceSeenOnceIsKeptBesideOneSeenOften) {
  OccupancyGrid hits = twoFacesAfter(8);
  // Seen once, from afar, at a slant: two or three hits per cell, 0.3 m from the faces seen eight times.
  for (double x = -0.4; x <= 0.4; x += 0.01) {
    addHit(hits, x, 0.4);
    addHit(hits, x, 0.4);
    if (static_cast<int>(std::lround(x * 100)) % 2 == 0) addHit(hits, x, 0.4);
  }
  const OccupancyGrid outline = outlineOf(hits, OutlineOptions{});
  for (double x = -0.395; x < 0.4; x += 0.01) EXPECT_TRUE(isObstacle(outline, x, 0.4)) << "x " << x;
}

TEST(OutlineCells, OneStrayHitIsNoObstacle) {
  OccupancyGrid hits = emptyHits();
  addHit(hits, 0.3, 0.3);
  bool any = true;
  const OccupancyGrid outline = outlineFromHits(hits, OutlineOptions{}, any);
  EXPECT_FALSE(any);
  EXPECT_FALSE(isObstacle(outline, 0.3, 0.3));
}

// A face seen while driving past (about ten hits a cell), and 5 cm of it two seconds longer while the robot stood
// reading the tag (20 scans, the same beams each time: a hit every 6 mm, each cell hit over and over).
OccupancyGrid faceWithASpike() {
  OccupancyGrid hits = emptyHits();
  FaceNoise noise(3);
  passFace(hits, noise, -0.5, 0.5, 0.0, 0.0, 10);
  for (int s = 0; s < 20; ++s)
    for (double x = 0.0; x < 0.05; x += 0.006) addHit(hits, x, 0.002 * (s % 3));
  return hits;
}

// Columns from -0.2 to 0.25 m with no obstacle cell near the face: gaps that split it.
int gapsInTheFace(const OccupancyGrid& outline) {
  int gaps = 0;
  for (double x = -0.195; x < 0.25; x += 0.01) {
    bool column = false;
    for (double y = -0.025; y < 0.03; y += 0.01) column = column || isObstacle(outline, x, y);
    gaps += column ? 0 : 1;
  }
  return gaps;
}

TEST(OutlineCells, AStandingRobotsSpikeDoesNotBreakItsFace) {
  EXPECT_EQ(gapsInTheFace(outlineOf(faceWithASpike(), OutlineOptions{})), 0);
  // Each cell's own count against its neighbours' peak: beside the spike the face reads as a tail and splits.
  OutlineOptions per_cell;
  per_cell.smooth_radius_m = 0.0;
  EXPECT_GT(gapsInTheFace(outlineOf(faceWithASpike(), per_cell)), 3);
}

}  // namespace
}  // namespace slamr
