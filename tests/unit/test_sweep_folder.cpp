// A sweep folder read back under a scenario that has changed since the sweep ran: the folder
// gives the scenario it ran (sweep.json's resolved scenario), whatever its file or preset
// says now and wherever the command runs from; an older sweep.json without one is read by
// the scenario's name with a warning; a resumed sweep whose scenario now resolves otherwise
// is refused naming the key. No run: the folders hold only their sweep.json.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/json_file.hpp"
#include "io/scenario_toml.hpp"
#include "pile/presets.hpp"
#include "study/study_folder.hpp"
#include "study/sweep_definition.hpp"
#include "study/sweep_folder.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {
namespace fs = std::filesystem;
using testing::expect_input_error;

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A temporary folder as the current directory, with mine.toml (P-Steel's text) in it.
class SweepFolderScenario : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("repose-sweep-folder-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "elsewhere");
    before_ = fs::current_path();
    fs::current_path(root_);
    write_text("mine.toml", *find_preset("P-Steel"));
  }
  void TearDown() override {
    fs::current_path(before_);
    fs::remove_all(root_);
  }
  // The sweep as `repose sweep mine.toml --mu-s 0.2:0.4:0.2 --mu-r 0.1:0.3:0.2 --set ...`
  // defines it in DIR (relative to the current directory).
  nlohmann::json claim_sweep(const std::string& dir) {
    const Scenario base = load_scenario("mine.toml", set_);
    const nlohmann::json d = sweep_definition_json("mine.toml", set_, base, axes(), 2);
    claim_study_folder(dir, "sweep.json", d, "sweep");
    return d;
  }
  static std::vector<SweepAxis> axes() {
    return {parse_sweep_axis("pairs.pellet-steel.mu_s=0.2:0.4:0.2"),
            parse_sweep_axis("pairs.pellet-steel.mu_r=0.1:0.3:0.2")};
  }
  // mine.toml after the sweep: another rolling model and pellet-pellet friction.
  void change_the_file() {
    std::string text =
        replaced(*find_preset("P-Steel"), "rolling = \"edem_rvd\"", "rolling = \"cdt\"");
    text = replaced(text, "mu_s = 0.65", "mu_s = 0.5");
    write_text(root_ / "mine.toml", text);
  }
  fs::path root_, before_;
  const std::vector<std::string> set_{"sample.count=150", "output.vtk=false"};
};

TEST_F(SweepFolderScenario, TheFolderGivesTheScenarioItRanNotWhatItsFileSaysNow) {
  const Scenario ran = load_scenario("mine.toml", set_);
  claim_sweep("sweep");
  change_the_file();
  ASSERT_EQ(load_scenario("mine.toml").contact.rolling, "cdt");  // the file did change

  fs::current_path(root_ / "elsewhere");  // mine.toml is not here: the name would not resolve
  const SweepFolder f = load_sweep_folder((root_ / "sweep").string(), "--from");
  EXPECT_EQ(scenario_to_json(f.base), scenario_to_json(ran));
  EXPECT_EQ(f.base.contact.rolling, "edem_rvd");
  EXPECT_EQ(f.base.find_pair("pellet", "pellet")->coefficients.mu_s, 0.65);
  EXPECT_EQ(f.base.sample.count, 150);  // the --set options are in it
  EXPECT_TRUE(f.warning.empty()) << f.warning;
  // The cases (what a calibration fits and verifies with) are the sweep's scenario too.
  ASSERT_EQ(f.cases.size(), 4u);
  for (const SweepCase& c : f.cases) {
    EXPECT_EQ(c.scenario.contact.rolling, "edem_rvd");
    EXPECT_EQ(c.scenario.find_pair("pellet", "pellet")->coefficients.mu_s, 0.65);
  }
  EXPECT_EQ(f.cases[3].scenario.find_pair("pellet", "steel")->coefficients.mu_s, 0.4);
  EXPECT_EQ(f.cases[3].scenario.find_pair("pellet", "steel")->coefficients.mu_r, 0.3);
  EXPECT_EQ(f.jobs.size(), 8u);
}

TEST_F(SweepFolderScenario, AnOlderSweepJsonIsReadByItsNameWithAWarning) {
  nlohmann::json d = claim_sweep("old");
  d.erase("resolved_scenario");  // as sweep.json was before it recorded the scenario
  write_text("old/sweep.json", d.dump(2));
  change_the_file();
  const SweepFolder f = load_sweep_folder("old", "--collect");
  EXPECT_EQ(f.base.contact.rolling, "cdt");  // the scenario as it resolves now
  EXPECT_EQ(f.base.sample.count, 150);
  for (const std::string& part :
       {std::string("old/sweep.json"), std::string("predates the record of the resolved scenario"),
        std::string("'mine.toml'"), std::string("as it resolves now")})
    EXPECT_NE(f.warning.find(part), std::string::npos) << f.warning;
  EXPECT_EQ(f.cases.size(), 4u);
}

TEST_F(SweepFolderScenario, AnOlderSweepJsonWhoseRelativePathDoesNotResolveNamesAll) {
  nlohmann::json d = claim_sweep("old");
  d.erase("resolved_scenario");
  write_text("old/sweep.json", d.dump(2));
  fs::current_path(root_ / "elsewhere");
  const std::string dir = (root_ / "old").string();
  expect_input_error(
      [&] { load_sweep_folder(dir, "--from"); },
      {"--from " + dir, "holds no resolved scenario", "'mine.toml'",
       "relative path, resolved against the current directory " + (root_ / "elsewhere").string(),
       "run the command from the directory the sweep was run from"});
}

TEST_F(SweepFolderScenario, AResumeAfterTheScenarioChangedIsRefusedNamingTheKey) {
  const nlohmann::json first = claim_sweep("sweep");
  EXPECT_EQ(claim_sweep("sweep"), first);  // unchanged: the same sweep resumes
  change_the_file();
  expect_input_error([&] { claim_sweep("sweep"); },
                     {"--out sweep: holds a different sweep",
                      "sweep.json differs in 'resolved_scenario' at key 'contact.rolling': "
                      "\"edem_rvd\" there, \"cdt\" now",
                      "give another folder"});
  EXPECT_EQ(read_json("sweep/sweep.json"), first);  // left as it was
  // Only the friction changed: that key is named.
  write_text("mine.toml", replaced(*find_preset("P-Steel"), "mu_s = 0.65", "mu_s = 0.5"));
  expect_input_error(
      [&] { claim_sweep("sweep"); },
      {"'resolved_scenario' at key 'pairs.pellet-pellet.mu_s': 0.65 there, 0.5 now"});
}

TEST_F(SweepFolderScenario, AResolvedScenarioThisVersionCannotReadNamesTheFolder) {
  nlohmann::json d = claim_sweep("new");
  d["resolved_scenario"]["contact"]["spin"] = "fast";
  write_text("new/sweep.json", d.dump(2));
  expect_input_error([&] { load_sweep_folder("new", "--from"); },
                     {"--from new", "new/sweep.json resolved_scenario",
                      "unknown key 'contact.spin'", "another version of repose"});
}

}  // namespace
}  // namespace repose
