// Batches of contacts in structure-of-arrays form (particle-particle, particle-wall),
// evaluated four or eight lanes at a time by the same contact law as a single contact
// (ContactLaw).
// The force loops gather the touching contacts into a batch, evaluate it, and scatter the
// forces and the new history back. Lanes are independent, so the vectorised evaluation
// gives exactly the numbers of the scalar one (no reassociation, no fused multiply-add).
#pragma once

#include "dem/contact/contact_law.hpp"

namespace repose {

// The lanes both kinds of batch have: the pair's parameters, the history (read on entry,
// updated in place), the force and torque on particle i, and for the moment limiter the
// rolling part of that torque and its cap (stored only when the limiter is on).
struct ContactBatchArrays {
  static constexpr int kSize = 64;
  alignas(64) double E_eff[kSize], G_eff[kSize], beta[kSize], mu_s[kSize], mu_r[kSize],
      sqrt_st_over_sn[kSize];
  alignas(64) double tx[kSize], ty[kSize], tz[kSize];     // delta_t
  alignas(64) double mx[kSize], my[kSize], mz[kSize];     // M_k
  alignas(64) double fx[kSize], fy[kSize], fz[kSize];     // force on i
  alignas(64) double tix[kSize], tiy[kSize], tiz[kSize];  // torque on i
  alignas(64) double rix[kSize], riy[kSize], riz[kSize];  // its rolling part
  alignas(64) double cap_i[kSize];                        // the rolling cap on i

  void set_params(int m, const PairParams& p) {
    E_eff[m] = p.E_eff;
    G_eff[m] = p.G_eff;
    beta[m] = p.beta;
    mu_s[m] = p.mu_s;
    mu_r[m] = p.mu_r;
    sqrt_st_over_sn[m] = p.sqrt_st_over_sn;
  }
  void set_history(int m, const ContactHistory& h) {
    set3(tx, ty, tz, m, h.tangential);
    set3(mx, my, mz, m, h.rolling);
  }
  ContactHistory history(int m) const { return {{tx[m], ty[m], tz[m]}, {mx[m], my[m], mz[m]}}; }
  Vec3 force_i(int m) const { return {fx[m], fy[m], fz[m]}; }
  Vec3 torque_i(int m) const { return {tix[m], tiy[m], tiz[m]}; }
  Vec3 rolling_i(int m) const { return {rix[m], riy[m], riz[m]}; }

 protected:
  // Lane m of three component arrays.
  static void set3(double* x, double* y, double* z, int m, const Vec3& v) {
    x[m] = v.x;
    y[m] = v.y;
    z[m] = v.z;
  }
};

// Particle-particle contacts, one lane per contact of particle i with particle j (i < j).
struct ContactBatch : ContactBatchArrays {
  alignas(64) double dx[kSize], dy[kSize], dz[kSize];  // x_j - x_i
  alignas(64) double vx[kSize], vy[kSize], vz[kSize];  // v_i - v_j
  alignas(64) double wix[kSize], wiy[kSize], wiz[kSize];
  alignas(64) double wjx[kSize], wjy[kSize], wjz[kSize];
  alignas(64) double Ri[kSize], Rj[kSize];
  alignas(64) double inv_mass_sum[kSize], inv_roll_sum[kSize];  // 1/m_i + 1/m_j, 1/I_ri + 1/I_rj
  // Outputs besides force and torque on i: torque on j (j gets -force_i), its rolling part
  // and cap (with the limiter), overlap.
  alignas(64) double tjx[kSize], tjy[kSize], tjz[kSize];
  alignas(64) double rjx[kSize], rjy[kSize], rjz[kSize];
  alignas(64) double cap_j[kSize];
  alignas(64) double overlap[kSize];

  // The inputs of lane m: d = x_j - x_i, dv = v_i - v_j, the spins, radii, and the sums of
  // inverse masses and of inverse rolling inertias.
  void set_pair(int m, const Vec3& d, const Vec3& dv, const Vec3& wi, const Vec3& wj, double R_i,
                double R_j, double inv_mass_i_plus_j, double inv_roll_i_plus_j) {
    set3(dx, dy, dz, m, d);
    set3(vx, vy, vz, m, dv);
    set3(wix, wiy, wiz, m, wi);
    set3(wjx, wjy, wjz, m, wj);
    Ri[m] = R_i;
    Rj[m] = R_j;
    inv_mass_sum[m] = inv_mass_i_plus_j;
    inv_roll_sum[m] = inv_roll_i_plus_j;
  }
  Vec3 torque_j(int m) const { return {tjx[m], tjy[m], tjz[m]}; }
  Vec3 rolling_j(int m) const { return {rjx[m], rjy[m], rjz[m]}; }
};

// Particle-wall contacts: the wall's geometry has given each contact its normal and overlap;
// the law is the same.
struct WallContactBatch : ContactBatchArrays {
  Vec3 wall_velocity;                                  // one wall per batch
  alignas(64) double nx[kSize], ny[kSize], nz[kSize];  // unit normal towards the wall
  alignas(64) double overlap[kSize];
  alignas(64) double vx[kSize], vy[kSize], vz[kSize];  // v_i
  alignas(64) double wx[kSize], wy[kSize], wz[kSize];  // omega_i
  alignas(64) double R[kSize], mass[kSize], inv_roll[kSize];

