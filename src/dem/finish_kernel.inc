// The finish kernel of finish_pass.cpp, written once for any lane count and included
// there once per instruction set, inside that set's `#pragma GCC target` region and
// namespace. The including code defines first:
//   V, M, kLanes           the vector types (doubles, comparison result) and their lanes;
//   load_part(p, bits)     the lanes of `bits` loaded from p, 0 in the others;
//   store_part(p, bits, v) the lanes of `bits` stored to p, no other memory touched;
//   failed_bits(f, bits)   the lanes of `bits` set in comparison result f, as bits.
// Rows [i, i + kLanes) of a Vec3 array are three vectors in memory order (x0 y0 z0 x1 ...):
// component-wise operations run on them as they are; a per-particle number is spread to the
// lanes of its three components, and the squared displacement gathers each particle's three
// squares to add them in the order x + y + z, as norm2 does. No include guard, on purpose.

// Which lanes of a block of `rows` rows (1 to kLanes - 1) hold data: per particle, and per
// vector k of a Vec3 array (lanes kLanes k ... of its 3 rows doubles). A full block
// (FullBlock) is loaded and stored without masks.
struct PartBlock {
  unsigned particle, component[3];
  explicit PartBlock(int rows) {
    particle = (1u << rows) - 1;
    for (int k = 0; k < 3; ++k)
      component[k] = (1u << std::clamp(3 * rows - kLanes * k, 0, kLanes)) - 1;
  }
};
struct FullBlock {};
constexpr unsigned kAllLanes = (1u << kLanes) - 1;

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
  return {{load_part(d, m.component[0]), load_part(d + kLanes, m.component[1]),
           load_part(d + 2 * kLanes, m.component[2])}};
}
[[gnu::always_inline]] inline void store3(Vec3* a, const PartBlock& m, const Rows3& r) {
  double* d = &a->x;
  for (int k = 0; k < 3; ++k) store_part(d + kLanes * k, m.component[k], r.q[k]);
}
[[gnu::always_inline]] inline Rows3 load3(const Vec3* a, FullBlock) {
  const double* d = &a->x;
  return {{load(d), load(d + kLanes), load(d + 2 * kLanes)}};
}
[[gnu::always_inline]] inline void store3(Vec3* a, FullBlock, const Rows3& r) {
  double* d = &a->x;
  for (int k = 0; k < 3; ++k) store(d + kLanes * k, r.q[k]);
}
[[gnu::always_inline]] inline V load1(const double* p, const PartBlock& m) {
  return load_part(p, m.particle);
}
[[gnu::always_inline]] inline V load1(const double* p, FullBlock) {
  return load(p);
}
// Lanes of vector k that failed a check (a comparison's lanes), as bits.
[[gnu::always_inline]] inline unsigned failed(M fail, const PartBlock& m, int k) {
  return failed_bits(fail, m.component[k]);
}
[[gnu::always_inline]] inline unsigned failed(M fail, FullBlock, int) {
  return failed_bits(fail, kAllLanes);
}

// Particle lanes (one number per particle) spread to the component lanes of vector k:
// lane e of vector k holds a component of particle (kLanes k + e) / 3.
constexpr M kSpread[3] = {lane_table<M, kLanes>([](int e) { return e / 3; }),
                          lane_table<M, kLanes>([](int e) { return (kLanes + e) / 3; }),
                          lane_table<M, kLanes>([](int e) { return (2 * kLanes + e) / 3; })};
template <class L>
[[gnu::always_inline]] inline L spread(L s, int k) {
  return __builtin_shuffle(s, kSpread[k]);
}
// A Vec3 repeated over the component lanes of vector k.
inline V pattern(const Vec3& v, int k) {
  const double c[3] = {v.x, v.y, v.z};
  V r;
  for (int e = 0; e < kLanes; ++e) r[e] = c[(kLanes * k + e) % 3];
  return r;
}
// The x, y and z components of a block's rows, one particle per lane. Component c of
// particle e is double d = 3 e + c of the block: first taken from the first two vectors,
// then the lanes beyond them from the third.
template <int c>
constexpr M kFirst = lane_table<M, kLanes>([](int e) {
  return 3 * e + c < 2 * kLanes ? 3 * e + c : 0;
});
template <int c>
constexpr M kThen = lane_table<M, kLanes>([](int e) {
  return 3 * e + c < 2 * kLanes ? e : kLanes + 3 * e + c - 2 * kLanes;
});
template <int c>
[[gnu::always_inline]] inline V component(const Rows3& r) {
  return __builtin_shuffle(__builtin_shuffle(r.q[0], r.q[1], kFirst<c>), r.q[2], kThen<c>);
}
// The frozen flags (bytes) of a block's rows, one per lane; 0 beyond the block.
[[gnu::always_inline]] inline M frozen_lanes(const std::uint8_t* f, int rows) {
  constexpr M kByteShift = lane_table<M, kLanes>([](int e) { return 8 * e; });
  std::uint64_t flags = 0;
  if (rows == kLanes)
    __builtin_memcpy(&flags, f, kLanes);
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
    unsigned fail_bits = 0;  // bit kLanes k + e: lane e of vector k failed
    for (int k = 0; k < 3; ++k) {
      v.q[k] += f.q[k] * spread(sv, k);
      w.q[k] += tq.q[k] * spread(sw, k);
      x.q[k] += v.q[k] * p.dt;
      // Outside, NaN, or a velocity or spin no longer finite (x - x is 0 only when finite).
      const M inside = (x.q[k] >= c.lo[k]) & (x.q[k] <= c.hi[k]);
      const M finite = ((v.q[k] - v.q[k]) == zero) & ((w.q[k] - w.q[k]) == zero);
      fail_bits |= failed(~(inside & finite), m, k) << (kLanes * k);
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
      const V n2 = (component<0>(d2) + component<1>(d2)) + component<2>(d2);
      max_d2 = lane_select(max_d2 < n2, n2, max_d2);  // std::max(max_d2, n2) per lane
    }
  }
  store3(a.velocity + i, m, v);
  store3(a.omega + i, m, w);
}

template <bool kKick, bool kDrift>
void finish_runs(const FinishArrays& a, const FinishParams& p, const std::pair<int, int>* runs,
                 int run_count, FinishTally& tally) {
  const PassConstants c(p);  // once per pass: a thread's rows can come in dozens of runs
  V max_d2 = lane_splat<V>(tally.max_d2);
  int bad = tally.bad;
  for (int r = 0; r < run_count; ++r) {
    const int end = runs[r].second;
    int i = runs[r].first;
    for (; i + kLanes <= end; i += kLanes)
      finish_block<kKick, kDrift>(a, p, c, i, kLanes, FullBlock{}, bad, max_d2);
    if (i < end) finish_block<kKick, kDrift>(a, p, c, i, end - i, PartBlock(end - i), bad, max_d2);
  }
  if constexpr (kDrift) {
    tally.bad = bad;
    for (int e = 0; e < kLanes; ++e) tally.max_d2 = std::max(tally.max_d2, max_d2[e]);
  }
}

// The entry of this instruction set: the four variants of the pass.
void finish(const FinishArrays& a, const FinishParams& p, const std::pair<int, int>* runs,
            int run_count, bool kick, bool drift, FinishTally& tally) {
  if (kick && drift)
    finish_runs<true, true>(a, p, runs, run_count, tally);
  else if (drift)
    finish_runs<false, true>(a, p, runs, run_count, tally);
  else if (kick)
    finish_runs<true, false>(a, p, runs, run_count, tally);
  else
    finish_runs<false, false>(a, p, runs, run_count, tally);
}
