// Every built-in preset against the study's data (study/study_data.hpp): one preset per group,
// the group's pile and base, and the study's materials, pairs, time step and lift speed for
// every value the preset file states. A figure changed on one side only fails here.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

#include "io/scenario_toml.hpp"
#include "pile/presets.hpp"
#include "study/study_data.hpp"

namespace repose {
namespace {

std::string two_decimals(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

TEST(Presets, OnePresetPerGroupOfTheStudy) {
  std::set<std::string> groups, names;
  for (const auto& g : study::groups()) groups.insert(g.name);
  for (const auto& p : presets()) names.insert(p.name);
  EXPECT_EQ(names, groups);
}

TEST(Presets, EveryPresetStatesTheStudysFigures) {
  for (const auto& preset : presets()) {
    SCOPED_TRACE("preset " + preset.name);
    const study::Group* g = study::find_group(preset.name);
    ASSERT_NE(g, nullptr);
    const Scenario s = parse_scenario(preset.text, "preset " + preset.name);
    EXPECT_EQ(s.name, g->name);
    // The description names the group and its lab angle; the file names the varied pair.
    EXPECT_NE(preset.description.find("study group " + g->name + ", lab angle " +
                                      two_decimals(g->lab_angle) + " deg"),
              std::string::npos)
        << preset.description;
    EXPECT_NE(preset.text.find("Varied pair of the study: " + g->varied_a + "-" + g->varied_b),
              std::string::npos);

    for (const auto& m : s.materials) {
      const study::StudyMaterial* sm = study::find_material(m.name);
      ASSERT_NE(sm, nullptr) << m.name;
      EXPECT_EQ(m.density, sm->material.density) << m.name;
      EXPECT_EQ(m.youngs_modulus, sm->material.youngs_modulus) << m.name;
      EXPECT_EQ(m.poisson_ratio, sm->material.poisson_ratio) << m.name;
    }
    for (const auto& p : s.pairs) {
      const study::StudyPair* sp = study::find_pair(p.a, p.b);
      ASSERT_NE(sp, nullptr) << p.a << "-" << p.b;
      EXPECT_EQ(p.coefficients.restitution, sp->coefficients.restitution) << p.a << "-" << p.b;
      EXPECT_EQ(p.coefficients.mu_s, sp->coefficients.mu_s) << p.a << "-" << p.b;
      EXPECT_EQ(p.coefficients.mu_r, sp->coefficients.mu_r) << p.a << "-" << p.b;
    }

    EXPECT_EQ(s.sample.material, g->pile);
    EXPECT_EQ(s.sample.distribution, "fixed");
    EXPECT_EQ(s.sample.diameter, study::find_material(g->pile)->diameter);
    if (g->particle_base()) {
      EXPECT_EQ(s.base.kind, "particles");
      EXPECT_EQ(s.base.material, g->base);
      EXPECT_EQ(s.base.diameter, study::find_material(g->base)->diameter);
    } else {
      EXPECT_EQ(s.base.kind, "steel");
      EXPECT_EQ(s.base.material, "steel");
    }
    EXPECT_EQ(s.container.material, "steel");
    EXPECT_EQ(s.time_step, study::kTimeStep);
    EXPECT_EQ(s.protocol.lift_speed, study::kLiftSpeed);
  }
}

TEST(StudyData, GroupsNameDefinedMaterialsAndPairs) {
  EXPECT_EQ(study::groups().size(), 7u);
  for (const auto& g : study::groups()) {
    EXPECT_NE(study::find_material(g.pile), nullptr) << g.name;
    EXPECT_NE(study::find_material(g.base), nullptr) << g.name;
    EXPECT_EQ(g.varied_a, g.pile) << g.name;
    EXPECT_EQ(g.varied_b, g.base) << g.name;
    EXPECT_NE(study::find_pair(g.varied_a, g.varied_b), nullptr) << g.name;
    EXPECT_GT(g.lab_angle, 0) << g.name;
  }
  // The table holds every pair of the study in either order.
  const MaterialTable t = study::table();
  EXPECT_EQ(t.pair(t.id("coke"), t.id("pellet")).mu_s,
            study::find_pair("pellet", "coke")->coefficients.mu_s);
}

}  // namespace
}  // namespace repose