  // The inputs of lane m: normal towards the wall, overlap, the particle's velocity, spin,
  // radius, mass and inverse rolling inertia.
  void set_contact(int m, const Vec3& n, double overlap_, const Vec3& v, const Vec3& w,
                   double radius, double mass_, double inv_roll_) {
    set3(nx, ny, nz, m, n);
    overlap[m] = overlap_;
    set3(vx, vy, vz, m, v);
    set3(wx, wy, wz, m, w);
    R[m] = radius;
    mass[m] = mass_;
    inv_roll[m] = inv_roll_;
  }
};

// The frame of a particle-particle contact (E0, E3, E4) from d = x_j - x_i, dv = v_i - v_j,
// the spins, radii and sums of inverse masses and rolling inertias; also the arms (centre
// to contact point). One division gives 1/dist, R*, m* and the rolling inertia, from
// 1/(dist rsum sm si); coincident centres take any normal and the same expressions with
// dist = 1.
template <class T>
inline ContactFrameT<T> pair_contact_frame(const Vec3T<T>& d, const Vec3T<T>& dv,
                                           const Vec3T<T>& wi, const Vec3T<T>& wj, T Ri, T Rj, T sm,
                                           T si, T& arm_i, T& arm_j) {
  const T rsum = Ri + Rj;
  const T dist = lane_sqrt(norm2(d));
  const T rs_sm = rsum * sm, rs_si = rsum * si;
  const auto apart = dist > 0.0;
  const T dist_q = lane_select(apart, dist, lane_splat<T>(1.0));
  const T q = 1.0 / (dist_q * rs_sm * si);
  ContactFrameT<T> c;
  c.n = lane_select(apart, d * (rs_sm * si * q), Vec3T<T>{T{}, T{}, lane_splat<T>(1.0)});
  const T dq = dist_q * q;
  c.R_eff = Ri * Rj * sm * si * dq;
  c.m_eff = rs_si * dq;
  c.I_roll = rs_sm * dq;
  c.overlap = rsum - dist;
  arm_i = Ri - 0.5 * c.overlap;
  arm_j = Rj - 0.5 * c.overlap;
  // (E0) with r_i = arm_i n, r_j = -arm_j n.
  c.v_rel = dv + cross(wi * arm_i + wj * arm_j, c.n);
  c.omega_i = wi;
  c.omega_j = wj;
  c.arm_i = arm_i;
  c.arm_j = arm_j;
  return c;
}

// The frame of a particle-wall contact: normal n towards the wall, overlap, the particle's
// velocity v and spin w, the wall's velocity; arm = R - overlap (to the wall surface).
template <class T>
inline ContactFrameT<T> wall_contact_frame(const Vec3T<T>& n, T overlap, const Vec3T<T>& v,
                                           const Vec3T<T>& w, const Vec3T<T>& v_wall, T R, T mass,
                                           T inv_roll, T& arm) {
  ContactFrameT<T> c;
  c.n = n;
  c.overlap = overlap;
  c.R_eff = R;
  c.m_eff = mass;
  c.I_roll = 1.0 / inv_roll;
  arm = R - overlap;
  c.v_rel = v + cross(w, n * arm) - v_wall;
  c.omega_i = w;
  c.arm_i = arm;
  return c;
}

// Evaluates lanes [0, count) of the batch. The rolling model is chosen per call; each model
// is compiled for AVX-512 (eight lanes), AVX2 and the baseline (four), picked at run time:
// eight lanes only for SimdWidth::widest on an AVX-512 machine, else four.
void evaluate_contact_batch(RollingModel rolling, ContactBatch& b, int count,
                            const ContactOptions& o, double dt,
                            SimdWidth width = SimdWidth::widest);
void evaluate_contact_batch(RollingModel rolling, WallContactBatch& b, int count,
                            const ContactOptions& o, double dt,
                            SimdWidth width = SimdWidth::widest);

}  // namespace repose
