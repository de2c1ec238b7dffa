// Small lifting-cylinder tests end to end (a few hundred pellets, one thread, seconds
// each): the pile forms, nothing is lost, friction orders the angles, the same seed gives
// the same numbers, a particle base stays glued, and final.csv measures the same again.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "dem/errors.hpp"
#include "io/particle_table_reader.hpp"
#include "io/result_files.hpp"
#include "io/scenario_toml.hpp"
#include "measure/pile_selection.hpp"
#include "pile/protocol.hpp"
#include "support/sanitized.hpp"

namespace repose {
namespace {

// P-Steel with 300 pellets (a squat column in the 0.10 m cylinder, whatever the preset's
// container) and one friction pair for both pellet-pellet and pellet-steel.
Scenario small_pile(double mu_s, double mu_r, std::vector<std::string> extra = {}) {
  std::vector<std::string> o = {"sample.count=300",
                                "container.kind=cylinder",
                                "container.inner_diameter=0.10",
                                "container.height=0.30",
                                "pairs.pellet-pellet.mu_s=" + std::to_string(mu_s),
                                "pairs.pellet-pellet.mu_r=" + std::to_string(mu_r),
                                "pairs.pellet-steel.mu_s=" + std::to_string(mu_s),
                                "pairs.pellet-steel.mu_r=" + std::to_string(mu_r)};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_scenario("P-Steel", o);
}

// A plate of any material is base.kind = "plate"; "steel", its first name, is the same test.
TEST(SimulatePile, APlateIsTheSameTestWhateverItsKindIsCalled) {
  const std::vector<std::string> tiny = {
      "sample.count=60",           "protocol.rest_detection=false",
      "protocol.settle_time=0.05", "protocol.lift_distance=0.05",
      "protocol.final_time=0.05",  "output.vtk=false"};
  std::vector<std::string> plate = tiny;
  plate.push_back("base.kind=plate");
  EXPECT_EQ(final_csv(simulate_pile(load_scenario("P-Steel", plate))),
            final_csv(simulate_pile(load_scenario("P-Steel", tiny))));
}

// Friction beyond what bulk materials show runs, with a warning naming the pair and the key.
TEST(SimulatePile, WarnsOfFrictionAboveOne) {
  const PileResult r =
      simulate_pile(small_pile(1.5, 0.1,
                               {"protocol.rest_detection=false", "protocol.settle_time=0.05",
                                "protocol.lift_distance=0.05", "protocol.final_time=0.05"}));
  int found = 0;
  for (const std::string& w : r.warnings)
    found += w.find("mu_s = 1.5 is above 1") != std::string::npos;
  EXPECT_EQ(found, 2) << "pellet-pellet and pellet-steel";
  const PileResult fine =
      simulate_pile(small_pile(0.5, 0.1,
                               {"protocol.rest_detection=false", "protocol.settle_time=0.05",
                                "protocol.lift_distance=0.05", "protocol.final_time=0.05"}));
  for (const std::string& w : fine.warnings) EXPECT_EQ(w.find("is above 1"), std::string::npos);
}

// Every pair that can touch is needed before anything runs, with the reason.
TEST(SimulatePile, RefusesAMissingPairNamingWhyItIsNeeded) {
  const std::string beads =
      "name = \"beads\"\n[materials.glass]\ndensity = 2500.0\nyoungs_modulus = 6e10\n"
      "poisson_ratio = 0.23\n[pairs.glass-glass]\nrestitution = 0.9\nmu_s = 0.3\nmu_r = 0.05\n"
      "[pairs.glass-steel]\nrestitution = 0.6\nmu_s = 0.4\nmu_r = 0.05\n[sample]\n"
      "material = \"glass\"\ndiameter = 0.005\ncount = 300\n";
  EXPECT_NO_THROW(parse_scenario(beads, "beads.toml"));
  try {
    parse_scenario(
        beads, "beads.toml",
        {"base.kind=particles", "base.material=\"glass\"", "container.material=\"pellet\""});
    ADD_FAILURE() << "a missing pair was let through";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pairs.glass-pellet is needed but not defined: the "
                                         "sample touches the container's wall"),
              std::string::npos)
        << e.what();
  }
}

