// Verification of friction and rolling resistance on a plane (physics.md Tests 6-9):
// rolling without slip or sliding down an incline, and the deceleration and holding
// angle set by rolling friction (cdt, epsd, EDEM's RVD and standard models).
#include <gtest/gtest.h>

#include <cmath>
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

constexpr double kG = testing::kInclineG, kR = testing::kInclineRadius, kDeg = M_PI / 180.0;

TEST(Incline, RollsWithoutSlipAtFiveSeventhsGSinTheta) {
  const double mu_s = study::find_pair("pellet", "steel")->coefficients.mu_s;
  for (double deg : {10.0, 20.0, 40.0}) {
    const double th = deg * kDeg;
    ASSERT_GE(mu_s, 2.0 / 7.0 * std::tan(th));
    World w = incline(th, mu_s, 0.0, RollingModel::none);
    const double v1 = vx_at(w, 0.05), v2 = vx_at(w, 0.25);
    const double a = (v2 - v1) / 0.2;
    const std::string t = "3 incline rolls " + std::to_string(int(deg)) + " deg";
    expect_near_recorded(t, "a (m/s2)", 5.0 / 7.0 * kG * std::sin(th), a,
                         0.01 * 5.0 / 7.0 * kG * std::sin(th));
    // No slip: the contact point is at rest, v = omega_y (R - delta).
    const auto& p = w.particles();
    const double slip = p.velocity[0].x - p.omega[0].y * (kR - (kR - p.position[0].z));
    expect_near_recorded(t, "slip speed / v", 0.0, slip / v2, 1e-3);
  }
}

TEST(Incline, SlidesAndSpinsUpAboveTheRollingLimit) {
  const double mu_s = study::find_pair("pellet", "steel")->coefficients.mu_s;
  for (double deg : {55.0, 60.0, 70.0}) {
    const double th = deg * kDeg;
    ASSERT_LT(mu_s, 2.0 / 7.0 * std::tan(th));
    World w = incline(th, mu_s, 0.0, RollingModel::none);
    const double v1 = vx_at(w, 0.05);
    const double w1 = w.particles().omega[0].y;
    const double v2 = vx_at(w, 0.25);
    const double w2 = w.particles().omega[0].y;
    const std::string t = "3 incline slides " + std::to_string(int(deg)) + " deg";
    const double a = kG * (std::sin(th) - mu_s * std::cos(th));
    const double alpha = 5.0 * mu_s * kG * std::cos(th) / (2.0 * kR);
    expect_near_recorded(t, "a (m/s2)", a, (v2 - v1) / 0.2, 0.01 * a);
    expect_near_recorded(t, "alpha (rad/s2)", alpha, (w2 - w1) / 0.2, 0.01 * alpha);
  }
}

// physics.md Test 8: a sphere rolling on a flat plane is braked at (5/7) mu_r g.
TEST(RollingResistance, DeceleratesAtFiveSeventhsMuRGOnAFlatPlane) {
  const double v0 = 0.5, mu_r = 0.1;
  for (RollingModel model : {RollingModel::cdt, RollingModel::epsd, RollingModel::edem_rvd,
                             RollingModel::edem_standard}) {
    World w = incline(0.0, 0.5, mu_r, model, {v0, 0, 0}, {0, v0 / kR, 0});
    const double a = -5.0 / 7.0 * mu_r * kG;
    const double t_stop = 7.0 * v0 / (5.0 * mu_r * kG);
    const double v1 = vx_at(w, 0.1), v2 = vx_at(w, 0.5);
    const std::string t = std::string("4 rolling friction flat, ") + rolling_model_name(model);
    expect_near_recorded(t, "a (m/s2)", a, (v2 - v1) / 0.4, 0.01 * std::fabs(a));
    while (w.particles().velocity[0].x > 0 && w.time() < 2 * t_stop) w.step();
    expect_near_recorded(t, "stopping time (s)", t_stop, w.time(), 0.01 * t_stop);
    expect_near_recorded(t, "stopping distance (m)", 7 * v0 * v0 / (10 * mu_r * kG),
                         w.particles().position[0].x, 0.01 * 7 * v0 * v0 / (10 * mu_r * kG));
    // Afterwards it stays put (cdt chatters at the bound of physics.md 3.3).
    w.run(20000);
    const double chatter = mu_r * kG * kR * w.dt() / (0.4 * kR * kR);  // mu_r Fn R dt / I
    EXPECT_LT(std::fabs(w.particles().omega[0].y), 2 * chatter) << rolling_model_name(model);
  }
}

