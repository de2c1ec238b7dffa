// Scenario reading: defaults, presets, overrides with dotted keys (pairs in either order),
// refusal of unknown keys, wrong types and out-of-range values with source and key, and the
// JSON form read back to the same scenario.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dem/errors.hpp"
#include "io/scenario_toml.hpp"
#include "pile/presets.hpp"
#include "study/study_data.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

std::string error_of(const std::string& text, std::vector<std::string> overrides = {}) {
  try {
    parse_scenario(text, "test.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, OverridesTakeDottedKeysAndPairsInEitherOrder) {
  const Scenario s =
      load_scenario("P-Steel", {"pairs.steel-pellet.mu_s=0.45", "pairs.pellet-steel.mu_r=0.20",
                                "protocol.lift_speed=0.3", "sample.count=1234", "time_step=1e-5",
                                "seed=7", "contact.rolling=epsd2", "contact.rolling_limiter=none",
                                "protocol.rest_detection=false", "protocol.lift_distance=0.35",
                                "container.inner_diameter=0.12"});
  EXPECT_DOUBLE_EQ(s.find_pair("pellet", "steel")->coefficients.mu_s, 0.45);
  EXPECT_DOUBLE_EQ(s.find_pair("pellet", "steel")->coefficients.mu_r, 0.20);
  EXPECT_EQ(s.pairs.size(), load_scenario("P-Steel").pairs.size());  // no duplicate pair
  EXPECT_DOUBLE_EQ(s.protocol.lift_speed, 0.3);
  EXPECT_EQ(s.sample.count, 1234);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.contact.rolling, "epsd2");
  EXPECT_FALSE(s.protocol.rest_detection);
  EXPECT_DOUBLE_EQ(s.container.inner_diameter, 0.12);
}

TEST(Scenario, StudyMaterialsAndPairsAreDefaults) {
  const Scenario s = parse_scenario("[sample]\nmaterial = \"sinter\"\n", "t.toml");
  EXPECT_EQ(s.find_material("sinter")->youngs_modulus, study::sinter().youngs_modulus);
  EXPECT_EQ(s.find_pair("sinter", "steel")->coefficients.restitution,
            study::find_pair("sinter", "steel")->coefficients.restitution);
  EXPECT_EQ(s.time_step, 0.0);  // auto
  EXPECT_NE(error_of("[materials.gravel]\ndensity = 2600.0\n")
                .find("materials.gravel.youngs_modulus' is required"),
            std::string::npos);
  EXPECT_NE(error_of("[pairs.pellet-sinter]\nmu_s = 0.5\n").find("pairs.pellet-sinter.restitution"),
            std::string::npos);
}

TEST(Scenario, BadInputNamesSourceKeyAndRange) {
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  std::string m = error_of("[sample]\ncolour = 1\n");
  EXPECT_TRUE(has(m, "test.toml") && has(m, "unknown key 'sample.colour'")) << m;
  m = error_of("[sample]\ncount = \"many\"\n");
  EXPECT_TRUE(has(m, "'sample.count' must be an integer")) << m;
  m = error_of("[protocol]\nlift_speed = -0.4\n");
  EXPECT_TRUE(has(m, "protocol.lift_speed") && has(m, "(0, 10]")) << m;
  m = error_of("", {"pairs.pellet-steel.restitution=1.5"});
  EXPECT_TRUE(has(m, "command line (--set pairs.pellet-steel.restitution=1.5)") && has(m, "(0, 1]"))
      << m;
  m = error_of("", {"contact.rolling=spring"});
  EXPECT_TRUE(has(m, "contact.rolling") && has(m, "epsd")) << m;
  m = error_of("[sample\n");
  EXPECT_TRUE(has(m, "test.toml:1") && has(m, "syntax")) << m;
  m = error_of("", {"sample.count"});
  EXPECT_TRUE(has(m, "key=value")) << m;
  m = error_of("[base]\nkind = \"sand\"\n");
  EXPECT_TRUE(has(m, "base.kind") && has(m, "steel, particles")) << m;
  m = error_of("[pairs.pellet-steel]\nmu_s = 0.3\n[pairs.steel-pellet]\nmu_s = 0.4\n");
  EXPECT_TRUE(has(m, "given twice")) << m;
  EXPECT_NE(error_of("", {"protocol.rest_detection=false"}).find("protocol.lift_distance"),
            std::string::npos);
}

TEST(Scenario, ContainerCylinderOrFunnel) {
  const Scenario f = parse_scenario(
      "[container]\nkind = \"funnel\"\ntop_diameter = 0.25\noutlet_diameter = 0.06\n"
      "cone_height = 0.15\nneck_height = 0.02\noutlet_gap = 0.001\n",
      "test.toml");
  EXPECT_TRUE(f.container.is_funnel());
  EXPECT_DOUBLE_EQ(f.container.lower_diameter(), 0.06);
  EXPECT_DOUBLE_EQ(f.container.widest_diameter(), 0.25);
  EXPECT_DOUBLE_EQ(f.container.total_height(), 0.17);
  EXPECT_DOUBLE_EQ(f.container.inner_radius_at(0.01), 0.03);                 // neck
  EXPECT_DOUBLE_EQ(f.container.inner_radius_at(0.02 + 0.075), 0.5 * 0.155);  // half-way up
  EXPECT_DOUBLE_EQ(f.container.inner_radius_at(1.0), 0.125);                 // above: the top
  const auto j = scenario_to_json(f);
  EXPECT_EQ(j["container"]["kind"], "funnel");
  EXPECT_DOUBLE_EQ(j["container"]["outlet_gap"].get<double>(), 0.001);
  EXPECT_FALSE(j["container"].contains("inner_diameter"));
  // Presets stay loadable with overrides of the new table.
  const Scenario c =
      load_scenario("P-Steel", {"container.inner_diameter=0.2", "container.height=0.15"});
  EXPECT_EQ(c.container.kind, "cylinder");
  EXPECT_DOUBLE_EQ(c.container.lower_diameter(), 0.2);
}

TEST(Scenario, ContainerErrorsNameTheKeyAndRange) {
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  const std::string funnel =
      "[container]\nkind = \"funnel\"\ntop_diameter = 0.25\noutlet_diameter = 0.06\n"
      "cone_height = 0.15\n";
  std::string m = error_of(funnel, {"container.outlet_diameter=0.02"});
  EXPECT_TRUE(has(m, "container.outlet_diameter") && has(m, "3 times the largest sample diameter"))
      << m;
  m = error_of(funnel, {"container.top_diameter=0.05"});
  EXPECT_TRUE(has(m, "container.top_diameter") &&
              has(m, "(0.06, 10] m (wider than container.outlet_diameter)"))
      << m;
  m = error_of(funnel, {"container.cone_height=0"});
  EXPECT_TRUE(has(m, "container.cone_height") && has(m, "(0, 10] m")) << m;
  m = error_of(funnel, {"container.outlet_gap=-0.01"});
  EXPECT_TRUE(has(m, "container.outlet_gap") && has(m, "[0, 10] m")) << m;
  m = error_of("[container]\nkind = \"bucket\"\n");
  EXPECT_TRUE(has(m, "container.kind") && has(m, "cylinder, funnel")) << m;
  m = error_of("[container]\ndepth = 1\n");
  EXPECT_TRUE(has(m, "unknown key 'container.depth'")) << m;
  // The old table name gets the new one in its message, from a file or from --set.
  m = error_of("[cylinder]\ninner_diameter = 0.1\n");
  EXPECT_TRUE(has(m, "'cylinder' is now 'container'")) << m;
  m = error_of("", {"cylinder.inner_diameter=0.1"});
  EXPECT_TRUE(has(m, "'cylinder' is now 'container'")) << m;
}

using repose::testing::expect_input_error;

bool mentions(const std::string& msg, const std::string& part) {
  return msg.find(part) != std::string::npos;
}

std::string preset_error(std::vector<std::string> overrides) {
  try {
    load_scenario("P-Steel", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The name becomes a folder under runs/: it must not leave it, nor be too long for one.
TEST(Scenario, NameMustBeASafeFolderName) {
  for (const std::string bad : {"../../escape/x", "a/b", "a\\b", ".hidden", "", "a;b", "a b"}) {
    const std::string m = error_of("", {"name=" + bad});
    EXPECT_TRUE(mentions(m, "command line (--set name=") && mentions(m, "'name'") &&
                mentions(m, "letters, digits"))
        << bad << ": " << m;
  }
  std::string m = error_of("", {"name=" + std::string(300, 'x')});
  EXPECT_TRUE(mentions(m, "'name'") && mentions(m, "1 to 100 characters")) << m;
  m = error_of("name = \"../up\"\n");
  EXPECT_TRUE(mentions(m, "test.toml") && mentions(m, "'name'")) << m;
  for (const std::string good : {"P-Steel", "S-S", "P-Steel-narrow-cylinder", "run_2.b+c"})
    EXPECT_EQ(parse_scenario("", "t.toml", {"name=" + good}).name, good);
  EXPECT_EQ(parse_scenario("", "t.toml", {"name=" + std::string(100, 'x')}).name.size(), 100u);
}

// A scenario file must be a regular file that sets something; a directory or an empty
// file is a mistake, not a request for the defaults.
TEST(Scenario, FileMustBeARegularFileWithKeys) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("repose-scenario-test-" + std::to_string(::getpid()));
  fs::create_directories(dir / "adir");
  expect_input_error([&] { load_scenario((dir / "adir").string()); },
                     {(dir / "adir").string(), "not a regular file"});
  for (const std::string text : {"", "\xEF\xBB\xBF", "  \n\t\n", "# only a comment\n\n"}) {
    const fs::path f = dir / "empty.toml";
    std::ofstream(f, std::ios::binary) << text;
    expect_input_error([&] { load_scenario(f.string()); }, {f.string(), "holds no keys"});
  }
  std::ofstream(dir / "one.toml") << "seed = 3\n";
  EXPECT_EQ(load_scenario((dir / "one.toml").string()).seed, 3u);
  fs::remove_all(dir);
}

// An error names where the offending value came from: the --set that gave it, or the file.
TEST(Scenario, ErrorsBlameTheSourceOfTheKey) {
  std::string m = preset_error({"protocl.lift_speed=0.4"});
  EXPECT_TRUE(mentions(m, "command line (--set protocl.lift_speed=0.4)") &&
              !mentions(m, "preset P-Steel"))
      << m;
  m = preset_error({"pairs.steel-pellet.mu_s=-1"});
  EXPECT_TRUE(mentions(m, "command line (--set pairs.steel-pellet.mu_s=-1)") &&
              mentions(m, "mu_s") && !mentions(m, "preset P-Steel"))
      << m;
  m = preset_error({"measure.band_high=nan"});
  EXPECT_TRUE(mentions(m, "command line (--set measure.band_high=nan)") &&
              mentions(m, "'measure.band_high'") && !mentions(m, "preset P-Steel"))
      << m;
  // A bad key of the file is blamed on the file even when a --set is given too.
  m = error_of("[sample]\ncount = -1\n", {"seed=2"});
  EXPECT_TRUE(mentions(m, "test.toml") && !mentions(m, "--set")) << m;
  // A cross-key check names both keys and both sources.
  m = error_of("[measure]\nband_low = 0.5\n", {"measure.band_high=0.4"});
  EXPECT_TRUE(mentions(m, "test.toml") && mentions(m, "--set measure.band_high=0.4") &&
              mentions(m, "'measure.band_low'") && mentions(m, "'measure.band_high'"))
      << m;
}

// A normal distribution wider than its truncation is refused (rejection would take ages).
TEST(Scenario, DiameterStdIsBoundedByTheTruncation) {
  std::string m = preset_error({"sample.distribution=normal", "sample.diameter_std=1e6"});
  EXPECT_TRUE(mentions(m, "'sample.diameter_std'") &&
              mentions(m, "--set sample.diameter_std=1e6") &&
              mentions(m, "10 x (diameter_max - diameter_min)"))
      << m;
  m = preset_error({"sample.distribution=normal", "sample.diameter_max=0.008"});
  EXPECT_TRUE(mentions(m, "'sample.diameter_max'")) << m;
  EXPECT_EQ(load_scenario("P-Steel", {"sample.distribution=normal", "sample.diameter_std=0.04"})
                .sample.diameter_std,
            0.04);
}

TEST(Scenario, MassImpliesACountWithinTheLimit) {
  const std::string m = preset_error({"sample.count=0", "sample.mass=1e12"});
  EXPECT_TRUE(mentions(m, "'sample.mass'") && mentions(m, "2000000") &&
              mentions(m, "--set sample.mass=1e12"))
      << m;
  EXPECT_EQ(load_scenario("P-Steel", {"sample.count=0", "sample.mass=4"}).sample.mass, 4.0);
}

TEST(Scenario, ContainerAndBaseSizesHaveLabRanges) {
  std::string m = preset_error({"container.inner_diameter=1e300"});
  EXPECT_TRUE(mentions(m, "'container.inner_diameter'") && mentions(m, "10] m")) << m;
  m = preset_error({"container.height=20"});
  EXPECT_TRUE(mentions(m, "'container.height'") && mentions(m, "10] m")) << m;
  m = preset_error({"base.kind=particles", "base.material=pellet", "base.diameter=1e-9"});
  EXPECT_TRUE(mentions(m, "'base.diameter'") && mentions(m, "2000000") &&
              mentions(m, "--set base.diameter=1e-9"))
      << m;
  m = preset_error({"base.kind=particles", "base.material=pellet", "base.radius=0.001"});
  EXPECT_TRUE(mentions(m, "'base.radius'") && mentions(m, "base.diameter") &&
              mentions(m, "--set base.radius=0.001"))
      << m;
  EXPECT_EQ(
      load_scenario("P-Steel", {"base.kind=particles", "base.material=pellet", "base.radius=0.12"})
          .base.radius,
      0.12);
}

// Checks the engine makes at run time are made here too, where the source is known.
TEST(Scenario, TimeStepAndStiffnessAreCheckedWithTheirSource) {
  std::string m = preset_error({"time_step=1e-3"});
  EXPECT_TRUE(mentions(m, "command line (--set time_step=1e-3)") && mentions(m, "'time_step'") &&
              mentions(m, "Rayleigh"))
      << m;
  m = preset_error({"materials.pellet.youngs_modulus=1e300"});
  EXPECT_TRUE(mentions(m, "'materials.pellet.youngs_modulus'") &&
              mentions(m, "--set materials.pellet.youngs_modulus=1e300") &&
              !mentions(m, "recommended 0 s"))
      << m;
  // A stiffer pellet shortens the Rayleigh time below the preset's step: both are named.
  m = preset_error({"materials.pellet.youngs_modulus=2.5e11"});
  EXPECT_TRUE(mentions(m, "'time_step'") && mentions(m, "preset P-Steel") &&
              mentions(m, "--set materials.pellet.youngs_modulus=2.5e11"))
      << m;
  EXPECT_EQ(load_scenario("P-Steel", {"time_step=auto", "materials.pellet.youngs_modulus=2.5e11"})
                .time_step,
            0.0);
}

// The JSON form read back is the same scenario to the last bit: every preset, and the keys
// the presets leave at their defaults (a funnel, a normal size spread, a glued base, an
// "auto" step, a material and a pair of one's own, a seed above 32 bits, a sum that is not
// the decimal it looks like).
TEST(Scenario, JsonFormReadsBackToTheSameScenario) {
  std::vector<Scenario> all;
  for (const Preset& p : presets()) all.push_back(load_scenario(p.name));
  all.push_back(parse_scenario(
      "name = \"odd\"\nseed = 9007199254740993\ntime_step = \"auto\"\n"
      "[materials.glass]\ndensity = 2500.0\nyoungs_modulus = 6.3e10\npoisson_ratio = 0.23\n"
      "[pairs.glass-steel]\nrestitution = 0.7\nmu_s = 0.3\nmu_r = 0.01\n"
      "[pairs.glass-glass]\nrestitution = 0.9\nmu_s = 0.4\nmu_r = 0.02\n"
      "[contact]\nrolling = \"edem_rvd\"\n"
      "[sample]\nmaterial = \"glass\"\ncount = 300\ndistribution = \"normal\"\n"
      "[container]\nkind = \"funnel\"\ntop_diameter = 0.25\noutlet_diameter = 0.06\n"
      "cone_height = 0.15\nneck_height = 0.02\noutlet_gap = 0.001\n"
      "[base]\nkind = \"particles\"\nmaterial = \"glass\"\n",
      "odd.toml"));
  Scenario sum = load_scenario("P-Steel");
  sum.protocol.lift_speed = 0.1 + 0.2;  // 0.30000000000000004
  all.push_back(sum);
  for (const Scenario& s : all) {
    const nlohmann::json j = scenario_to_json(s);
    // Through text, as sweep.json keeps it.
    const Scenario back = scenario_from_json(nlohmann::json::parse(j.dump(2)), "sweep.json");
    EXPECT_EQ(scenario_to_json(back), j) << s.name;
    EXPECT_EQ(back.seed, s.seed);
    EXPECT_EQ(back.protocol.lift_speed, s.protocol.lift_speed);  // bit for bit
    EXPECT_EQ(back.contact.rolling, s.contact.rolling);
    EXPECT_EQ(back.materials.size(), s.materials.size());
  }
  EXPECT_EQ(all[all.size() - 2].seed, 9007199254740993u);  // not a double's 2^53 + 1
}

TEST(Scenario, JsonFormIsCheckedAsAFileIs) {
  nlohmann::json j = scenario_to_json(load_scenario("P-Steel"));
  j["contact"]["spin"] = 1;
  repose::testing::expect_input_error([&] { scenario_from_json(j, "old/sweep.json"); },
                                      {"old/sweep.json", "unknown key 'contact.spin'"});
  j = scenario_to_json(load_scenario("P-Steel"));
  j["pairs"]["pellet-steel"]["mu_s"] = -0.1;
  repose::testing::expect_input_error([&] { scenario_from_json(j, "old/sweep.json"); },
                                      {"old/sweep.json", "pairs.pellet-steel.mu_s"});
  j["pairs"]["pellet-steel"]["mu_s"] = nullptr;  // what a NaN is written as
  repose::testing::expect_input_error([&] { scenario_from_json(j, "old/sweep.json"); },
                                      {"old/sweep.json", "pairs.pellet-steel.mu_s", "null"});
  repose::testing::expect_input_error(
      [&] { scenario_from_json(nlohmann::json::array(), "x.json"); }, {"x.json", "not a scenario"});
}

}  // namespace
}  // namespace repose
