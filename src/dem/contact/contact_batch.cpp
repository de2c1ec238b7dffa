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
  return {{load(b.tx + m), load(b.ty + m), load(b.tz + m)},
          {load(b.mx + m), load(b.my + m), load(b.mz + m)}};
}
// The new history and the force and torque on i.
[[gnu::always_inline]] inline void store_common(ContactLanes& b, int m,
                                                const ContactHistoryT<f64x4>& h,
                                                const ContactResultT<f64x4>& r) {
  store(b.tx + m, h.tangential.x);
  store(b.ty + m, h.tangential.y);
  store(b.tz + m, h.tangential.z);
  store(b.mx + m, h.rolling.x);
  store(b.my + m, h.rolling.y);
  store(b.mz + m, h.rolling.z);
  store(b.fx + m, r.force_i.x);
  store(b.fy + m, r.force_i.y);
  store(b.fz + m, r.force_i.z);
  store(b.tix + m, r.torque_i.x);
  store(b.tiy + m, r.torque_i.y);
  store(b.tiz + m, r.torque_i.z);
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
    const Vec3T<T> d{load(b.dx + m), load(b.dy + m), load(b.dz + m)};
    const Vec3T<T> dv{load(b.vx + m), load(b.vy + m), load(b.vz + m)};
    const Vec3T<T> wi{load(b.wix + m), load(b.wiy + m), load(b.wiz + m)};
    const Vec3T<T> wj{load(b.wjx + m), load(b.wjy + m), load(b.wjz + m)};
    T arm_i, arm_j;
    const ContactFrameT<T> c =
        pair_contact_frame(d, dv, wi, wj, load(b.Ri + m), load(b.Rj + m), load(b.inv_mass_sum + m),
                           load(b.inv_roll_sum + m), arm_i, arm_j);
    const PairParamsT<T> p = load_params(b, m);
    ContactHistoryT<T> h = load_history(b, m);
    const ContactResultT<T> r = ContactLaw<Rolling>::evaluate(c, arm_i, arm_j, p, o, dt, h);
    store_common(b, m, h, r);
    store(b.tjx + m, r.torque_j.x);
    store(b.tjy + m, r.torque_j.y);
    store(b.tjz + m, r.torque_j.z);
    store(b.overlap + m, c.overlap);
  }
}

template <class Rolling>
[[gnu::always_inline]] inline void evaluate_groups(WallContactBatch& b, int count,
                                                   const ContactOptions& o, double dt) {
  using T = f64x4;
  for (int m = 0; m < count; m += kLanes) {
    const Vec3T<T> n{load(b.nx + m), load(b.ny + m), load(b.nz + m)};
    const Vec3T<T> v{load(b.vx + m), load(b.vy + m), load(b.vz + m)};
    const Vec3T<T> w{load(b.wx + m), load(b.wy + m), load(b.wz + m)};
    const Vec3T<T> vw{lane_splat<T>(b.wall_velocity.x), lane_splat<T>(b.wall_velocity.y),
                      lane_splat<T>(b.wall_velocity.z)};
    T arm;
    const ContactFrameT<T> c = wall_contact_frame(n, load(b.overlap + m), v, w, vw, load(b.R + m),
                                                  load(b.mass + m), load(b.inv_roll + m), arm);
    const PairParamsT<T> p = load_params(b, m);
    ContactHistoryT<T> h = load_history(b, m);
    const ContactResultT<T> r =
        ContactLaw<Rolling>::evaluate(c, arm, lane_splat<T>(0.0), p, o, dt, h);
    store_common(b, m, h, r);
  }
}

#define REPOSE_BATCH_CLONES __attribute__((target_clones("avx2", "default"), flatten))

REPOSE_BATCH_CLONES void evaluate_none(ContactBatch& b, int n, const ContactOptions& o, double dt) {
  evaluate_groups<RollingNone>(b, n, o, dt);
}
REPOSE_BATCH_CLONES void evaluate_none(WallContactBatch& b, int n, const ContactOptions& o,
                                       double dt) {
  evaluate_groups<RollingNone>(b, n, o, dt);
}
REPOSE_BATCH_CLONES void evaluate_cdt(ContactBatch& b, int n, const ContactOptions& o, double dt) {
  evaluate_groups<RollingCdt>(b, n, o, dt);
}
REPOSE_BATCH_CLONES void evaluate_cdt(WallContactBatch& b, int n, const ContactOptions& o,
                                      double dt) {
  evaluate_groups<RollingCdt>(b, n, o, dt);
}
REPOSE_BATCH_CLONES void evaluate_epsd(ContactBatch& b, int n, const ContactOptions& o, double dt) {
  evaluate_groups<RollingEpsd>(b, n, o, dt);
}
REPOSE_BATCH_CLONES void evaluate_epsd(WallContactBatch& b, int n, const ContactOptions& o,
                                       double dt) {
  evaluate_groups<RollingEpsd>(b, n, o, dt);
}
REPOSE_BATCH_CLONES void evaluate_epsd2(ContactBatch& b, int n, const ContactOptions& o,
                                        double dt) {
  evaluate_groups<RollingEpsd2>(b, n, o, dt);
}
REPOSE_BATCH_CLONES void evaluate_epsd2(WallContactBatch& b, int n, const ContactOptions& o,
                                        double dt) {
  evaluate_groups<RollingEpsd2>(b, n, o, dt);
}

template <class Batch>
void evaluate_any(RollingModel rolling, Batch& b, int count, const ContactOptions& o, double dt) {
  if (count <= 0) return;
  pad_last_group(b, count);
  switch (rolling) {
    case RollingModel::none:
      return evaluate_none(b, count, o, dt);
    case RollingModel::cdt:
      return evaluate_cdt(b, count, o, dt);
    case RollingModel::epsd2:
      return evaluate_epsd2(b, count, o, dt);
    case RollingModel::epsd:
    default:
      return evaluate_epsd(b, count, o, dt);
  }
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
