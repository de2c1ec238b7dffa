// The finish of a force pass several rows at a time: eight with AVX-512, four with AVX2. The
// kernel (finish_kernel.inc) is written once and compiled here once per instruction
// set, each copy inside its own `#pragma GCC target` region, with that set's masked loads and
// stores. A block of fewer rows than lanes (the end of a run: a thread's rows come in many
// short runs) uses them, so it touches no other row.
#include "dem/finish_pass.hpp"

#include <immintrin.h>

#include <algorithm>

#include "dem/simd.hpp"

namespace repose {

// Compiled for AVX-512, run only where the machine has it (finish_block_width).
#pragma GCC push_options
#pragma GCC target("avx512f")
namespace finish_avx512 {
namespace {

using V = f64x8;
using M = i64x8;
constexpr int kLanes = 8;

[[gnu::always_inline]] inline V load_part(const double* p, unsigned bits) {
  return reinterpret_cast<V>(_mm512_maskz_loadu_pd(static_cast<__mmask8>(bits), p));
}
[[gnu::always_inline]] inline void store_part(double* p, unsigned bits, V v) {
  _mm512_mask_storeu_pd(p, static_cast<__mmask8>(bits), reinterpret_cast<__m512d>(v));
}
[[gnu::always_inline]] inline unsigned failed_bits(M fail, unsigned bits) {
  const __m512i f = reinterpret_cast<__m512i>(fail);
  return _mm512_mask_test_epi64_mask(static_cast<__mmask8>(bits), f, f);
}

#include "dem/finish_kernel.inc"

}  // namespace
}  // namespace finish_avx512
#pragma GCC pop_options

// Compiled for AVX2, run only where the machine has it (finish_block_width).
#pragma GCC push_options
#pragma GCC target("avx2")
namespace finish_avx2 {
namespace {

using V = f64x4;
using M = i64x4;
constexpr int kLanes = 4;

// All bits set in the lanes of `bits`: the mask of AVX's masked loads and stores.
[[gnu::always_inline]] inline __m256i lane_mask(unsigned bits) {
  constexpr M kBit = {1, 2, 4, 8};
  return reinterpret_cast<__m256i>(((M{} + bits) & kBit) != 0);
}
[[gnu::always_inline]] inline V load_part(const double* p, unsigned bits) {
  return reinterpret_cast<V>(_mm256_maskload_pd(p, lane_mask(bits)));
}
[[gnu::always_inline]] inline void store_part(double* p, unsigned bits, V v) {
  _mm256_maskstore_pd(p, lane_mask(bits), reinterpret_cast<__m256d>(v));
}
[[gnu::always_inline]] inline unsigned failed_bits(M fail, unsigned bits) {
  return static_cast<unsigned>(_mm256_movemask_pd(reinterpret_cast<__m256d>(fail))) & bits;
}

#include "dem/finish_kernel.inc"

}  // namespace
}  // namespace finish_avx2
#pragma GCC pop_options

int finish_block_width(SimdWidth wanted) {
  static const bool avx512 = __builtin_cpu_supports("avx512f"),
                    avx2 = __builtin_cpu_supports("avx2");
  switch (wanted) {
    case SimdWidth::widest:
      return avx512 ? 8 : avx2 ? 4 : 0;
    case SimdWidth::four:
      return avx2 ? 4 : 0;
    case SimdWidth::one:
      return 0;
  }
  return 0;
}

void finish_blocks(int width, const FinishArrays& a, const FinishParams& p,
                   const std::pair<int, int>* runs, int run_count, bool kick, bool drift,
                   FinishTally& tally) {
  if (width == 8)
    finish_avx512::finish(a, p, runs, run_count, kick, drift, tally);
  else
    finish_avx2::finish(a, p, runs, run_count, kick, drift, tally);
}

}  // namespace repose
