// Vectorised evaluation of a contact batch: the contact frame (E0, E3, E4) and the contact
// law on eight contacts at a time on AVX-512 machines (f64x8 lanes), four elsewhere (f64x4,
// compiled for AVX2 and for the baseline); the sub-models' branches are lane selects.
// Built without floating-point contraction (see CMakeLists.txt), so every clone and the
// scalar law give bit-identical numbers.
#include "dem/contact/contact_batch.hpp"

#include <cmath>
#include <initializer_list>

namespace repose {
namespace {

// Partial groups are padded up to a multiple of the widest lane type.
constexpr int kMaxLanes = lane_count<f64x8>;
static_assert(ContactBatchArrays::kSize % kMaxLanes == 0);

template <class T>
[[gnu::always_inline]] inline T load(const double* p) {
  T v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
template <class T>
[[gnu::always_inline]] inline void store(double* p, T v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// The lanes of each of three component arrays, from lane m.
template <class T>
[[gnu::always_inline]] inline Vec3T<T> load3(const double* x, const double* y, const double* z,
                                             int m) {
  return {load<T>(x + m), load<T>(y + m), load<T>(z + m)};
}
template <class T>
[[gnu::always_inline]] inline void store3(double* x, double* y, double* z, int m,
                                          const Vec3T<T>& v) {
  store(x + m, v.x);
  store(y + m, v.y);
  store(z + m, v.z);
}

template <class T>
[[gnu::always_inline]] inline PairParamsT<T> load_params(const ContactBatchArrays& b, int m) {
  PairParamsT<T> p;
  p.E_eff = load<T>(b.E_eff + m);
  p.G_eff = load<T>(b.G_eff + m);
  p.beta = load<T>(b.beta + m);
  p.mu_s = load<T>(b.mu_s + m);
  p.mu_r = load<T>(b.mu_r + m);
  p.sqrt_st_over_sn = load<T>(b.sqrt_st_over_sn + m);
  return p;
}
template <class T>
[[gnu::always_inline]] inline ContactHistoryT<T> load_history(const ContactBatchArrays& b, int m) {
  return {load3<T>(b.tx, b.ty, b.tz, m), load3<T>(b.mx, b.my, b.mz, m)};
}
// The new history and the force and torque on i, with the limiter the rolling part and cap.
template <class T>
[[gnu::always_inline]] inline void store_common(ContactBatchArrays& b, int m,
                                                const ContactHistoryT<T>& h,
                                                const ContactResultT<T>& r, bool limiter) {
  store3(b.tx, b.ty, b.tz, m, h.tangential);
  store3(b.mx, b.my, b.mz, m, h.rolling);
  store3(b.fx, b.fy, b.fz, m, r.force_i);
  store3(b.tix, b.tiy, b.tiz, m, r.torque_i);
  if (limiter) {
    store3(b.rix, b.riy, b.riz, m, r.rolling_i);
    store(b.cap_i + m, r.rolling_cap_i);
  }
}

// Lanes past the last contact of a partial group repeat the last contact, so that every
// lane computes finite, ordinary numbers (their results are not read).
void pad_inputs(std::initializer_list<double*> inputs, int count) {
  const int end = (count + kMaxLanes - 1) / kMaxLanes * kMaxLanes;
  for (double* a : inputs)
    for (int m = count; m < end; ++m) a[m] = a[count - 1];
}
void pad_common(ContactBatchArrays& b, int count) {
  pad_inputs({b.E_eff, b.G_eff, b.beta, b.mu_s, b.mu_r, b.sqrt_st_over_sn, b.tx, b.ty, b.tz, b.mx,
              b.my, b.mz},
             count);
}
void pad_last_group(ContactBatch& b, int count) {
  pad_common(b, count);
  pad_inputs({b.dx, b.dy, b.dz, b.vx, b.vy, b.vz, b.wix, b.wiy, b.wiz, b.wjx, b.wjy, b.wjz, b.Ri,
              b.Rj, b.inv_mass_sum, b.inv_roll_sum},
             count);
}
void pad_last_group(WallContactBatch& b, int count) {
  pad_common(b, count);
  pad_inputs(
      {b.nx, b.ny, b.nz, b.overlap, b.vx, b.vy, b.vz, b.wx, b.wy, b.wz, b.R, b.mass, b.inv_roll},
      count);
}

template <class T, class Rolling>
[[gnu::always_inline]] inline void evaluate_groups(ContactBatch& b, int count,
                                                   const ContactOptions& o, double dt) {
  const bool limiter = o.rolling_limiter != RollingLimiter::none;
  for (int m = 0; m < count; m += lane_count<T>) {
    T arm_i, arm_j;
    const ContactFrameT<T> c = pair_contact_frame(
        load3<T>(b.dx, b.dy, b.dz, m), load3<T>(b.vx, b.vy, b.vz, m),
        load3<T>(b.wix, b.wiy, b.wiz, m), load3<T>(b.wjx, b.wjy, b.wjz, m), load<T>(b.Ri + m),
        load<T>(b.Rj + m), load<T>(b.inv_mass_sum + m), load<T>(b.inv_roll_sum + m), arm_i, arm_j);
    const PairParamsT<T> p = load_params<T>(b, m);
    ContactHistoryT<T> h = load_history<T>(b, m);
    const ContactResultT<T> r = ContactLaw<Rolling>::evaluate(c, arm_i, arm_j, p, o, dt, h);
    store_common(b, m, h, r, limiter);
    store3(b.tjx, b.tjy, b.tjz, m, r.torque_j);
    if (limiter) {
      store3(b.rjx, b.rjy, b.rjz, m, r.rolling_j);
      store(b.cap_j + m, r.rolling_cap_j);
    }
    store(b.overlap + m, c.overlap);
  }
}

template <class T, class Rolling>
[[gnu::always_inline]] inline void evaluate_groups(WallContactBatch& b, int count,
                                                   const ContactOptions& o, double dt) {
  const bool limiter = o.rolling_limiter != RollingLimiter::none;
  const Vec3T<T> vw{lane_splat<T>(b.wall_velocity.x), lane_splat<T>(b.wall_velocity.y),
                    lane_splat<T>(b.wall_velocity.z)};
  for (int m = 0; m < count; m += lane_count<T>) {
    T arm;
    const ContactFrameT<T> c =
        wall_contact_frame(load3<T>(b.nx, b.ny, b.nz, m), load<T>(b.overlap + m),
                           load3<T>(b.vx, b.vy, b.vz, m), load3<T>(b.wx, b.wy, b.wz, m), vw,
                           load<T>(b.R + m), load<T>(b.mass + m), load<T>(b.inv_roll + m), arm);
    const PairParamsT<T> p = load_params<T>(b, m);
    ContactHistoryT<T> h = load_history<T>(b, m);
    const ContactResultT<T> r =
        ContactLaw<Rolling>::evaluate(c, arm, lane_splat<T>(0.0), p, o, dt, h);
    store_common(b, m, h, r, limiter);
  }
}

// flatten: everything the law calls is inlined into each clone and compiled for its target.
template <class Rolling, class Batch>
__attribute__((target_clones("avx2", "default"), flatten)) void evaluate_clones(
    Batch& b, int count, const ContactOptions& o, double dt) {
  evaluate_groups<f64x4, Rolling>(b, count, o, dt);
}
// Eight lanes need AVX-512 registers to pay (measured: the kernel takes half the time of the
// AVX2 clone on the same machine).
template <class Rolling, class Batch>
__attribute__((target("avx512f"), flatten)) void evaluate_avx512(Batch& b, int count,
                                                                 const ContactOptions& o,
                                                                 double dt) {
  evaluate_groups<f64x8, Rolling>(b, count, o, dt);
}

template <class Batch>
void evaluate_any(RollingModel rolling, Batch& b, int count, const ContactOptions& o, double dt,
                  SimdWidth width) {
  if (count <= 0) return;
  pad_last_group(b, count);
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  const bool eight = avx512 && width == SimdWidth::widest;
  dispatch_rolling(rolling, [&]<class R>() {
    if (eight)
      evaluate_avx512<R>(b, count, o, dt);
    else
      evaluate_clones<R>(b, count, o, dt);
  });
}

}  // namespace

void evaluate_contact_batch(RollingModel rolling, ContactBatch& b, int count,
                            const ContactOptions& o, double dt, SimdWidth width) {
  evaluate_any(rolling, b, count, o, dt, width);
}
void evaluate_contact_batch(RollingModel rolling, WallContactBatch& b, int count,
                            const ContactOptions& o, double dt, SimdWidth width) {
  evaluate_any(rolling, b, count, o, dt, width);
}

}  // namespace repose
