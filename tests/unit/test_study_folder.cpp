// A resumable study's folder: the definition file is written once, the same definition
// resumes, a different one is refused naming the field (within a table, the key) and both
// values, and a release removes only what the claim made.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dem/errors.hpp"
#include "io/json_file.hpp"
#include "study/study_folder.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {
namespace fs = std::filesystem;
using testing::expect_input_error;

class StudyFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("repose_study_folder_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
  const nlohmann::json definition_ = {{"seeds", 2}, {"speeds", {0.3, 0.6}}};
};

TEST_F(StudyFolder, ANewFolderGetsTheDefinitionAndTheSameOneResumes) {
  const std::string dir = (root_ / "new" / "study").string();
  const StudyFolderClaim first = claim_study_folder(dir, "sweep.json", definition_, "study");
  EXPECT_TRUE(first.wrote_definition);
  ASSERT_EQ(first.created.size(), 2u);  // the folder and its missing parent, innermost first
  EXPECT_EQ(first.created[0], fs::path(dir));
  EXPECT_EQ(read_json(dir + "/sweep.json"), definition_);
  // Runs landed meanwhile; the same definition claims the folder again, writing nothing.
  fs::create_directories(dir + "/cases/c0000/1");
  const StudyFolderClaim again = claim_study_folder(dir, "sweep.json", definition_, "study");
  EXPECT_FALSE(again.wrote_definition);
  EXPECT_TRUE(again.created.empty());
}

TEST_F(StudyFolder, AFieldThatMayGrowIsTakenLargerAndRefusedSmaller) {
  const std::string dir = (root_ / "grow").string();
  claim_study_folder(dir, "calibrate.json", definition_, "calibration", "--out", {"seeds"});
  nlohmann::json more = definition_;
  more["seeds"] = 5;
  const StudyFolderClaim grown =
      claim_study_folder(dir, "calibrate.json", more, "calibration", "--out", {"seeds"});
  EXPECT_EQ(grown.grown, std::vector<std::string>{"seeds"});
  EXPECT_FALSE(grown.wrote_definition);
  // The folder now holds the larger one, and what it was before in grown_from.
  nlohmann::json held = read_json(dir + "/calibrate.json");
  EXPECT_EQ(held["grown_from"], nlohmann::json::parse(R"([{"seeds": 2}])"));
  EXPECT_EQ(grown.grown_from, held["grown_from"]);
  held.erase("grown_from");
  EXPECT_EQ(held, more);
  // The same again: nothing grew, and the earlier values are still told.
  const StudyFolderClaim again =
      claim_study_folder(dir, "calibrate.json", more, "calibration", "--out", {"seeds"});
  EXPECT_TRUE(again.grown.empty());
  EXPECT_EQ(again.grown_from, nlohmann::json::parse(R"([{"seeds": 2}])"));
  // Grown twice: both earlier values, oldest first.
  nlohmann::json most = more;
  most["seeds"] = 7;
  EXPECT_EQ(
      claim_study_folder(dir, "calibrate.json", most, "calibration", "--out", {"seeds"}).grown_from,
      nlohmann::json::parse(R"([{"seeds": 2}, {"seeds": 5}])"));
  more = most;
  // Smaller, or grown together with another difference, or not named as growing: refused.
  nlohmann::json fewer = definition_;
  expect_input_error(
      [&] { claim_study_folder(dir, "calibrate.json", fewer, "calibration", "--out", {"seeds"}); },
      {"differs in 'seeds'"});
  nlohmann::json both = more;
  both["seeds"] = 9;
  both["speeds"] = {0.3, 0.5};
  expect_input_error(
      [&] { claim_study_folder(dir, "calibrate.json", both, "calibration", "--out", {"seeds"}); },
      {"differs in"});
  both = more;
  both["seeds"] = 9;
  expect_input_error([&] { claim_study_folder(dir, "calibrate.json", both, "calibration"); },
                     {"differs in 'seeds'"});
  held = read_json(dir + "/calibrate.json");  // left as it was
  held.erase("grown_from");
  EXPECT_EQ(held, more);
}

TEST_F(StudyFolder, ADifferentDefinitionIsRefusedNamingTheField) {
  const std::string dir = (root_ / "s").string();
  claim_study_folder(dir, "sweep.json", definition_, "speed study");
  nlohmann::json other = definition_;
  other["speeds"] = {0.3, 0.5};
  expect_input_error([&] { claim_study_folder(dir, "sweep.json", other, "speed study"); },
                     {"--out " + dir, "holds a different speed study",
                      "sweep.json differs in 'speeds'", "same command as before to resume"});
  other = definition_;
  other["first_seed"] = 7;  // a field the folder's file lacks
  expect_input_error([&] { claim_study_folder(dir, "sweep.json", other, "sweep", "--dir"); },
                     {"--dir " + dir, "differs in 'first_seed'"});
  EXPECT_EQ(read_json(dir + "/sweep.json"), definition_);  // left as it was
}

