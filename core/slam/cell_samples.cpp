#include "core/slam/cell_samples.h"

#include <cmath>
#include <cstdint>
#include <limits>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define SLAMR_CELL_SAMPLES_AVX2 1
#endif

namespace slamr {

CellPlacement cellPlacement(const OccupancyGrid& grid, const Pose2D& robot_pose) {
  const double c = std::cos(robot_pose.heading_rad), s = std::sin(robot_pose.heading_rad);
  const double inv_res = 1.0 / grid.resolution_m();
  return {grid.cellX(robot_pose.x_m), grid.cellY(robot_pose.y_m), c * inv_res, s * inv_res};
}

void sampleHitsPlain(const OccupancyGrid& grid, const Point2f* hits, std::size_t count,
                     const CellPlacement& placement, double* out) {
  const CellPlacement& t = placement;
  for (std::size_t k = 0; k < count; ++k) {
    const Point2f& p = hits[k];
    out[k] = grid.sample(t.ox + t.cr * p.x_m - t.sr * p.y_m, t.oy + t.sr * p.x_m + t.cr * p.y_m);
  }
}

#ifdef SLAMR_CELL_SAMPLES_AVX2

namespace {

// Four hits at once. Operation for operation the scalar expression (no FMA: this target has none, so nothing
// can be contracted); a group with any hit off the grid's interior goes through the scalar sample instead.
__attribute__((target("avx2"))) void sampleHitsAvx2(const OccupancyGrid& grid, const Point2f* hits,
                                                    std::size_t count, const CellPlacement& t, double* out) {
  const __m256d ox = _mm256_set1_pd(t.ox), oy = _mm256_set1_pd(t.oy);
  const __m256d cr = _mm256_set1_pd(t.cr), sr = _mm256_set1_pd(t.sr);
  const __m256d half = _mm256_set1_pd(0.5), zero = _mm256_setzero_pd();
  // i + 1 < width with i = floor(u) integral is floor(u) < width − 1, which a double compares exactly.
  const __m256d max_u = _mm256_set1_pd(grid.width() - 1.0), max_v = _mm256_set1_pd(grid.height() - 1.0);
  const __m128i width = _mm_set1_epi32(grid.width()), low16 = _mm_set1_epi32(0xFFFF);
  const int* cells = reinterpret_cast<const int*>(grid.cells());
  std::size_t k = 0;
  for (; k + 4 <= count; k += 4) {
    // x0 y0 x1 y1 | x2 y2 x3 y3 as doubles, then x and y in lane order 0 2 1 3 (undone at the store).
    const __m256 xy = _mm256_loadu_ps(&hits[k].x_m);
    const __m256d a = _mm256_cvtps_pd(_mm256_castps256_ps128(xy)), b = _mm256_cvtps_pd(_mm256_extractf128_ps(xy, 1));
    const __m256d px = _mm256_unpacklo_pd(a, b), py = _mm256_unpackhi_pd(a, b);
    const __m256d cx = _mm256_sub_pd(_mm256_add_pd(ox, _mm256_mul_pd(cr, px)), _mm256_mul_pd(sr, py));
    const __m256d cy = _mm256_add_pd(_mm256_add_pd(oy, _mm256_mul_pd(sr, px)), _mm256_mul_pd(cr, py));
    const __m256d u = _mm256_sub_pd(cx, half), v = _mm256_sub_pd(cy, half);
    const __m256d fu = _mm256_floor_pd(u), fv = _mm256_floor_pd(v);
    // Ordered compares: a NaN fails them and takes the scalar path, as it takes sampleSlow there.
    const __m256d inside = _mm256_and_pd(
        _mm256_and_pd(_mm256_cmp_pd(fu, zero, _CMP_GE_OQ), _mm256_cmp_pd(fu, max_u, _CMP_LT_OQ)),
        _mm256_and_pd(_mm256_cmp_pd(fv, zero, _CMP_GE_OQ), _mm256_cmp_pd(fv, max_v, _CMP_LT_OQ)));
    if (_mm256_movemask_pd(inside) != 0xF) {
      sampleHitsPlain(grid, hits + k, 4, t, out + k);
      continue;
    }
    const __m128i i = _mm256_cvttpd_epi32(fu), j = _mm256_cvttpd_epi32(fv);
    const __m128i index = _mm_add_epi32(_mm_mullo_epi32(j, width), i);
    // One 32-bit read gives a cell and its right neighbour (little-endian: the left one in the low half).
    const __m128i row0 = _mm_i32gather_epi32(cells, index, 2);
    const __m128i row1 = _mm_i32gather_epi32(cells, _mm_add_epi32(index, width), 2);
    const __m256d p00 = _mm256_cvtepi32_pd(_mm_and_si128(row0, low16));
    const __m256d p10 = _mm256_cvtepi32_pd(_mm_srli_epi32(row0, 16));
    const __m256d p01 = _mm256_cvtepi32_pd(_mm_and_si128(row1, low16));
    const __m256d p11 = _mm256_cvtepi32_pd(_mm_srli_epi32(row1, 16));
    const __m256d tx = _mm256_sub_pd(u, fu), ty = _mm256_sub_pd(v, fv);
    const __m256d bottom = _mm256_add_pd(p00, _mm256_mul_pd(tx, _mm256_sub_pd(p10, p00)));
    const __m256d top = _mm256_add_pd(p01, _mm256_mul_pd(tx, _mm256_sub_pd(p11, p01)));
    const __m256d value = _mm256_add_pd(bottom, _mm256_mul_pd(ty, _mm256_sub_pd(top, bottom)));
    _mm256_storeu_pd(out + k, _mm256_permute4x64_pd(value, 0xD8));  // lanes 0 2 1 3 back to 0 1 2 3
  }
  sampleHitsPlain(grid, hits + k, count - k, t, out + k);
}

// The gathers index cells with 32-bit offsets: a grid too large for them keeps the plain loop.
bool fitsInt32Offsets(const OccupancyGrid& grid) {
  const auto cells = static_cast<std::int64_t>(grid.width()) * (grid.height() + 1);
  return cells < std::numeric_limits<std::int32_t>::max();
}

}  // namespace

bool sampleHitsVectorised() {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
}

void sampleHits(const OccupancyGrid& grid, const Point2f* hits, std::size_t count, const CellPlacement& placement,
                double* out) {
  if (sampleHitsVectorised() && fitsInt32Offsets(grid)) {
    sampleHitsAvx2(grid, hits, count, placement, out);
  } else {
    sampleHitsPlain(grid, hits, count, placement, out);
  }
}

#else

bool sampleHitsVectorised() { return false; }

void sampleHits(const OccupancyGrid& grid, const Point2f* hits, std::size_t count, const CellPlacement& placement,
                double* out) {
  sampleHitsPlain(grid, hits, count, placement, out);
}

#endif

}  // namespace slamr
