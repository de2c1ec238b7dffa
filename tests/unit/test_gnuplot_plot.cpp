// The gnuplot wrapper renders PNG and SVG from a kept script, reports a broken script without
// leaving empty pictures, and quotes user strings so that they cannot run commands.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/gnuplot_plot.hpp"

namespace fs = std::filesystem;
using repose::gnuplot_quote;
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

TEST(GnuplotPlot, AFailedPlotLeavesNoPictureAndNamesTheFinalFolder) {
  const fs::path dir = fresh_dir("failed");
  const auto outcome =
      render_gnuplot(dir, "bad", "plot 'no-such-file.csv' using 1:2\n", "results/study");
  EXPECT_FALSE(outcome.rendered);
  // Not even an empty one: gnuplot opens its output before it fails.
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  EXPECT_FALSE(fs::exists(dir / "bad.svg"));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  EXPECT_NE(outcome.message.find("results/study/bad.gp"), std::string::npos) << outcome.message;
  EXPECT_NE(outcome.message.find("results/study/bad.png.log"), std::string::npos)
      << outcome.message;
  EXPECT_EQ(outcome.message.find(dir.string()), std::string::npos) << outcome.message;
  EXPECT_TRUE(fs::exists(dir / "bad.png.log"));
  fs::remove_all(dir);
}

TEST(GnuplotQuote, DoublesQuotesAndBlanksControlCharacters) {
  EXPECT_EQ(gnuplot_quote("P-Steel"), "'P-Steel'");
  EXPECT_EQ(gnuplot_quote("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_quote(""), "''");
  EXPECT_EQ(gnuplot_quote("a\nb\rc\td\x7f"), "'a b c d '");
  EXPECT_EQ(gnuplot_quote("`cmd` @macro \\ \"x\""), "'`cmd` @macro \\ \"x\"'");
}

// A title that tries to close the string and call system(), with a newline, a backquote and
// a macro as well: gnuplot must print it, not run it.
TEST(GnuplotQuote, AQuotedTitleCannotRunACommand) {
  const fs::path dir = fresh_dir("inject");
  const fs::path marker = dir / "INJECTED";
  const std::string touch = "system('touch " + marker.string() + "')";
  const std::string title = "x' noenhanced; " + touch + "; set title 'y\n" + touch + "\n`touch " +
                            marker.string() + "` @touch";
  std::ofstream(dir / "line.csv") << "x,y\n0,0\n1,2\n";
  const auto outcome =
      render_gnuplot(dir, "t",
                     "touch = \"" + touch + "\"\nset datafile separator ','\nset title " +
                         gnuplot_quote(title) + " noenhanced\nplot 'line.csv' skip 1 using 1:2\n");
  EXPECT_TRUE(outcome.rendered) << outcome.message;
  EXPECT_FALSE(fs::exists(marker));
  fs::remove_all(dir);
}