TEST_F(StudyFolder, ADifferenceWithinATableNamesTheKeyAndBothValues) {
  const nlohmann::json scenario = {{"contact", {{"rolling", "epsd"}}},
                                   {"pairs", {{"pellet-steel", {{"mu_s", 0.36}}}}}};
  const nlohmann::json held = {{"replicates", 3}, {"resolved_scenario", scenario}};
  const std::string dir = (root_ / "s").string();
  claim_study_folder(dir, "sweep.json", held, "sweep");
  nlohmann::json now = held;
  now["resolved_scenario"]["contact"]["rolling"] = "edem_rvd";
  now["resolved_scenario"]["pairs"]["pellet-steel"]["mu_s"] = 0.4;  // a later key: not named
  expect_input_error([&] { claim_study_folder(dir, "sweep.json", now, "sweep"); },
                     {"differs in 'resolved_scenario' at key 'contact.rolling': \"epsd\" there, "
                      "\"edem_rvd\" now)"});
  now = held;
  now["replicates"] = 4;
  expect_input_error([&] { claim_study_folder(dir, "sweep.json", now, "sweep"); },
                     {"differs in 'replicates': 3 there, 4 now)"});
  now = held;
  now["resolved_scenario"].erase("pairs");
  expect_input_error([&] { claim_study_folder(dir, "sweep.json", now, "sweep"); },
                     {"at key 'pairs': {\"pellet-steel\":{\"mu_s\":0.36}} there, absent now"});

  // Within lists: an element that is a table is entered, a list of numbers is quoted whole.
  const JsonDifference d = first_json_difference(nlohmann::json::array({scenario}),
                                                 nlohmann::json::array({now["resolved_scenario"]}));
  EXPECT_TRUE(d.differ);
  EXPECT_EQ(d.key, "[0].pairs");
  const JsonDifference speeds = first_json_difference({0.3, 0.6}, {0.3, 0.5});
  EXPECT_EQ(speeds.key, "");
  EXPECT_EQ(speeds.first, "[0.3,0.6]");
  EXPECT_EQ(speeds.second, "[0.3,0.5]");
  EXPECT_FALSE(first_json_difference(scenario, scenario).differ);
}

TEST_F(StudyFolder, AFolderOfOtherFilesIsRefused) {
  const fs::path dir = root_ / "mine";
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine\n";
  expect_input_error([&] { claim_study_folder(dir.string(), "sweep.json", definition_, "study"); },
                     {"exists, is not empty and holds no sweep.json"});
  EXPECT_FALSE(fs::exists(dir / "sweep.json"));
}

TEST_F(StudyFolder, ReleaseRemovesOnlyWhatTheClaimMade) {
  const fs::path made = root_ / "a" / "b";
  release_study_folder(claim_study_folder(made.string(), "sweep.json", definition_, "study"));
  EXPECT_FALSE(fs::exists(root_ / "a"));
  EXPECT_TRUE(fs::exists(root_));
  // An empty folder of the user's stays; so does a folder something else wrote into.
  const fs::path theirs = root_ / "theirs";
  fs::create_directories(theirs);
  release_study_folder(claim_study_folder(theirs.string(), "sweep.json", definition_, "study"));
  EXPECT_TRUE(fs::is_directory(theirs));
  EXPECT_TRUE(fs::is_empty(theirs));
  const fs::path filled = root_ / "filled";
  const StudyFolderClaim c = claim_study_folder(filled.string(), "sweep.json", definition_, "x");
  std::ofstream(filled / "speed.csv") << "speed\n";
  release_study_folder(c);
  EXPECT_TRUE(fs::exists(filled / "speed.csv"));
  EXPECT_FALSE(fs::exists(filled / "sweep.json"));
  // A claim that found the definition already there releases nothing.
  const fs::path kept = root_ / "kept";
  claim_study_folder(kept.string(), "sweep.json", definition_, "x");
  release_study_folder(claim_study_folder(kept.string(), "sweep.json", definition_, "x"));
  EXPECT_TRUE(fs::exists(kept / "sweep.json"));
}

}  // namespace
}  // namespace repose
