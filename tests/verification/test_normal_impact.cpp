// Verification of the normal contact law against Hertz theory (physics.md Tests 1-3):
// restitution from the damping law, contact duration, peak overlap and force, energy.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/contact/effective_properties.hpp"
#include "study/study_data.hpp"
#include "support/record.hpp"
#include "support/rigs.hpp"

namespace repose {
namespace {

using testing::expect_near_recorded;
using testing::quiet_settings;
using testing::table_with;

struct ImpactOutcome {
  double restitution;   // |relative normal speed after| / |before|
  double contact_time;  // s, steps with overlap > 0 times dt
  double max_overlap;   // m
  double max_force;     // N, largest normal contact force seen
  double energy_ratio;  // kinetic energy after / before
};

// Two equal spheres approaching head-on along x at +-v/2 (relative speed v).
ImpactOutcome sphere_sphere(const Material& m, double R, double v, double e, double dt_fraction) {
  MaterialTable t = table_with(m, study::steel(), {e, 0.0, 0.0}, {e, 0.0, 0.0});
  const double mass = 4.0 / 3.0 * M_PI * R * R * R * m.density;
  const double E_eff = effective_youngs(m, m);
  const double th = hertz_contact_time(E_eff, R / 2, mass / 2, v);
  World w(std::move(t), quiet_settings(th * dt_fraction));
  const double gap = 1e-3 * R;
  w.particles().add({-R - gap, 0, 0}, R, m.density, 0, false, {0.5 * v, 0, 0});
  w.particles().add({R + gap, 0, 0}, R, m.density, 0, false, {-0.5 * v, 0, 0});
  const double e0 = w.kinetic_energy();
  ImpactOutcome o{};
  long in_contact = 0;
  for (long s = 0; s < 200000; ++s) {
    w.step();
    const auto& p = w.particles();
    const double dist = p.position[1].x - p.position[0].x;
    const double overlap = 2 * R - dist;
    if (overlap > 0) {
      ++in_contact;
      o.max_overlap = std::max(o.max_overlap, overlap);
      o.max_force = std::max(o.max_force, std::fabs(p.force[0].x));
    } else if (in_contact > 0) {
      break;
    }
  }
  const auto& p = w.particles();
  o.restitution = (p.velocity[1].x - p.velocity[0].x) / v;
  o.contact_time = in_contact * w.dt();
  o.energy_ratio = w.kinetic_energy() / e0;
  return o;
}

// A sphere falling (no gravity) at speed v onto a plane of wall material `wall`.
ImpactOutcome sphere_plane(const Material& m, const Material& wall, double R, double v, double e,
                           double dt_fraction) {
  MaterialTable t = table_with(m, wall, {e, 0.0, 0.0}, {e, 0.0, 0.0});
  const double mass = 4.0 / 3.0 * M_PI * R * R * R * m.density;
  const double th = hertz_contact_time(effective_youngs(m, wall), R, mass, v);
  World w(std::move(t), quiet_settings(th * dt_fraction));
  w.add_wall(make_plane_wall("floor", 1, {0, 0, 0}, {0, 0, 1}));
  w.particles().add({0, 0, R * (1 + 1e-3)}, R, m.density, 0, false, {0, 0, -v});
  const double e0 = w.kinetic_energy();
  ImpactOutcome o{};
  long in_contact = 0;
  for (long s = 0; s < 200000; ++s) {
    w.step();
    const double overlap = R - w.particles().position[0].z;
    if (overlap > 0) {
      ++in_contact;
      o.max_overlap = std::max(o.max_overlap, overlap);
      o.max_force = std::max(o.max_force, w.particles().force[0].z);
    } else if (in_contact > 0) {
      break;
    }
  }
  o.restitution = w.particles().velocity[0].z / v;
  o.contact_time = in_contact * w.dt();
  o.energy_ratio = w.kinetic_energy() / e0;
  return o;
}

// Test 1 of the issue: restitution of the study's materials, sphere-sphere and sphere-plate.
TEST(NormalImpact, RestitutionMatchesInputForStudyMaterials) {
  const Material mats[] = {study::pellet(), study::sinter(), study::coke()};
  const double radii[] = {0.005, 0.004, 0.0065};
  for (int k = 0; k < 3; ++k)
    for (double e : {0.2, 0.42, 0.62, 0.9}) {
      for (double v : {0.5, 2.0}) {
        const ImpactOutcome pp = sphere_sphere(mats[k], radii[k], v, e, 1.0 / 400);
        const std::string tag =
            " e=" + std::to_string(e).substr(0, 4) + " v=" + std::to_string(v).substr(0, 3);
        expect_near_recorded("1 restitution " + mats[k].name + "-" + mats[k].name, "e" + tag, e,
                             pp.restitution, 0.02 * e);
        const ImpactOutcome pw = sphere_plane(mats[k], study::steel(), radii[k], v, e, 1.0 / 400);
        expect_near_recorded("1 restitution " + mats[k].name + "-steel", "e" + tag, e,
                             pw.restitution, 0.02 * e);
      }
    }
}

// physics.md 2.1: without clipping the damping law returns exactly the input e.
TEST(NormalImpact, RestitutionIsExactWithoutClippingAndSpeedIndependent) {
  for (double e : {0.2, 0.4, 0.6, 0.8})
    for (double v : {0.5, 3.9, 5.0}) {
      const ImpactOutcome o =
          sphere_plane(testing::alumina(), testing::cast_iron(), 0.0025, v, e, 1.0 / 1000);
      expect_near_recorded(
          "3 restitution alumina-cast iron",
          "e=" + std::to_string(e).substr(0, 3) + " v=" + std::to_string(v).substr(0, 3), e,
          o.restitution, 0.005 * e);
    }
}

// Test 2 of the issue: elastic impact lasts the Hertz time and conserves energy.
TEST(NormalImpact, UndampedContactDurationAndEnergy) {
  for (const Material& m : {study::pellet(), study::sinter(), study::coke()}) {
    const double R = 0.005, v = 1.0;
    const double mass = 4.0 / 3.0 * M_PI * R * R * R * m.density;
    const double th = hertz_contact_time(effective_youngs(m, m), R / 2, mass / 2, v);
    const ImpactOutcome o = sphere_sphere(m, R, v, 1.0, 1.0 / 1000);
    expect_near_recorded("2 undamped impact " + m.name, "contact time (s)", th, o.contact_time,
                         0.02 * th);
    expect_near_recorded("2 undamped impact " + m.name, "KE after / before", 1.0, o.energy_ratio,
                         1e-4);
    EXPECT_NEAR(o.restitution, 1.0, 1e-4) << m.name;
  }
}

// Chung & Ooi Test 1: two spheres at +-10 m/s; peak overlap, force and duration (physics.md).
TEST(NormalImpact, ChungOoiTest1SphereSphere) {
  struct Case {
    Material m;
    double overlap_um, force_kN, time_us;
  };
  for (const Case& c : {Case{testing::glass(), 274.1, 10.70, 40.34},
                        Case{testing::limestone(), 368.3, 7.108, 54.20}}) {
    const ImpactOutcome o = sphere_sphere(c.m, 0.01, 20.0, 1.0, 1.0 / 500);
    const std::string t = "C&O test 1 " + c.m.name;
    expect_near_recorded(t, "max overlap (um)", c.overlap_um, o.max_overlap * 1e6,
                         0.01 * c.overlap_um);
    expect_near_recorded(t, "max force (kN)", c.force_kN, o.max_force * 1e-3, 0.01 * c.force_kN);
    expect_near_recorded(t, "contact time (us)", c.time_us, o.contact_time * 1e6, 0.01 * c.time_us);
    expect_near_recorded(t, "KE after / before", 1.0, o.energy_ratio, 1e-4);
  }
}

// Chung & Ooi Test 2: sphere R = 0.1 m at 0.2 m/s onto a rigid plane.
TEST(NormalImpact, ChungOoiTest2SpherePlane) {
  struct Case {
    Material m;
    double overlap_um, force_kN, time_us;
  };
  for (const Case& c : {Case{testing::al_alloy(), 49.72, 11.37, 731.6},
                        Case{testing::mg_alloy(), 52.12, 7.233, 767.0}}) {
    // physics.md: Yade's wall is 1000x stiffer; the difference from rigid is negligible.
    const ImpactOutcome o =
        sphere_plane(c.m, testing::rigid_wall_for(c.m), 0.1, 0.2, 1.0, 1.0 / 500);
    const std::string t = "C&O test 2 " + c.m.name;
    expect_near_recorded(t, "max overlap (um)", c.overlap_um, o.max_overlap * 1e6,
                         0.01 * c.overlap_um);
    expect_near_recorded(t, "max force (kN)", c.force_kN, o.max_force * 1e-3, 0.01 * c.force_kN);
    expect_near_recorded(t, "contact time (us)", c.time_us, o.contact_time * 1e6, 0.01 * c.time_us);
  }
}

// physics.md 2.1: with clipping on, the rebound is livelier than requested.
TEST(NormalImpact, ClippedNormalForceGivesDocumentedRestitution) {
  const double e_in[] = {0.2, 0.4, 0.6, 0.8};
  const double e_out[] = {0.325, 0.472, 0.632, 0.808};
  for (int k = 0; k < 4; ++k) {
    MaterialTable t =
        table_with(testing::alumina(), testing::cast_iron(), {e_in[k], 0, 0}, {e_in[k], 0, 0});
    const double R = 0.0025, v = 3.9;
    const double mass = 4.0 / 3.0 * M_PI * R * R * R * 4000.0;
    const double th =
        hertz_contact_time(effective_youngs(testing::alumina(), testing::cast_iron()), R, mass, v);
    WorldSettings s = quiet_settings(th / 1000);
    s.contact.limit_normal_force = true;
    World w(std::move(t), s);
    w.add_wall(make_plane_wall("floor", 1, {0, 0, 0}, {0, 0, 1}));
    w.particles().add({0, 0, R * 1.001}, R, 4000.0, 0, false, {0, 0, -v});
    bool touched = false;
    for (long st = 0; st < 100000; ++st) {
      w.step();
      const bool in = w.particles().position[0].z < R;
      touched |= in;
      if (touched && !in) break;
    }
    expect_near_recorded("3 restitution, Fn clipped at 0",
                         "e_in=" + std::to_string(e_in[k]).substr(0, 3), e_out[k],
                         w.particles().velocity[0].z / v, 0.005);
  }
}

}  // namespace
}  // namespace repose
