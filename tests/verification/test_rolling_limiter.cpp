// Verification of the moment limiter of the constant-torque rolling models (physics.md 3.6)
// against analytic answers, for cdt, EDEM's RVD and EDEM's standard model: a sphere rolling on
// a plane still decelerates at (5/7) mu_r g and stops where it should, then stays dead still;
// on a slope it holds below tan(theta) = mu_r without creep and rolls at the analytic rate
// above; a spin braked by one contact (a plane, a glued sphere) or by three stops at the
// analytic time, exactly, and its energy never grows.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "study/study_data.hpp"
#include "support/incline_rig.hpp"
#include "support/record.hpp"

namespace repose {
namespace {

using testing::expect_at_most_recorded;
using testing::expect_near_recorded;
using testing::incline;
using testing::vx_at;

constexpr double kG = testing::kInclineG, kR = testing::kInclineRadius;
constexpr RollingModel kConstantTorque[] = {RollingModel::cdt, RollingModel::edem_rvd,
                                            RollingModel::edem_standard};

double pellet_mass() {
  return 4.0 / 3.0 * M_PI * kR * kR * kR * study::pellet().density;
}

TEST(RollingLimiter, RollingSphereDeceleratesAtFiveSeventhsMuRGAndStopsDead) {
  const double v0 = 0.5, mu_r = 0.1;
  for (RollingModel model : kConstantTorque) {
    const std::string t = std::string("5 limiter rolling flat, ") + rolling_model_name(model);
    World w = incline(0.0, 0.5, mu_r, model, {v0, 0, 0}, {0, v0 / kR, 0}, RollingLimiter::stop);
    const double a = -5.0 / 7.0 * mu_r * kG;
    const double t_stop = 7.0 * v0 / (5.0 * mu_r * kG);
    const double v1 = vx_at(w, 0.1), v2 = vx_at(w, 0.5);
    expect_near_recorded(t, "a (m/s2)", a, (v2 - v1) / 0.4, 0.01 * std::fabs(a));
    while (w.particles().velocity[0].x > 0 && w.time() < 2 * t_stop) w.step();
    expect_near_recorded(t, "stopping time (s)", t_stop, w.time(), 0.01 * t_stop);
    const double distance = 7 * v0 * v0 / (10 * mu_r * kG);
    expect_near_recorded(t, "stopping distance (m)", distance, w.particles().position[0].x,
                         0.01 * distance);
    w.run(20000);  // the tangential spring's last swing dies out
    const Vec3 x = w.particles().position[0];
    w.run(20000);
    const Particles& p = w.particles();
    expect_at_most_recorded(t, "|omega| 0.2 s after (rad/s)", 1e-9, norm(p.omega[0]));
    expect_at_most_recorded(t, "|v| 0.2 s after (m/s)", 1e-9, norm(p.velocity[0]));
    expect_at_most_recorded(t, "distance moved in the last 0.2 s (m)", 1e-12,
                            norm(p.position[0] - x));
  }
}

TEST(RollingLimiter, HoldsASphereBelowTanThetaEqualsMuRAndRollsAbove) {
  const double mu_r = 0.3, mu_s = 0.9;
  for (RollingModel model : kConstantTorque) {
    const std::string name = rolling_model_name(model);
    for (double tan_th : {0.2, 0.285}) {
      World w = incline(std::atan(tan_th), mu_s, mu_r, model, {}, {}, RollingLimiter::stop);
      w.run(50000);  // 0.5 s
      const Vec3 x = w.particles().position[0];
      w.run(50000);
      const Particles& p = w.particles();
      const std::string t = "5 limiter " + name +
                            " incline tan=" + testing::table_number("%.3g", tan_th) + " < mu_r=0.3";
      expect_at_most_recorded(t, "|omega| after 1 s (rad/s)", 1e-9, norm(p.omega[0]));
      expect_at_most_recorded(t, "|v| after 1 s (m/s)", 1e-9, norm(p.velocity[0]));
      expect_at_most_recorded(t, "distance moved in 0.5-1 s (m)", 1e-12, norm(p.position[0] - x));
    }
    for (double tan_th : {0.315, 0.4, 0.6}) {
      const double th = std::atan(tan_th);
      World w = incline(th, mu_s, mu_r, model, {}, {}, RollingLimiter::stop);
      const double v1 = vx_at(w, 0.1), v2 = vx_at(w, 0.3);
      // Rolling without slip about the contact point, r = R - delta below the centre:
      // m a = m g sin - Ft, I a / r = Ft r - mu_r Fn R_cap, R_cap = R (R - delta for the
      // standard model). Just above the threshold the overlap matters: here it is 1 % of a.
      const double r = kR - testing::incline_overlap(th);
      const double cap_arm = model == RollingModel::edem_standard ? r : kR;
      const double a = (kG * std::sin(th) - mu_r * kG * std::cos(th) * cap_arm / r) /
                       (1.0 + 0.4 * kR * kR / (r * r));
      expect_near_recorded(
          "5 limiter " + name + " incline tan=" + testing::table_number("%.3g", tan_th) + " > mu_r",
          "a (m/s2)", a, (v2 - v1) / 0.2, 0.01 * a);
    }
  }
}

// A spin braked by rolling resistance alone (no tangential force): omega falls by
// cap dt / I each step until the limiter stops it. Runs to limit_time, noting when the spin of
// `row` stops and whether its rotational energy ever grows, then 0.2 s more for the largest
// spin after the stop.
struct SpinDown {
  double stop_time = NAN, largest_spin_after = 0;
  bool energy_grew = false;
};
SpinDown spin_down(World& w, int row, double limit_time) {
  SpinDown r;
  double last = INFINITY;
  auto watch = [&] {
    const double e = norm2(w.particles().omega[row]);
    if (e > last) r.energy_grew = true;
    last = e;
  };
  while (w.time() < limit_time) {
    w.step();
    watch();
    if (std::isnan(r.stop_time) && norm(w.particles().omega[row]) <= 1e-9) r.stop_time = w.time();
  }
  for (int k = 0; k < 20000; ++k) {
    w.step();
    watch();
    r.largest_spin_after = std::max(r.largest_spin_after, norm(w.particles().omega[row]));
  }
  return r;
}

WorldSettings braking_only(RollingModel model, RollingLimiter limiter) {
  WorldSettings s = testing::quiet_settings(1e-5, model);
  s.gravity = {0, 0, -kG};
  s.contact.tangential_model = TangentialModel::none;
  s.contact.rolling_limiter = limiter;
  return s;
}

// Static overlap of a contact carrying `force` between effective modulus E* and radius R*.
double hertz_overlap(double force, double E_eff, double R_eff) {
  return std::pow(3 * force / (4 * E_eff * std::sqrt(R_eff)), 2.0 / 3);
}

TEST(RollingLimiter, SpinOnAPlaneStopsExactlyAtTheAnalyticTimeAndNeverGainsEnergy) {
  const double mu_r = 0.3, w0 = 20.0;
  const Material pellet = study::pellet(), steel = study::steel();
  const double m = pellet_mass(), inertia = 0.4 * m * kR * kR;
  for (RollingModel model : kConstantTorque) {
    const std::string t = std::string("5 limiter spin on a plane, ") + rolling_model_name(model);
    for (RollingLimiter limiter : {RollingLimiter::stop, RollingLimiter::none}) {
      MaterialTable table = testing::table_with(
          pellet, steel, study::find_pair("pellet", "pellet")->coefficients, {0.62, 0.5, mu_r});
      World w(std::move(table), braking_only(model, limiter));
      w.add_wall(make_plane_wall("plane", 1, {0, 0, 0}, {0, 0, 1}));
      const double delta = hertz_overlap(m * kG, effective_youngs(pellet, steel), kR);
      w.particles().add({0, 0, kR - delta}, kR, pellet.density, 0, false, {}, {w0, 0, 0});
      // The arm: R* = R on a wall, and R - delta for the standard model.
      const double arm = model == RollingModel::edem_standard ? kR - delta : kR;
      const double t_stop = inertia * w0 / (mu_r * arm * m * kG);
      const SpinDown r = spin_down(w, 0, 1.5 * t_stop);
      if (limiter == RollingLimiter::none) {
        // Without the limiter the spin chatters about zero, within one step's change.
        EXPECT_GT(r.largest_spin_after, 1e-6) << t;
        continue;
      }
      expect_near_recorded(t, "stopping time (s)", t_stop, r.stop_time, 0.01 * t_stop);
      expect_at_most_recorded(t, "largest |omega| in the 0.2 s after (rad/s)", 1e-9,
                              r.largest_spin_after);
      EXPECT_FALSE(r.energy_grew) << t;
    }
  }
}

TEST(RollingLimiter, SpinOnAGluedSphereStopsExactlyAtTheAnalyticTime) {
  const double mu_r = 0.3, w0 = 20.0;
  const Material pellet = study::pellet(), steel = study::steel();
  const double m = pellet_mass(), inertia = 0.4 * m * kR * kR;
  for (RollingModel model : kConstantTorque) {
    const std::string t =
        std::string("5 limiter spin on a glued sphere, ") + rolling_model_name(model);
    MaterialTable table = testing::table_with(pellet, steel, {0.42, 0.5, mu_r}, {0.62, 0.5, mu_r});
    World w(std::move(table), braking_only(model, RollingLimiter::stop));
    // Balanced on top of a glued pellet: the normal stays vertical, nothing pushes it aside.
    const double delta = hertz_overlap(m * kG, effective_youngs(pellet, pellet), 0.5 * kR);
    w.particles().add({0, 0, 0}, kR, pellet.density, 0, true);
    const int free_row =
        w.particles().add({0, 0, 2 * kR - delta}, kR, pellet.density, 0, false, {}, {w0, 0, 0});
    // R* = R/2 for two equal spheres; the standard model's arm is the centre-to-contact one.
    const double arm = model == RollingModel::edem_standard ? kR - 0.5 * delta : 0.5 * kR;
    const double t_stop = inertia * w0 / (mu_r * arm * m * kG);
    const SpinDown r = spin_down(w, free_row, 1.5 * t_stop);
    expect_near_recorded(t, "stopping time (s)", t_stop, r.stop_time, 0.01 * t_stop);
    expect_at_most_recorded(t, "largest |omega| in the 0.2 s after (rad/s)", 1e-9,
                            r.largest_spin_after);
    EXPECT_FALSE(r.energy_grew) << t;
    EXPECT_EQ(norm(w.particles().omega[0]), 0.0) << t << ": the glued pellet never turns";
  }
}

// Three contacts at once: a pellet dropped into a pocket of three glued pellets with a random
// spin. Each contact brakes the spin's part in its own tangent plane, so the summed torque is
// not along the spin; the limiter still never lets the energy grow, and stops the spin dead.
TEST(RollingLimiter, SpinInAPocketOfThreeGluedSpheresStopsAndNeverGainsEnergy) {
  const double mu_r = 0.3;
  const Material pellet = study::pellet(), steel = study::steel();
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 10.0);
  for (RollingModel model : kConstantTorque) {
    const std::string t = std::string("5 limiter spin in a pocket, ") + rolling_model_name(model);
    MaterialTable table = testing::table_with(pellet, steel, {0.42, 0.5, mu_r}, {0.62, 0.5, mu_r});
    World w(std::move(table), braking_only(model, RollingLimiter::stop));
    for (int k = 0; k < 3; ++k) {
      const double a = 2 * M_PI * k / 3;
      w.particles().add({1.2 * kR * std::cos(a), 1.2 * kR * std::sin(a), 0}, kR, pellet.density, 0,
                        true);
    }
    const Vec3 spin{normal(rng), normal(rng), normal(rng)};
    // Centre 2R from each glued centre (1.2 R out, height sqrt(4 - 1.44) R), dropped from 0.1 R.
    const int free_row = w.particles().add({0, 0, (std::sqrt(4.0 - 1.44) + 0.1) * kR}, kR,
                                           pellet.density, 0, false, {}, spin);
    const SpinDown r = spin_down(w, free_row, 0.3);
    EXPECT_EQ(w.last_stats().contacts, 3) << t;
    EXPECT_FALSE(r.energy_grew) << t;
    EXPECT_LT(r.stop_time, 0.3) << t;
    expect_at_most_recorded(t, "largest |omega| in the 0.2 s after (rad/s)", 1e-9,
                            r.largest_spin_after);
  }
}

}  // namespace
}  // namespace repose
