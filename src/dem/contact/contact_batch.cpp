// Vectorised evaluation of a contact batch: the contact frame (E0, E3, E4) and the contact
// law on four contacts at a time (f64x4 lanes; the sub-models' branches are lane selects).
// Built without floating-point contraction (see CMakeLists.txt), so the AVX2 clone, the
// baseline clone and the scalar law all give bit-identical numbers.
#include "dem/contact/contact_batch.hpp"

#include <cmath>
#include <initializer_list>

namespace repose {
namespace {

constexpr int kLanes = 4;  // f64x4

[[gnu::always_inline]] inline f64x4 load(const double* p) {
  f64x4 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store(double* p, f64x4 v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// Four lanes of each of three component arrays, at lane m.
[[gnu::always_inline]] inline Vec3T<f64x4> load3(const double* x, const double* y, const double* z,
                                                 int m) {
  return {load(x + m), load(y + m), load(z + m)};
}
[[gnu::always_inline]] inline void store3(double* x, double* y, double* z, int m,
                                          const Vec3T<f64x4>& v) {
  store(x + m, v.x);
  store(y + m, v.y);
  store(z + m, v.z);
}

[[gnu::always_inline]] inline PairParamsT<f64x4> load_params(const ContactLanes& b, int m) {
  PairParamsT<f64x4> p;
  p.E_eff = load(b.E_eff + m);
  p.G_eff = load(b.G_eff + m);
  p.beta = load(b.beta + m);
  p.mu_s = load(b.mu_s + m);
  p.mu_r = load(b.mu_r + m);
  p.sqrt_st_over_sn = load(b.sqrt_st_over_sn + m);
  return p;
}
[[gnu::always_inline]] inline ContactHistoryT<f64x4> load_history(const ContactLanes& b, int m) {
  return {load3(b.tx, b.ty, b.tz, m), load3(b.mx, b.my, b.mz, m)};
}
// The new history and the force and torque on i.
[[gnu::always_inline]] inline void store_common(ContactLanes& b, int m,
                                                const ContactHistoryT<f64x4>& h,
                                                const ContactResultT<f64x4>& r) {
  store3(b.tx, b.ty, b.tz, m, h.tangential);
  store3(b.mx, b.my, b.mz, m, h.rolling);
  store3(b.fx, b.fy, b.fz, m, r.force_i);
  store3(b.tix, b.tiy, b.tiz, m, r.torque_i);
}

// Lanes past the last contact of a partial group repeat the last contact, so that every
// lane computes finite, ordinary numbers (their results are not read).
void pad_inputs(std::initializer_list<double*> inputs, int count) {
  const int end = (count + kLanes - 1) / kLanes * kLanes;
  for (double* a : inputs)
    for (int m = count; m < end; ++m) a[m] = a[count - 1];
}
void pad_common(ContactLanes& b, int count) {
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

template <class Rolling>
[[gnu::always_inline]] inline void evaluate_groups(ContactBatch& b, int count,
                                                   const ContactOptions& o, double dt) {
  using T = f64x4;
  for (int m = 0; m < count; m += kLanes) {
    T arm_i, arm_j;
    const ContactFrameT<T> c = pair_contact_frame(
        load3(b.dx, b.dy, b.dz, m), load3(b.vx, b.vy, b.vz, m), load3(b.wix, b.wiy, b.wiz, m),
        load3(b.wjx, b.wjy, b.wjz, m), load(b.Ri + m), load(b.Rj + m), load(b.inv_mass_sum + m),
        load(b.inv_roll_sum + m), arm_i, arm_j);
    const PairParamsT<T> p = load_params(b, m);
    ContactHistoryT<T> h = load_history(b, m);
    const ContactResultT<T> r = ContactLaw<Rolling>::evaluate(c, arm_i, arm_j, p, o, dt, h);
    store_common(b, m, h, r);
    store3(b.tjx, b.tjy, b.tjz, m, r.torque_j);
    store(b.overlap + m, c.overlap);
  }
}

template <class Rolling>
[[gnu::always_inline]] inline void evaluate_groups(WallContactBatch& b, int count,
                                                   const ContactOptions& o, double dt) {
  using T = f64x4;
  const Vec3T<T> vw{lane_splat<T>(b.wall_velocity.x), lane_splat<T>(b.wall_velocity.y),
                    lane_splat<T>(b.wall_velocity.z)};
  for (int m = 0; m < count; m += kLanes) {
    T arm;
    const ContactFrameT<T> c = wall_contact_frame(
        load3(b.nx, b.ny, b.nz, m), load(b.overlap + m), load3(b.vx, b.vy, b.vz, m),
        load3(b.wx, b.wy, b.wz, m), vw, load(b.R + m), load(b.mass + m), load(b.inv_roll + m), arm);
    const PairParamsT<T> p = load_params(b, m);
    ContactHistoryT<T> h = load_history(b, m);
    const ContactResultT<T> r =
        ContactLaw<Rolling>::evaluate(c, arm, lane_splat<T>(0.0), p, o, dt, h);
    store_common(b, m, h, r);
  }
}

// flatten: everything the law calls is inlined into each clone and compiled for its target.
template <class Rolling, class Batch>
__attribute__((target_clones("avx2", "default"), flatten)) void evaluate_clones(
    Batch& b, int count, const ContactOptions& o, double dt) {
  evaluate_groups<Rolling>(b, count, o, dt);
}

template <class Batch>
void evaluate_any(RollingModel rolling, Batch& b, int count, const ContactOptions& o, double dt) {
  if (count <= 0) return;
  pad_last_group(b, count);
  dispatch_rolling(rolling, [&]<class R>() { evaluate_clones<R>(b, count, o, dt); });
}

}  // namespace

void evaluate_contact_batch(RollingModel rolling, ContactBatch& b, int count,
                            const ContactOptions& o, double dt) {
  evaluate_any(rolling, b, count, o, dt);
}
void evaluate_contact_batch(RollingModel rolling, WallContactBatch& b, int count,
                            const ContactOptions& o, double dt) {
  evaluate_any(rolling, b, count, o, dt);
}

}  // namespace repose
