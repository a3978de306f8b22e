#pragma once
// The neighbour-list build's first test of the candidates in one neighbour cell: which may lie
// within the reach bound plus the skin of a particle. Centres and radii are read in cell order
// (copied once per build), and the test is widened by a millionth, far more than rounding, so it
// turns away only candidates the build's exact tests would: on AVX-512 eight candidates at a time,
// their positions stored compressed; elsewhere one at a time, branch-free.
#include <cstdint>
#include <vector>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

#include "core/vec3.hpp"
#include "dem/cell_ordered.hpp"
#include "dem/neighbour_list.hpp"

namespace spreadsim::dem {

// A particle whose candidates are tested: its centre less the periodic shift of the cell looked
// at, and its radius; with the reach bound and the skin.
struct CandidateTest {
  Vec3 centre_less_shift;
  double radius;
  ReachBound reach_bound;
  double skin;
};

inline constexpr double kCandidateWidening = 1.0 + 1e-6;

// Writes the positions k in [begin, end) that pass to `hits` (room for end - begin) and returns
// how many: one at a time.
inline std::uint32_t near_candidates_one_by_one(const CellOrdered& cells, std::uint32_t begin,
                                                std::uint32_t end, const CandidateTest& test,
                                                std::uint32_t* hits) {
  const Vec3& c = test.centre_less_shift;
  std::uint32_t count = 0;
  for (std::uint32_t k = begin; k < end; ++k) {
    const double dx = cells.x[k] - c.x, dy = cells.y[k] - c.y, dz = cells.z[k] - c.z;
    const double bound = test.reach_bound(test.radius, cells.radius[k]) + test.skin;
    hits[count] = k;
    count += dx * dx + dy * dy + dz * dz < kCandidateWidening * bound * bound;
  }
  return count;
}

inline std::uint32_t near_candidates(const CellOrdered& cells, std::uint32_t begin,
                                     std::uint32_t end, const CandidateTest& test,
                                     std::uint32_t* hits) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
  const Vec3& c = test.centre_less_shift;
  const __m512d cx = _mm512_set1_pd(c.x), cy = _mm512_set1_pd(c.y), cz = _mm512_set1_pd(c.z);
  const __m512d radius = _mm512_set1_pd(test.radius);
  const __m512d factor = _mm512_set1_pd(test.reach_bound.factor);
  const __m512d extra = _mm512_set1_pd(test.reach_bound.extra + test.skin);
  const __m512d widening = _mm512_set1_pd(kCandidateWidening);
  __m256i index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(begin)),
                                   _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  const __m256i lanes = _mm256_set1_epi32(kCandidateLanes);
  std::uint32_t count = 0;
  for (std::uint32_t k = begin; k < end; k += kCandidateLanes) {
    const std::uint32_t left = end - k;
    const __mmask8 live =
        left >= kCandidateLanes ? __mmask8{0xFF} : static_cast<__mmask8>((1u << left) - 1u);
    const __m512d dx = _mm512_sub_pd(_mm512_maskz_loadu_pd(live, cells.x.data() + k), cx);
    const __m512d dy = _mm512_sub_pd(_mm512_maskz_loadu_pd(live, cells.y.data() + k), cy);
    const __m512d dz = _mm512_sub_pd(_mm512_maskz_loadu_pd(live, cells.z.data() + k), cz);
    const __m512d r = _mm512_maskz_loadu_pd(live, cells.radius.data() + k);
    const __m512d distance_squared =
        _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
    const __m512d bound = _mm512_fmadd_pd(_mm512_add_pd(radius, r), factor, extra);
    const __m512d limit = _mm512_mul_pd(widening, _mm512_mul_pd(bound, bound));
    const __mmask8 near = _mm512_mask_cmp_pd_mask(live, distance_squared, limit, _CMP_LT_OQ);
    _mm256_mask_compressstoreu_epi32(hits + count, near, index);
    count += static_cast<std::uint32_t>(__builtin_popcount(near));
    index = _mm256_add_epi32(index, lanes);
  }
  return count;
#else
  return near_candidates_one_by_one(cells, begin, end, test, hits);
#endif
}

}  // namespace spreadsim::dem