TEST(SimulatePile, FormsAPileAndLosesNothing) {
  const PileResult r = simulate_pile(small_pile(0.6, 0.5));
  EXPECT_EQ(r.particles, 300);
  ASSERT_EQ(r.final_state.size(), 300);
  for (int i = 0; i < r.final_state.size(); ++i) {
    const Vec3& x = r.final_state.position[i];
    EXPECT_GT(x.z, 0.0) << "particle " << i << " below the plate";
    EXPECT_LT(std::hypot(x.x, x.y), 0.5) << "particle " << i << " ran away";
  }
  ASSERT_EQ(r.measurement.directions.size(), 64u);
  for (std::size_t k = 0; k < kNamedDirections; ++k)
    EXPECT_TRUE(r.measurement.directions[k].valid) << r.measurement.directions[k].name;
  EXPECT_TRUE(std::isfinite(r.measurement.angle_mean));
  EXPECT_GT(r.measurement.angle_mean, 5.0);
  EXPECT_LT(r.measurement.angle_mean, 60.0);
  ASSERT_EQ(r.phases.size(), 3u);  // settle, lift, final
  EXPECT_EQ(r.phases[0].name, "settle");
  EXPECT_TRUE(r.phases[0].at_rest);
  EXPECT_TRUE(r.phases[2].at_rest);
  // The lift ended with the cylinder's lower edge above the apex.
  EXPECT_GT(r.phases[1].simulated_seconds * 0.4, r.measurement.height);
}

// Thirty pellets on a glued coke layer sink into its gaps: no particle top stands above the
// base, so the profile method has no pile to measure. The run still ends with its state and
// a warning, its angles NaN; it once stopped after the whole simulation with "input error:
// pile height H ... is not positive" (exit 2) and kept nothing.
TEST(SimulatePile, APileSunkIntoItsBaseIsAWarningNotAnError) {
  const Scenario s = load_scenario(
      "P-C", {"sample.count=30", "protocol.settle_time=0.05", "protocol.final_time=0.05",
              "protocol.lift_max_time=0.1", "output.vtk=false"});
  PileResult r;
  ASSERT_NO_THROW(r = simulate_pile(s));
  EXPECT_GT(r.final_state.size(), 30);  // the base's particles and the sample
  EXPECT_TRUE(std::isnan(r.measurement.angle_mean));
  EXPECT_TRUE(r.measurement.directions.empty());
  bool named = false;
  for (const auto& w : r.warnings) named |= w.find("pile height H") != std::string::npos;
  EXPECT_TRUE(named) << "no warning names the pile height";
  const nlohmann::json j = result_to_json(r, 1);
  EXPECT_TRUE(j["angle"]["mean"].is_null());
}

TEST(SimulatePile, LowFrictionPileIsClearlyFlatterThanHighFriction) {
  REPOSE_SKIP_WHEN_SANITIZED();
  const PileResult low = simulate_pile(small_pile(0.1, 0.05));
  const PileResult high = simulate_pile(small_pile(0.6, 0.5));
  // A low-friction pile may spread into a single layer, where no slope can be fitted:
  // then its angle is undefined and its height one diameter.
  EXPECT_LT(low.measurement.height, 0.6 * high.measurement.height);
  if (std::isfinite(low.measurement.angle_mean)) {
    EXPECT_LT(low.measurement.angle_mean, high.measurement.angle_mean - 5.0);
  }
  EXPECT_GT(high.measurement.angle_mean, 15.0);
}

