// Eight particles at a time: the 24 doubles of eight rows of a Vec3 array are three vectors
// of eight lanes in memory order (x0 y0 z0 x1 ...). Component-wise operations run on them as
// they are; a per-particle number is spread to the lanes of its three components, and the
// squared displacement gathers each particle's three squares to add them in the order
// x + y + z, as norm2 does. A block of fewer than eight rows (the end of a run: a thread's
// rows come in many short runs) uses masked loads and stores, which touch no other row.
#include "dem/integrate_lanes.hpp"

#include <immintrin.h>

#include <algorithm>

#include "dem/lanes.hpp"

namespace repose {

// Everything in this namespace is compiled for AVX-512 and runs only where the machine has it
// (finish_lanes_available).
#pragma GCC push_options
#pragma GCC target("avx512f")
namespace {

using V = f64x8;
using M = i64x8;

// Which lanes of a block of `rows` rows (1 to 7) hold data: per particle, and per vector k of
// a Vec3 array (lanes 8 k to 8 k + 7 of its 3 rows doubles). A full block of eight rows
// (FullBlock) is loaded and stored without masks.
struct PartBlock {
  __mmask8 particle, component[3];
  explicit PartBlock(int rows) {
    particle = static_cast<__mmask8>((1u << rows) - 1);
    for (int k = 0; k < 3; ++k)
      component[k] = static_cast<__mmask8>((1u << std::clamp(3 * rows - 8 * k, 0, 8)) - 1);
  }
};
struct FullBlock {};

[[gnu::always_inline]] inline V load(const double* p, __mmask8 m) {
  return reinterpret_cast<V>(_mm512_maskz_loadu_pd(m, p));
}
[[gnu::always_inline]] inline void store(double* p, __mmask8 m, V v) {
  _mm512_mask_storeu_pd(p, m, reinterpret_cast<__m512d>(v));
}
[[gnu::always_inline]] inline V load(const double* p) {
  V v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store(double* p, V v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// The three vectors of a block's rows of a Vec3 array.
struct Rows3 {
  V q[3];
};
[[gnu::always_inline]] inline Rows3 load3(const Vec3* a, const PartBlock& m) {
  const double* d = &a->x;
  return {{load(d, m.component[0]), load(d + 8, m.component[1]), load(d + 16, m.component[2])}};
}
[[gnu::always_inline]] inline void store3(Vec3* a, const PartBlock& m, const Rows3& r) {
  double* d = &a->x;
  for (int k = 0; k < 3; ++k) store(d + 8 * k, m.component[k], r.q[k]);
}
[[gnu::always_inline]] inline Rows3 load3(const Vec3* a, FullBlock) {
  const double* d = &a->x;
  return {{load(d), load(d + 8), load(d + 16)}};
}
[[gnu::always_inline]] inline void store3(Vec3* a, FullBlock, const Rows3& r) {
  double* d = &a->x;
  for (int k = 0; k < 3; ++k) store(d + 8 * k, r.q[k]);
}
[[gnu::always_inline]] inline V load1(const double* p, const PartBlock& m) {
  return load(p, m.particle);
}
[[gnu::always_inline]] inline V load1(const double* p, FullBlock) {
  return load(p);
}
// Lanes of vector k that failed a check (a comparison's lanes), as bits.
[[gnu::always_inline]] inline unsigned failed(M fail, const PartBlock& m, int k) {
  const __m512i f = reinterpret_cast<__m512i>(fail);
  return _mm512_mask_test_epi64_mask(m.component[k], f, f);
}
[[gnu::always_inline]] inline unsigned failed(M fail, FullBlock, int) {
  const __m512i f = reinterpret_cast<__m512i>(fail);
  return _mm512_test_epi64_mask(f, f);
}

// Particle lanes (one number per particle) spread to the component lanes of vector k.
constexpr M kSpread[3] = {
    {0, 0, 0, 1, 1, 1, 2, 2}, {2, 3, 3, 3, 4, 4, 4, 5}, {5, 5, 6, 6, 6, 7, 7, 7}};
template <class L>
[[gnu::always_inline]] inline L spread(L s, int k) {
  return __builtin_shuffle(s, kSpread[k]);
}
// A Vec3 repeated over the component lanes of vector k.
inline V pattern(const Vec3& v, int k) {
  const double c[3] = {v.x, v.y, v.z};
  V r;
  for (int e = 0; e < 8; ++e) r[e] = c[(8 * k + e) % 3];
  return r;
}
// The x, y and z components of a block's rows, one particle per lane.
[[gnu::always_inline]] inline V component(const Rows3& r, int c) {
  static constexpr M kFirst[3] = {
      {0, 3, 6, 9, 12, 15, 0, 0}, {1, 4, 7, 10, 13, 0, 0, 0}, {2, 5, 8, 11, 14, 0, 0, 0}};
  static constexpr M kThen[3] = {
      {0, 1, 2, 3, 4, 5, 10, 13}, {0, 1, 2, 3, 4, 8, 11, 14}, {0, 1, 2, 3, 4, 9, 12, 15}};
  return __builtin_shuffle(__builtin_shuffle(r.q[0], r.q[1], kFirst[c]), r.q[2], kThen[c]);
}
// The frozen flags (bytes) of a block's rows, one per lane; 0 beyond the block.
[[gnu::always_inline]] inline M frozen_lanes(const std::uint8_t* f, int rows) {
  static constexpr M kByteShift = {0, 8, 16, 24, 32, 40, 48, 56};
  std::uint64_t flags = 0;
  if (rows == 8)
    __builtin_memcpy(&flags, f, sizeof flags);
  else
    for (int e = 0; e < rows; ++e) flags |= std::uint64_t{f[e]} << (8 * e);
  return ((M{} + static_cast<std::int64_t>(flags)) >> kByteShift) & 0xff;
}

// What every block of a pass uses: the patterns of gravity and of the domain's bounds.
struct PassConstants {
  V gravity[3], lo[3], hi[3];
  explicit PassConstants(const FinishParams& p) {
    for (int k = 0; k < 3; ++k) {
      gravity[k] = pattern(p.gravity, k);
      lo[k] = pattern(p.domain_min, k);
      hi[k] = pattern(p.domain_max, k);
    }
  }
};

// Rows [i, i + rows) of the pass; Block says which lanes hold them.
template <bool kKick, bool kDrift, class Block>
[[gnu::always_inline]] inline void finish_block(const FinishArrays& a, const FinishParams& p,
                                                const PassConstants& c, int i, int rows,
                                                const Block& m, int& bad, V& max_d2) {
  const V zero{};
  const V mass = load1(a.mass + i, m), inv_m = load1(a.inv_mass + i, m),
          inv_i = load1(a.inv_inertia + i, m);
  const M frozen = frozen_lanes(a.frozen + i, rows);
  const Rows3 fsum = load3(a.force_sum + i, m), tsum = load3(a.torque_sum + i, m);
  Rows3 f, tq;
  for (int k = 0; k < 3; ++k) {
    // As the loop: f = frozen ? 0 : g m, plus the sum; tq = +0 plus the sum.
    f.q[k] = lane_select(spread(frozen, k) != 0, zero, c.gravity[k] * spread(mass, k));
    f.q[k] += fsum.q[k];
    tq.q[k] = zero + tsum.q[k];
  }
  store3(a.force_sum + i, m, Rows3{{zero, zero, zero}});
  store3(a.torque_sum + i, m, Rows3{{zero, zero, zero}});
  if constexpr (!kDrift) {
    store3(a.force + i, m, f);
    store3(a.torque + i, m, tq);
  }
  if constexpr (!kKick && !kDrift) return;
  Rows3 v = load3(a.velocity + i, m), w = load3(a.omega + i, m);
  if constexpr (kKick) {
    const V sv = p.kick_h * inv_m, sw = p.kick_h * inv_i;
    for (int k = 0; k < 3; ++k) {
      v.q[k] += f.q[k] * spread(sv, k);
      w.q[k] += tq.q[k] * spread(sw, k);
    }
  }
  if constexpr (kDrift) {
    const V sv = p.half_dt * inv_m, sw = p.half_dt * inv_i;
    Rows3 x = load3(a.position + i, m);
    unsigned fail_bits = 0;  // bit 8 k + e: lane e of vector k failed
    for (int k = 0; k < 3; ++k) {
      v.q[k] += f.q[k] * spread(sv, k);
      w.q[k] += tq.q[k] * spread(sw, k);
      x.q[k] += v.q[k] * p.dt;
      // Outside, NaN, or a velocity or spin no longer finite (x - x is 0 only when finite).
      const M inside = (x.q[k] >= c.lo[k]) & (x.q[k] <= c.hi[k]);
      const M finite = ((v.q[k] - v.q[k]) == zero) & ((w.q[k] - w.q[k]) == zero);
      fail_bits |= failed(~(inside & finite), m, k) << (8 * k);
    }
    store3(a.position + i, m, x);
    if (fail_bits) bad = std::min(bad, i + __builtin_ctz(fail_bits) / 3);
    if (a.reference) {
      Rows3 d2;
      const Rows3 ref = load3(a.reference + i, m);
      for (int k = 0; k < 3; ++k) {
        const V d = x.q[k] - ref.q[k];
        d2.q[k] = d * d;
      }
      // Lanes beyond a part block hold 0 - 0: they cannot raise the maximum.
      const V n2 = (component(d2, 0) + component(d2, 1)) + component(d2, 2);
      max_d2 = lane_select(max_d2 < n2, n2, max_d2);  // std::max(max_d2, n2) per lane
    }
  }
  store3(a.velocity + i, m, v);
  store3(a.omega + i, m, w);
}

template <bool kKick, bool kDrift>
void finish_lanes_avx512(const FinishArrays& a, const FinishParams& p,
                         const std::pair<int, int>* runs, int run_count, FinishTally& tally) {
  const PassConstants c(p);  // once per pass: a thread's rows can come in dozens of runs
  V max_d2 = lane_splat<V>(tally.max_d2);
  int bad = tally.bad;
  for (int r = 0; r < run_count; ++r) {
    const int end = runs[r].second;
    int i = runs[r].first;
    for (; i + 8 <= end; i += 8)
      finish_block<kKick, kDrift>(a, p, c, i, 8, FullBlock{}, bad, max_d2);
    if (i < end) finish_block<kKick, kDrift>(a, p, c, i, end - i, PartBlock(end - i), bad, max_d2);
  }
  if constexpr (kDrift) {
    tally.bad = bad;
    for (int e = 0; e < 8; ++e) tally.max_d2 = std::max(tally.max_d2, max_d2[e]);
  }
}

}  // namespace
#pragma GCC pop_options

bool finish_lanes_available() {
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  return avx512;
}

void finish_lanes(const FinishArrays& a, const FinishParams& p, const std::pair<int, int>* runs,
                  int run_count, bool kick, bool drift, FinishTally& tally) {
  if (kick && drift)
    finish_lanes_avx512<true, true>(a, p, runs, run_count, tally);
  else if (drift)
    finish_lanes_avx512<false, true>(a, p, runs, run_count, tally);
  else if (kick)
    finish_lanes_avx512<true, false>(a, p, runs, run_count, tally);
  else
    finish_lanes_avx512<false, false>(a, p, runs, run_count, tally);
}

}  // namespace repose
