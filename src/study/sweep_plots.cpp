// Sweep pictures (see sweep_plots.hpp).
#include "study/sweep_plots.hpp"

#include <cmath>
#include <filesystem>

#include "io/atomic_file.hpp"
#include "io/number_text.hpp"

namespace repose {
namespace {

void put(std::string& out, double v) {
  if (std::isfinite(v))
    append_number(out, v);
  else
    out += "NaN";
}

// One row "x mean low high" per case of a curve.
void curve_row(std::string& out, double x, const AngleStatistic& a) {
  put(out, x);
  out += ' ';
  put(out, a.mean);
  out += ' ';
  put(out, std::isfinite(a.ci95_low) ? a.ci95_low : a.mean);
  out += ' ';
  put(out, std::isfinite(a.ci95_high) ? a.ci95_high : a.mean);
  out += '\n';
}

}  // namespace

std::vector<PlotOutcome> write_sweep_plots(const std::string& dir, const std::string& title,
                                           const std::vector<SweepAxis>& axes,
                                           const std::vector<SweepCase>& cases,
                                           const std::vector<AngleStatistic>& statistics,
                                           const std::string& shown_dir) {
  namespace fs = std::filesystem;
  const fs::path shown = shown_dir.empty() ? fs::path(dir) : fs::path(shown_dir);
  std::vector<PlotOutcome> outcomes;
  const std::string head = "set title " + gnuplot_quote(title) +
                           " noenhanced\nset ylabel 'angle of repose (deg)'\nset grid\n"
                           "set key outside right noenhanced\n";
  if (axes.size() == 1) {
    std::string data;
    for (std::size_t c = 0; c < cases.size(); ++c)
      curve_row(data, cases[c].values[0].second, statistics[c]);
    write_file_atomically((fs::path(dir) / "sweep-curves.dat").string(), data);
    outcomes.push_back(
        render_gnuplot(dir, "sweep",
                       head + "set xlabel " + gnuplot_quote(axes[0].key) + " noenhanced\n" +
                           "plot 'sweep-curves.dat' using 1:2:3:4 with yerrorlines lw 2 pt 7 "
                           "title 'mean, 95 % interval'\n",
                       shown));
    return outcomes;
  }
  if (axes.size() != 2) return outcomes;  // more keys: the tables only
  // Figure 6: one curve per value of the first key, blocks separated by two blank lines.
  const std::vector<double> first = axes[0].values(), second = axes[1].values();
  std::string curves, plot = "plot ";
  for (std::size_t i = 0; i < first.size(); ++i) {
    for (std::size_t j = 0; j < second.size(); ++j) {
      const std::size_t c = i * second.size() + j;
      curve_row(curves, second[j], statistics[c]);
    }
    curves += "\n\n";
    std::string value;
    append_number(value, first[i]);
    plot += std::string(i ? ", \\\n     " : "") + "'sweep-curves.dat' index " + std::to_string(i) +
            " using 1:2:3:4 with yerrorlines lw 2 pt 7 title " +
            gnuplot_quote(axes[0].key + " = " + value);
  }
  write_file_atomically((fs::path(dir) / "sweep-curves.dat").string(), curves);
  outcomes.push_back(render_gnuplot(
      dir, "sweep-curves",
      head + "set xlabel " + gnuplot_quote(axes[1].key) + " noenhanced\n" + plot + "\n", shown));
  // Figure 7: the mean over both keys as a map, each cell labelled with its value.
  std::string map;
  for (std::size_t i = 0; i < first.size(); ++i) {
    for (std::size_t j = 0; j < second.size(); ++j) {
      put(map, first[i]);
      map += ' ';
      put(map, second[j]);
      map += ' ';
      put(map, statistics[i * second.size() + j].mean);
      map += '\n';
    }
    map += '\n';
  }
  write_file_atomically((fs::path(dir) / "sweep-map.dat").string(), map);
  outcomes.push_back(render_gnuplot(
      dir, "sweep-map",
      "set title " + gnuplot_quote(title) + " noenhanced\nset xlabel " +
          gnuplot_quote(axes[0].key) + " noenhanced\nset ylabel " + gnuplot_quote(axes[1].key) +
          " noenhanced\nset cblabel 'angle of repose (deg)'\n"
          "set palette rgbformulae 33,13,10\nset autoscale xfix\nset autoscale yfix\n"
          "plot 'sweep-map.dat' using 1:2:3 with image notitle, \\\n"
          "     'sweep-map.dat' using 1:2:(sprintf('%.1f', $3)) with labels notitle\n",
      shown));
  return outcomes;
}

}  // namespace repose