TEST(SimulatePile, SameSeedGivesTheSameResultAndAnotherSeedDoesNot) {
  REPOSE_SKIP_WHEN_SANITIZED();
  const Scenario s = small_pile(0.5, 0.3, {"protocol.final_time=0.5"});
  const PileResult a = simulate_pile(s), b = simulate_pile(s);
  nlohmann::json ja = result_to_json(a, 1), jb = result_to_json(b, 1);
  for (auto* j : {&ja, &jb}) {  // timings differ by nature
    j->erase("wall_seconds");
    j->erase("particle_steps_per_second");
    for (auto& p : (*j)["phases"]) p.erase("wall_seconds");
  }
  EXPECT_EQ(ja.dump(), jb.dump());
  EXPECT_EQ(final_csv(a), final_csv(b));
  Scenario other = s;
  other.seed = 2;
  EXPECT_NE(final_csv(simulate_pile(other)), final_csv(a));
}

TEST(SimulatePile, FixedDurationPhasesLastTheirTime) {
  const Scenario s = small_pile(0.5, 0.3,
                                {"protocol.rest_detection=false", "protocol.settle_time=0.3",
                                 "protocol.lift_distance=0.05", "protocol.final_time=0.2"});
  const PileResult r = simulate_pile(s);
  ASSERT_EQ(r.phases.size(), 3u);
  EXPECT_NEAR(r.phases[0].simulated_seconds, 0.3, r.time_step);
  EXPECT_NEAR(r.phases[1].simulated_seconds, 0.05 / 0.4, r.time_step);
  EXPECT_NEAR(r.phases[2].simulated_seconds, 0.2, r.time_step);
}

TEST(SimulatePile, ParticleBaseStaysGluedAndTheFinalCsvMeasuresTheSame) {
  const Scenario s = small_pile(0.5, 0.3,
                                {"base.kind=\"particles\"", "base.material=\"pellet\"",
                                 "base.diameter=0.010", "base.radius=0.12"});
  const PileResult r = simulate_pile(s);
  ASSERT_GT(r.base_particles, 100);
  // The base phases last what the protocol gives them (the spread phase, the first of the
  // run, once ran 2^20 steps: the world's step was not known before it was prepared).
  ASSERT_GE(r.phases.size(), 2u);
  EXPECT_EQ(r.phases[0].name, "base spread");
  EXPECT_NEAR(r.phases[0].simulated_seconds, 0.6 * s.protocol.base_settle_time, r.time_step);
  EXPECT_EQ(r.phases[1].name, "base");
  EXPECT_LE(r.phases[1].simulated_seconds, 0.4 * s.protocol.base_settle_time + r.time_step);
  int frozen = 0, on_top = 0;
  for (int i = 0; i < r.final_state.size(); ++i) {
    if (!r.final_state.frozen[i]) continue;
    ++frozen;
    EXPECT_EQ(norm(r.final_state.velocity[i]), 0.0);
    if (r.final_state.position[i].z > 0.0051) ++on_top;  // not touching the plate
  }
  EXPECT_EQ(frozen, r.base_particles);
  EXPECT_LT(on_top, 0.02 * frozen) << "the layer of one diameter is not a monolayer";
  EXPECT_GT(r.measurement.angle_mean, 5.0);

  // final.csv read back and measured with the same options gives the same angle.
  const auto path = std::filesystem::temp_directory_path() / "repose_test_final.csv";
  std::ofstream(path) << final_csv(r);
  const ParticleTable t = read_particle_table(path.string());
  std::filesystem::remove(path);
  ProfileOptions o = r.measurement_options;
  EXPECT_DOUBLE_EQ(auto_base_z(t), o.base_z);
  const PileMeasurement m = measure_pile(pile_particles(t, true), o);
  EXPECT_DOUBLE_EQ(m.angle_mean, r.measurement.angle_mean);
  EXPECT_DOUBLE_EQ(m.height, r.measurement.height);
}

}  // namespace
}  // namespace repose
