// Time-step bounds against physics.md section 4 (Test 11), and refusal of unsafe steps.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dem/contact/effective_properties.hpp"
#include "dem/errors.hpp"
#include "dem/timestep.hpp"
#include "dem/world.hpp"
#include "study/study_data.hpp"

namespace repose {
namespace {

double mass_of(const Material& m, double R) {
  return 4.0 / 3.0 * M_PI * R * R * R * m.density;
}

TEST(TimeStep, RayleighTimesOfTheStudyMaterials) {
  // physics.md table: pellet 258.8 us, coke 48.9 us, sinter 21.0 us.
  EXPECT_NEAR(rayleigh_time(study::pellet(), 0.005) * 1e6, 258.8, 0.3);
  EXPECT_NEAR(rayleigh_time(study::coke(), 0.0065) * 1e6, 48.9, 0.1);
  EXPECT_NEAR(rayleigh_time(study::sinter(), 0.004) * 1e6, 21.0, 0.1);
}

TEST(TimeStep, HertzDurationsOfTheStudyMaterials) {
  // physics.md table: particle-particle T_H at 0.5 and 2 m/s; sinter-steel at 2 m/s 68 us.
  struct Case {
    Material m;
    double R, t05, t2;
  };
  for (const Case& c :
       {Case{study::pellet(), 0.005, 792, 600}, Case{study::coke(), 0.0065, 223, 169},
        Case{study::sinter(), 0.004, 102, 77}}) {
    const double E = effective_youngs(c.m, c.m), m = mass_of(c.m, c.R);
    EXPECT_NEAR(hertz_contact_time(E, c.R / 2, m / 2, 0.5) * 1e6, c.t05, 0.01 * c.t05) << c.m.name;
    EXPECT_NEAR(hertz_contact_time(E, c.R / 2, m / 2, 2.0) * 1e6, c.t2, 0.01 * c.t2) << c.m.name;
  }
  const Material s = study::sinter();
  const double tw =
      hertz_contact_time(effective_youngs(s, study::steel()), 0.004, mass_of(s, 0.004), 2.0);
  EXPECT_NEAR(tw * 1e6, 68, 1.0);
}

TEST(TimeStep, StudyStepForSinterWarnsButRunsAndTooLargeIsRefused) {
  MaterialTable t = study::table();
  TimeStepInputs in;
  in.particles.push_back({t.id("sinter"), 0.004, mass_of(study::sinter(), 0.004)});
  in.wall_materials.push_back(t.id("steel"));
  const TimeStepLimits L = time_step_limits(t, in);
  EXPECT_NEAR(L.rayleigh * 1e6, 21.0, 0.1);
  const auto warnings = check_time_step(1.5e-5, L);  // 71 % of T_R: the study's choice
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("Rayleigh"), std::string::npos);
  EXPECT_TRUE(check_time_step(0.5 * L.recommended, L).empty());
  try {
    check_time_step(3e-5, L);
    ADD_FAILURE() << "a step above the Rayleigh time was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("time_step"), std::string::npos) << msg;
    EXPECT_NE(msg.find("3e-05"), std::string::npos) << msg;  // the step given
    EXPECT_NE(msg.find("2.10"), std::string::npos) << msg;   // and the bound
  }
}

TEST(TimeStep, WorldPicksTheRecommendedStepWhenNoneIsGiven) {
  WorldSettings s;
  World w(study::table(), s);
  w.particles().add({0, 0, 1}, 0.005, study::pellet().density, w.materials().id("pellet"));
  w.prepare();
  EXPECT_DOUBLE_EQ(w.dt(), w.time_step_limits().recommended);
  // Pellet: 0.2 T_R = 51.8 us, but 20 steps per 2 m/s contact (T_H = 600 us) give 30 us.
  const Material p = study::pellet();
  const double th = hertz_contact_time(effective_youngs(p, p), 0.0025, mass_of(p, 0.005) / 2, 2.0);
  EXPECT_NEAR(w.dt(), std::min(0.2 * rayleigh_time(p, 0.005), th / 20), 1e-12);
  EXPECT_NEAR(w.dt() * 1e6, 30.0, 0.5);
}

}  // namespace
}  // namespace repose
