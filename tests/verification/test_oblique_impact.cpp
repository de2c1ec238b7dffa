// Verification of the tangential contact law in oblique impacts (physics.md section 6):
// Chung & Ooi Test 4 (constant speed, varying incidence), Test 6 (sphere with spin on a
// plane, gross sliding), Tests 7-8 (two spheres with spins: momentum conservation and the
// mirror symmetry of an equal pair) and Test 10 (history rotation, E12).
//
// Sign conventions (contact_forces.cpp): a sphere on the plane z = 0 has n = -z (towards the
// wall), contact arm r = -(R - delta) z, and the contact point moves at v + omega x r. A
// sphere sliding along +x is braked by friction along -x, whose torque r x F is along +y:
// omega_y > 0 is the sense of rolling along +x (omega_y R = v_x).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dem/contact/effective_properties.hpp"
#include "study/study_data.hpp"
#include "support/record.hpp"
#include "support/rigs.hpp"

namespace repose {
namespace {

using testing::expect_near_recorded;
using testing::quiet_settings;
using testing::record;
using testing::table_with;

// ---------------------------------------------------------------------------------------
// Sphere on a rigid plane (physics.md Tests 4 and 6)

constexpr double kAluminaR = 0.0025;  // m
constexpr double kMu = 0.092;         // mu_s, Kharaz et al. / Chung & Ooi Test 4
constexpr double kE = 0.98;           // restitution

struct Rebound {
  double vt, vn, omega;  // after separation: centre v_x, v_z (> 0 leaving), omega_y
  long contact_steps;
};

// An alumina sphere (R = 2.5 mm) arriving at the plane z = 0 with centre velocity
// (vt, 0, -vn) and spin (0, omega0, 0); no gravity, rolling resistance off, dt = T_H/500.
Rebound sphere_on_plane(double vt, double vn, double omega0) {
  const Material m = testing::alumina();
  const Material wall = testing::rigid_wall_for(m);
  MaterialTable t = table_with(m, wall, {kE, kMu, 0.0}, {kE, kMu, 0.0});
  const double R = kAluminaR;
  const double mass = 4.0 / 3.0 * M_PI * R * R * R * m.density;
  const double th = hertz_contact_time(effective_youngs(m, wall), R, mass, vn);
  World w(std::move(t), quiet_settings(th / 500));
  w.add_wall(make_plane_wall("floor", 1, {0, 0, 0}, {0, 0, 1}));
  w.particles().add({0, 0, R * (1 + 1e-4)}, R, m.density, 0, false, {vt, 0, -vn}, {0, omega0, 0});
  Rebound r{};
  for (long s = 0; s < 1000000; ++s) {
    w.step();
    if (w.particles().position[0].z < R)
      ++r.contact_steps;
    else if (r.contact_steps > 0)
      break;
  }
  const auto& p = w.particles();
  r.vt = p.velocity[0].x;
  r.vn = p.velocity[0].z;
  r.omega = p.omega[0].y;
  return r;
}

// Chung & Ooi Test 4: |v| = 3.9 m/s at 5..85 deg from the normal, no initial spin. The
// small-angle branch is sampled every degree from 1 deg (plus the 5-deg grid above 35 deg).
//
// Note on physics.md 6.4: it says the small-angle branch is bounded by the rigid rolling
// value 5/7 from above. With the total-displacement Mindlin spring (E13)-(E15) that holds
// only from about 10 deg up. Near normal incidence the contact sticks until the very end,
// the tangential motion is a linear parametric oscillation (independent of theta) that ends
// near a full period (contact point leaves with about its incident slip velocity), and
// e_t -> 0.985 (1.003 without damping). Between 4 and 10 deg it falls steeply but
// continuously to the Maw-Barber-Fawcett dip below 5/7. An independent re-implementation
// of (E6)-(E15) with the same integrator gives the same e_t to 5 digits (0.94819 at 5 deg,
// 0.69907 at 10 deg), so the test checks: the 5/7 bound from 10 deg up; below, e_t <= 1
// (the tangential rebound cannot exceed the incident one) and a theta-independent stuck
// limit at 1-3 deg; smoothness on the 1-deg grid.
TEST(ObliqueImpact, ChungOoiTest4TangentialRestitutionVersusAngle) {
  const double speed = 3.9, R = kAluminaR;
  const double tan_limit = 3.5 * kMu * (1 + kE);  // gross sliding iff tan(theta) >= this
  const std::string test = "5 C&O test 4 alumina-plane, |v| = 3.9 m/s";
  std::vector<int> angle;
  for (int deg = 1; deg < 35; ++deg) angle.push_back(deg);
  for (int deg = 35; deg <= 85; deg += 5) angle.push_back(deg);
  std::vector<double> et;
  std::printf("C&O test 4: theta(deg)  e_t(measured)  e_t(rigid theory)  e_n  omega'(rad/s)\n");
  for (int deg : angle) {
    const double th = deg * M_PI / 180.0;
    const double vt = speed * std::sin(th), vn = speed * std::cos(th);
    const Rebound r = sphere_on_plane(vt, vn, 0.0);
    ASSERT_GT(r.contact_steps, 100) << deg;
    const double e_t = r.vt / vt;
    const double e_n = r.vn / vn;
    const bool sliding = std::tan(th) >= tan_limit;
    const double et_rigid = sliding ? 1.0 - kMu * (1 + kE) / std::tan(th) : 5.0 / 7.0;
    std::printf("  %2d  %9.5f  %9.5f  %8.5f  %9.3f\n", deg, e_t, et_rigid, e_n, r.omega);
    et.push_back(e_t);
    const std::string tag = "theta=" + std::to_string(deg);
    const bool on_5deg_grid = deg % 5 == 0;
    if (on_5deg_grid) expect_near_recorded(test, "e_n " + tag, kE, e_n, 0.005 * kE);
    if (deg >= 40) {  // sliding branch (theta >= 32.5 deg), physics.md 6.4
      ASSERT_TRUE(sliding) << deg;
      expect_near_recorded(test, "e_t " + tag, et_rigid, e_t, 0.01 * et_rigid);
      const double w_expected = 5.0 * kMu * (1 + kE) * vn / (2.0 * R);
      expect_near_recorded(test, "omega' (rad/s) " + tag, w_expected, r.omega, 0.01 * w_expected);
    } else if (sliding) {  // 33-35 deg: sliding, just above the transition; recorded only
      if (on_5deg_grid) record(test, "e_t (recorded) " + tag, et_rigid, e_t);
    } else if (deg >= 10) {  // partial slip: bounded by the rigid rolling value 5/7
      if (on_5deg_grid) record(test, "e_t (<= 5/7 + 0.005) " + tag, 5.0 / 7.0, e_t);
      EXPECT_LE(e_t, 5.0 / 7.0 + 0.005) << tag;
    } else {  // near-normal: stuck until the end of the contact (see the note above)
      if (on_5deg_grid) record(test, "e_t (<= 1, stuck regime) " + tag, 1.0, e_t);
      EXPECT_LE(e_t, 1.0) << tag;
    }
  }
  // Stuck limit: e_t does not depend on theta at 1-3 deg (linear tangential problem).
  expect_near_recorded(test, "e_t theta=3 vs theta=1 (stuck limit)", et[0], et[2], 1e-3);
  double max_jump = 0;
  for (size_t k = 1; k < et.size(); ++k)
    max_jump = std::max(max_jump, std::fabs(et[k] - et[k - 1]));
  record(test, "max |e_t jump| between neighbours (1-deg grid to 35, 5-deg above; bound)", 0.15,
         max_jump);
  EXPECT_LT(max_jump, 0.15);
}

// physics.md Test 6: v_n = 0.2 m/s, spin large enough for gross sliding throughout.
TEST(SpinImpact, ChungOoiTest6GrossSlidingChangesSpinAndTangentialSpeed) {
  const double vn = 0.2, R = kAluminaR;
  const double dw = -5.0 * kMu * (1 + kE) * vn / (2.0 * R);  // -36.4 rad/s
  const double dvt = kMu * (1 + kE) * vn;                    // 0.0364 m/s
  for (double w0 : {200.0, 350.0, 500.0}) {
    const Rebound r = sphere_on_plane(0.0, vn, w0);
    ASSERT_GT(r.contact_steps, 100) << w0;
    // Still sliding at exit: the contact point (v_x - omega_y R) has not reached rest.
    EXPECT_GT(r.omega * R - r.vt, 0.0) << w0;
    const std::string test = "5 C&O test 6 alumina-plane, v_n = 0.2 m/s, omega0 = " +
                             std::to_string(static_cast<int>(w0)) + " rad/s";
    expect_near_recorded(test, "delta omega (rad/s)", dw, r.omega - w0, 0.01 * std::fabs(dw));
    expect_near_recorded(test, "delta v_t (m/s)", dvt, r.vt, 0.01 * dvt);
    expect_near_recorded(test, "e_n", kE, r.vn / vn, 0.005 * kE);
  }
}

// ---------------------------------------------------------------------------------------
// Two spheres with spins (Tests 7-8): conservation and symmetry

struct PairSetup {
  double R0, R1;
  Vec3 x0, x1, v0, v1, w0, w1;
};

struct PairRun {
  double max_dp = 0, max_dl = 0;  // largest relative drift of P and L over the run
  long contact_steps = 0;
  Vec3 x[2], v[2], w[2];  // final states
};

Vec3 linear_momentum(const Particles& p) {
  Vec3 P;
  for (int i = 0; i < p.size(); ++i) P += p.velocity[i] * p.mass[i];
  return P;
}

// About the origin: sum m x x v + I omega, I = 0.4 m R^2.
Vec3 angular_momentum(const Particles& p) {
  Vec3 L;
  for (int i = 0; i < p.size(); ++i)
    L += cross(p.position[i], p.velocity[i]) * p.mass[i] +
         p.omega[i] * (0.4 * p.mass[i] * p.radius[i] * p.radius[i]);
  return L;
}

// Pellet spheres, pellet-pair e = 0.42, mu_s = 0.65, rolling off; dt = T_H/500 at the
// initial relative speed. Drifts are relative to the sum of the magnitudes of the
// individual contributions at the start (the round-off scale; P itself may be zero).
PairRun run_pair(const PairSetup& s) {
  const Material m = study::pellet();
  MaterialTable t = table_with(m, study::steel(), {0.42, 0.65, 0.0}, {0.62, 0.36, 0.0});
  const double m0 = 4.0 / 3.0 * M_PI * std::pow(s.R0, 3) * m.density;
  const double m1 = 4.0 / 3.0 * M_PI * std::pow(s.R1, 3) * m.density;
  const double th = hertz_contact_time(effective_youngs(m, m), s.R0 * s.R1 / (s.R0 + s.R1),
                                       m0 * m1 / (m0 + m1), norm(s.v1 - s.v0));
  World w(std::move(t), quiet_settings(th / 500));
  w.particles().add(s.x0, s.R0, m.density, 0, false, s.v0, s.w0);
  w.particles().add(s.x1, s.R1, m.density, 0, false, s.v1, s.w1);
  const Particles& p = w.particles();
  const Vec3 P0 = linear_momentum(p), L0 = angular_momentum(p);
  double p_scale = 0, l_scale = 0;
  for (int i = 0; i < 2; ++i) {
    p_scale += p.mass[i] * norm(p.velocity[i]);
    l_scale += p.mass[i] * norm(cross(p.position[i], p.velocity[i])) +
               0.4 * p.mass[i] * p.radius[i] * p.radius[i] * norm(p.omega[i]);
  }
  PairRun r;
  for (long st = 0; st < 200000; ++st) {
    w.step();
    r.max_dp = std::max(r.max_dp, norm(linear_momentum(p) - P0) / p_scale);
    r.max_dl = std::max(r.max_dl, norm(angular_momentum(p) - L0) / l_scale);
    const double gap = norm(p.position[1] - p.position[0]) - s.R0 - s.R1;
    if (gap < 0)
      ++r.contact_steps;
    else if (r.contact_steps > 0)
      break;
  }
  for (int i = 0; i < 2; ++i) r.x[i] = p.position[i], r.v[i] = p.velocity[i], r.w[i] = p.omega[i];
  return r;
}

// Test 7: equal spheres, point-symmetric about the origin (x1 = -x0, v1 = -v0, and the
// pseudovector omega1 = omega0), so the states must stay point-symmetric.
TEST(MomentumConservation, ChungOoiTest7EqualSpheresConserveAndMirror) {
  PairSetup s;
  s.R0 = s.R1 = 0.005;
  s.x0 = {-0.0046, -0.002, -0.001};
  s.x1 = -s.x0;
  s.v0 = {1.0, 0.05, 0.0};
  s.v1 = -s.v0;
  s.w0 = s.w1 = {20.0, -40.0, 60.0};
  const PairRun r = run_pair(s);
  ASSERT_GT(r.contact_steps, 100);
  EXPECT_GT(norm(r.v[0] - s.v0), 0.1 * norm(s.v0)) << "the impact should change the velocity";
  EXPECT_GT(norm(r.w[0] - s.w0), 0.1 * norm(s.w0)) << "friction should change the spin";
  const std::string test = "5 C&O tests 7-8 equal pellet spheres R 5 mm, oblique, spinning";
  expect_near_recorded(test, "max relative drift of total linear momentum", 0.0, r.max_dp, 1e-10);
  expect_near_recorded(test, "max relative drift of total angular momentum", 0.0, r.max_dl, 1e-10);
  const double mx = norm(r.x[0] + r.x[1]) / norm(r.x[0]);
  const double mv = norm(r.v[0] + r.v[1]) / norm(r.v[0]);
  const double mw = norm(r.w[0] - r.w[1]) / norm(r.w[0]);
  expect_near_recorded(test, "mirror |x0 + x1| / |x0|, final", 0.0, mx, 1e-9);
  expect_near_recorded(test, "mirror |v0 + v1| / |v0|, final", 0.0, mv, 1e-9);
  expect_near_recorded(test, "mirror |w0 - w1| / |w0|, final", 0.0, mw, 1e-9);
}

// Test 8: unequal spheres (R 5 mm and 3 mm), oblique, both spinning.
TEST(MomentumConservation, ChungOoiTest8UnequalSpheresConserve) {
  PairSetup s;
  s.R0 = 0.005;
  s.R1 = 0.003;
  s.x0 = {-0.0049, -0.0015, 0.0005};
  s.x1 = {0.0035, 0.001, 0.0};
  s.v0 = {0.8, 0.1, 0.0};
  s.v1 = {-1.2, 0.0, 0.05};
  s.w0 = {0.0, 0.0, 50.0};
  s.w1 = {-30.0, 20.0, 0.0};
  const PairRun r = run_pair(s);
  ASSERT_GT(r.contact_steps, 100);
  EXPECT_GT(norm(r.v[1] - s.v1), 0.1 * norm(s.v1)) << "the impact should change the velocity";
  EXPECT_GT(norm(r.w[0] - s.w0), 0.1 * norm(s.w0)) << "friction should change the spin";
  const std::string test = "5 C&O tests 7-8 unequal pellet spheres R 5 / 3 mm, oblique, spinning";
  expect_near_recorded(test, "max relative drift of total linear momentum", 0.0, r.max_dp, 1e-10);
  expect_near_recorded(test, "max relative drift of total angular momentum", 0.0, r.max_dl, 1e-10);
}

// ---------------------------------------------------------------------------------------
// History rotation (physics.md Test 10, E12)
//
// Two normal forces cannot hold a rotating pair together (they only repel), so the
// kinematics are prescribed: before each step the positions are set so that the drift of
// velocity Verlet lands them exactly on the rigid-body trajectory, the velocities and spins
// are the rigid-body ones there (v_i = Omega x (x_i - c), omega_i = Omega), and the stored
// forces are zeroed so that the first half kick changes nothing. The contact law then sees
// v_t = 0 (to round-off) and a normal that turns by Omega dt per step: only (E12) acts on
// the stored spring.

// Rotation of x by angle phi about the unit axis a (Rodrigues).
Vec3 rotate(const Vec3& x, const Vec3& a, double phi) {
  return x * std::cos(phi) + cross(a, x) * std::sin(phi) + a * (dot(a, x) * (1 - std::cos(phi)));
}

struct HistoryRun {
  double len0 = 0;            // |delta_t| after the shear (pre-load)
  double max_len_dev = 0;     // max | |delta_t| / len0 - 1 | during the rotation
  double final_ratio = 0;     // |delta_t| / len0 at the end
  double expected_ratio = 0;  // projection-only prediction, sqrt(a^2 + b^2 cos^2N(dphi))/len0
  double max_normal = 0;      // max |delta_t . n| / |delta_t| during the rotation
  double turn_deg = 0;        // angle between the first and the last normal
};

HistoryRun history_rotation(bool rescale) {
  const Material m = study::pellet();
  MaterialTable t = table_with(m, study::steel(), {0.9, 10.0, 0.0}, {0.9, 10.0, 0.0});
  const double dt = 1e-6;
  WorldSettings s = quiet_settings(dt);
  s.contact.tangential.rescale_history = rescale;
  World w(std::move(t), s);
  const double R = 0.005, d = 2 * R - 1e-3 * R;      // overlap 5 um
  const Vec3 c0{-0.5 * d, 0, 0}, c1{0.5 * d, 0, 0};  // centroid at the origin
  w.particles().add(c0, R, m.density, 0);
  w.particles().add(c1, R, m.density, 0);
  w.prepare();  // contact formed at rest: delta_t = 0

  Particles& p = w.particles();
  auto drive_step = [&](const Vec3(&x)[2], const Vec3(&v)[2], const Vec3& omega) {
    for (int i = 0; i < 2; ++i) {
      p.position[i] = x[i] - v[i] * dt;  // the drift brings it to x[i]
      p.velocity[i] = v[i];
      p.omega[i] = omega;
      p.force[i] = p.torque[i] = Vec3{};
    }
    w.step();
  };
  auto pair_history = [&]() -> const ContactHistory& {
    const NeighbourList& nl = w.neighbours();
    const int k = nl.row_begin(0);
    EXPECT_LT(k, nl.row_end(0));
    EXPECT_EQ(nl.partner(k), 1);
    return nl.history(k);
  };

  // Shear: sphere 1 slides along +y at u for 200 steps (positions held), so the spring is
  // delta_t = -200 u dt y = -1 um y; with mu_s = 10 it sticks (St |delta_t| ~ 0.26 Fn).
  const double u = 0.005;
  for (int k = 0; k < 200; ++k) drive_step({c0, c1}, {Vec3{}, Vec3{0, u, 0}}, Vec3{});
  const Vec3 delta0 = pair_history().tangential;
  HistoryRun r;
  r.len0 = norm(delta0);

  // Rigid rotation by 120 deg about a = (0, 0.6, 0.8) (perpendicular to n = x) in 3000
  // steps. delta0 = -1 um y has parts along a (kept by a projection) and along a x n (the
  // direction in which n turns: a pure projection shrinks it by cos(dphi) every step).
  const Vec3 axis{0, 0.6, 0.8};
  const int steps = 3000;
  const double dphi = (2.0 * M_PI / 3.0) / steps;
  const Vec3 Omega = axis * (dphi / dt);
  const Vec3 n0{1, 0, 0};
  for (int k = 1; k <= steps; ++k) {
    const Vec3 x[2] = {rotate(c0, axis, k * dphi), rotate(c1, axis, k * dphi)};
    const Vec3 v[2] = {cross(Omega, x[0]), cross(Omega, x[1])};
    drive_step(x, v, Omega);
    const Vec3 dn = p.position[1] - p.position[0];
    const Vec3 n = dn * (1.0 / norm(dn));
    const Vec3 delta = pair_history().tangential;
    const double len = norm(delta);
    r.max_len_dev = std::max(r.max_len_dev, std::fabs(len / r.len0 - 1));
    r.max_normal = std::max(r.max_normal, std::fabs(dot(delta, n)) / len);
    if (k == steps) {
      r.final_ratio = len / r.len0;
      r.turn_deg = std::acos(std::clamp(dot(n, n0), -1.0, 1.0)) * 180.0 / M_PI;
    }
  }
  // The pair moved by ~10 mm, far beyond half the skin: the history survived list rebuilds.
  EXPECT_GT(w.neighbours().builds(), 5);
  const double a = dot(delta0, axis), b = dot(delta0, cross(axis, n0));
  r.expected_ratio = std::sqrt(a * a + b * b * std::pow(std::cos(dphi), 2.0 * steps)) / r.len0;
  return r;
}

TEST(HistoryRotation, RescaledHistoryKeepsLengthAndStaysTangential) {
  const HistoryRun r = history_rotation(true);
  const std::string test = "10 history rotation, project + rescale (default)";
  expect_near_recorded(test, "pre-load |delta_t| (um)", 1.0, r.len0 * 1e6, 1e-3);
  expect_near_recorded(test, "pair turn (deg)", 120.0, r.turn_deg, 0.1);
  EXPECT_GE(r.turn_deg, 90.0);
  expect_near_recorded(test, "max | |delta_t| / |delta_t,0| - 1 |", 0.0, r.max_len_dev, 1e-6);
  expect_near_recorded(test, "max |delta_t . n| / |delta_t|", 0.0, r.max_normal, 1e-9);
}

TEST(HistoryRotation, ProjectOnlyHistoryStaysTangentialAndShrinksAsPredicted) {
  const HistoryRun r = history_rotation(false);
  const std::string test = "10 history rotation, project only";
  expect_near_recorded(test, "pair turn (deg)", 120.0, r.turn_deg, 0.1);
  EXPECT_GE(r.turn_deg, 90.0);
  expect_near_recorded(test, "max |delta_t . n| / |delta_t|", 0.0, r.max_normal, 1e-9);
  // The length drifts: the in-plane part shrinks by cos(dphi) per step (O(dt) in total).
  expect_near_recorded(test, "final |delta_t| / |delta_t,0| vs cos^N(dphi) prediction",
                       r.expected_ratio, r.final_ratio, 1e-6);
  record(test, "final |delta_t| / |delta_t,0| (drift)", 1.0, r.final_ratio);
}

}  // namespace
}  // namespace repose
