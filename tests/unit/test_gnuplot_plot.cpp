// The gnuplot wrapper renders PNG and SVG from a kept script and reports a broken script.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/gnuplot_plot.hpp"

namespace fs = std::filesystem;
using repose::render_gnuplot;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("repose-plot-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
}  // namespace

TEST(GnuplotPlot, RendersPngAndSvgAndKeepsTheScript) {
  const fs::path dir = fresh_dir("ok");
  std::ofstream(dir / "line.csv") << "x,y\n0,0\n1,2\n2,1\n";
  const auto outcome = render_gnuplot(
      dir, "line", "set datafile separator ','\nplot 'line.csv' skip 1 using 1:2 with lines\n");
  EXPECT_TRUE(outcome.rendered) << outcome.message;
  EXPECT_GT(fs::file_size(dir / "line.png"), 1000u);
  EXPECT_GT(fs::file_size(dir / "line.svg"), 1000u);
  EXPECT_TRUE(fs::exists(dir / "line.gp"));
  EXPECT_FALSE(fs::exists(dir / "line.png.log"));
  fs::remove_all(dir);
}

TEST(GnuplotPlot, ABrokenScriptIsReportedNotThrown) {
  const fs::path dir = fresh_dir("bad");
  const auto outcome = render_gnuplot(dir, "bad", "plot 'no-such-file.csv' using 1:2\n");
  EXPECT_FALSE(outcome.rendered);
  EXPECT_NE(outcome.message.find("bad.gp"), std::string::npos) << outcome.message;
  EXPECT_TRUE(fs::exists(dir / "bad.gp"));
  fs::remove_all(dir);
}
