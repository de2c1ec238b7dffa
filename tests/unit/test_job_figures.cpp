// The one reader of a job's result.json: every figure from its field, a bell averaged over
// the views that have it, no result as not finished, a file that is not JSON refused by name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "study/job_figures.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {
namespace fs = std::filesystem;

TEST(JobFigures, EveryFigureComesFromItsField) {
  const fs::path dir =
      fs::temp_directory_path() / ("repose_job_figures_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_FALSE(read_job_figures(dir.string()).finished);
  EXPECT_TRUE(std::isnan(read_job_figures(dir.string()).angle));
  std::ofstream(dir / "result.json") << R"({
    "angle": {"mean": 21.5, "std": 0.75, "directions": {"+x": 21, "-x": 22, "+y": null, "-y": 23}},
    "image": {"angle": {"mean": 20.25},
              "gaussian": {"+x": {"a": 50, "c": 90}, "-x": {"a": 54, "c": null}, "+y": {"c": 88}}},
    "pile": {"height": 0.06, "base_radius": 0.19},
    "wall_seconds": 11.5,
    "warnings": ["one", 2, "three"]})";
  const JobFigures f = read_job_figures(dir.string());
  EXPECT_TRUE(f.finished);
  EXPECT_EQ(f.angle, 21.5);
  EXPECT_EQ(f.angle_std, 0.75);
  EXPECT_EQ(f.directions[0], 21);
  EXPECT_EQ(f.directions[1], 22);
  EXPECT_TRUE(std::isnan(f.directions[2]));
  EXPECT_EQ(f.directions[3], 23);
  EXPECT_EQ(f.image_angle, 20.25);
  EXPECT_EQ(f.bell_a, 52);  // the two views with an a
  EXPECT_EQ(f.bell_c, 89);  // the two views with a c
  EXPECT_EQ(f.height, 0.06);
  EXPECT_EQ(f.base_radius, 0.19);
  EXPECT_EQ(f.wall_seconds, 11.5);
  EXPECT_EQ(f.warnings, (std::vector<std::string>{"one", "three"}));
  std::ofstream(dir / "result.json") << "{ not json";
  testing::expect_input_error([&] { read_job_figures(dir.string()); }, {"result.json"});
  fs::remove_all(dir);
}

}  // namespace
}  // namespace repose