// physics.md Test 9: epsd holds a sphere on a slope iff tan(theta) <= mu_r.
TEST(RollingResistance, EpsdHoldsBelowAndRollsAboveTheThreshold) {
  const double mu_r = 0.3, mu_s = 0.9;
  {
    const double th = std::atan(0.2);
    World w = incline(th, mu_s, mu_r, RollingModel::epsd);
    w.run(50000);  // 0.5 s
    const auto& p = w.particles();
    expect_near_recorded("4 epsd incline tan=0.2 < mu_r=0.3", "distance moved in 0.5 s (m)", 0.0,
                         p.position[0].x, 1e-5);
    expect_near_recorded("4 epsd incline tan=0.2 < mu_r=0.3", "final speed (m/s)", 0.0,
                         norm(p.velocity[0]), 1e-5);
  }
  for (double tan_th : {0.4, 0.6}) {
    const double th = std::atan(tan_th);
    World w = incline(th, mu_s, mu_r, RollingModel::epsd);
    const double v1 = vx_at(w, 0.1), v2 = vx_at(w, 0.3);
    const double a = 5.0 / 7.0 * kG * (std::sin(th) - mu_r * std::cos(th));
    expect_near_recorded("4 epsd incline tan=" + std::to_string(tan_th).substr(0, 3) + " > mu_r",
                         "a (m/s2)", a, (v2 - v1) / 0.2, 0.01 * a);
  }
}

// physics.md Test 9 for the constant-torque models (cdt, edem_rvd, edem_standard). On a slope
// with tan(theta) below mu_r the torque flips with the spin every step, so the sphere chatters:
// its spin stays within one step's change, dw = (mu_r Fn R + m g sin(theta) R) dt / I, and it
// creeps downhill no faster than dw R, without gaining energy beyond that chatter (0.7 m
// (dw R)^2 rolling). The creep is these models' defect at rest; epsd holds still (above). At
// rest on a flat plane nothing moves. Above mu_r the sphere rolls at (5/7) g (sin - mu_r cos).
TEST(RollingResistance, ConstantTorqueModelsHoldUpToChatterAndRollAboveTheThreshold) {
  const double mu_r = 0.3, mu_s = 0.9;
  const double m = 4.0 / 3.0 * M_PI * kR * kR * kR * study::pellet().density;
  const double inertia = 0.4 * m * kR * kR;
  for (RollingModel model :
       {RollingModel::cdt, RollingModel::edem_rvd, RollingModel::edem_standard}) {
    const std::string name = rolling_model_name(model);
    {
      World w = incline(0.0, mu_s, mu_r, model);
      w.run(50000);
      expect_near_recorded(
          "4 " + name + " at rest on a flat plane", "distance moved in 0.5 s (m)", 0.0,
          norm(w.particles().position[0] - Vec3{0, 0, w.particles().position[0].z}), 1e-12);
      expect_near_recorded("4 " + name + " at rest on a flat plane", "spin after 0.5 s (rad/s)",
                           0.0, norm(w.particles().omega[0]), 1e-12);
    }
    {
      const double th = std::atan(0.2);
      World w = incline(th, mu_s, mu_r, model);
      w.prepare();  // fixes the step
      const double dw = (mu_r * std::cos(th) + std::sin(th)) * m * kG * kR * w.dt() / inertia;
      const double chatter_speed = dw * kR;
      double worst_energy = 0;
      for (int k = 0; k < 100; ++k) {  // 1 s
        w.run(1000);
        worst_energy = std::max(worst_energy, w.kinetic_energy());
      }
      const std::string t = "4 " + name + " incline tan=0.2 < mu_r=0.3";
      // Recorded as fractions of the bounds, so the table shows how close each comes.
      const double creep = w.particles().position[0].x / w.time();
      expect_at_most_recorded(t, "creep speed / chatter speed dw R", 1.0, creep / chatter_speed);
      EXPECT_GT(creep, 0.0) << t << ": the creep the bound is about";
      expect_at_most_recorded(t, "largest kinetic energy / 0.7 m (dw R)^2", 1.0,
                              worst_energy / (0.7 * m * chatter_speed * chatter_speed));
    }
    for (double tan_th : {0.4, 0.6}) {
      const double th = std::atan(tan_th);
      World w = incline(th, mu_s, mu_r, model);
      const double v1 = vx_at(w, 0.1), v2 = vx_at(w, 0.3);
      const double a = 5.0 / 7.0 * kG * (std::sin(th) - mu_r * std::cos(th));
      expect_near_recorded(
          "4 " + name + " incline tan=" + std::to_string(tan_th).substr(0, 3) + " > mu_r",
          "a (m/s2)", a, (v2 - v1) / 0.2, 0.01 * a);
    }
  }
}

}  // namespace
}  // namespace repose
