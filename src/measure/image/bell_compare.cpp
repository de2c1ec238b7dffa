// Bell comparison (see bell_compare.hpp).
#include "measure/image/bell_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dem/errors.hpp"
#include "io/gnuplot_plot.hpp"
#include "io/number_text.hpp"

namespace repose {
namespace {

constexpr double kRad = M_PI / 180.0;

double bell(double a, double c, double d, double x) {
  return a * std::exp(-x * x / (2 * c * c)) + d;
}

double number(const nlohmann::json& j, const std::string& what, const std::string& file) {
  if (!j.is_number()) throw InputError(file + ": " + what + " is missing or not a number");
  return j.get<double>();
}

const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::string& path,
                            const std::string& file) {
  if (!j.is_object() || !j.contains(key)) throw InputError(file + ": has no field " + path);
  return j.at(key);
}

// A bell and angles a lab pile can have: a read file with c = 1e300 or an angle of -400
// degrees once gave "RMS difference -nan mm, 100 % inside the band" with exit 0.
void check_bell(const BellCurve& b) {
  auto in = [&](const char* what, double v, double lo, double hi, bool open_low, const char* unit) {
    if (std::isfinite(v) && (open_low ? v > lo : v >= lo) && v <= hi) return;
    std::string m = b.source + ": " + what + " = ";
    append_number(m, v);
    m += std::string(" ") + unit + " is outside the allowed range " + (open_low ? "(" : "[");
    append_number(m, lo);
    m += ", ";
    append_number(m, hi);
    throw InputError(m + "]");
  };
  constexpr double kMaxMm = 10000.0;  // 10 m: far beyond any lab pile
  in("the bell's height a (needs a > 0)", b.a, 0.0, kMaxMm, true, "mm");
  in("the bell's width c (needs c > 0)", b.c, 0.0, kMaxMm, true, "mm");
  in("the bell's offset d", b.d, -kMaxMm, kMaxMm, false, "mm");
  in("the angle", b.angle_deg, 0.0, 90.0, false, "deg");
  in("the bell's inflection angle", b.gaussian_angle_deg, 0.0, 90.0, false, "deg");
}

}  // namespace

BellComparison compare_bells(const BellCurve& sim, const BellCurve& lab, int points) {
  check_bell(sim);
  check_bell(lab);
  BellComparison r;
  r.angle_difference = sim.angle_deg - lab.angle_deg;
  r.gaussian_angle_difference = sim.gaussian_angle_deg - lab.gaussian_angle_deg;
  // The band is defined on the lab bell's own inflection angle, so it is a statement about
  // the contour: a bell of the lab's height, one degree steeper or flatter.
  const double theta = std::atan(lab.a / (lab.c * std::sqrt(std::exp(1.0))));
  r.band_c_steep = lab.a / (std::tan(theta + kRad) * std::sqrt(std::exp(1.0)));
  r.band_c_flat = lab.a / (std::tan(std::max(theta - kRad, 1e-3)) * std::sqrt(std::exp(1.0)));
  const double span = 3.5 * std::max({sim.c, lab.c, r.band_c_flat});
  double ss = 0;
  int inside = 0;
  for (int k = 0; k < points; ++k) {
    const double x = -span + 2 * span * k / (points - 1);
    const double hs = bell(sim.a, sim.c, sim.d, x), hl = bell(lab.a, lab.c, lab.d, x);
    const double lo = bell(lab.a, r.band_c_steep, lab.d, x);
    const double hi = bell(lab.a, r.band_c_flat, lab.d, x);
    r.x.push_back(x);
    r.sim.push_back(hs);
    r.lab.push_back(hl);
    r.band_low.push_back(lo);
    r.band_high.push_back(hi);
    ss += (hs - hl) * (hs - hl);
    r.max_difference = std::max(r.max_difference, std::abs(hs - hl));
    inside += hs >= lo - 1e-9 && hs <= hi + 1e-9;
  }
  r.rms_difference = std::sqrt(ss / points);
  r.inside_band_fraction = static_cast<double>(inside) / points;
  return r;
}

BellCurve bell_from_result_json(const nlohmann::json& j, const std::string& file) {
  const nlohmann::json& image = field(j, "image", "image", file);
  const nlohmann::json& g = field(image, "gaussian", "image.gaussian", file);
  BellCurve b;
  b.source = file;
  int n = 0;
  for (const auto& [dir, p] : g.items()) {
    b.a += number(p.value("a", nlohmann::json()), "image.gaussian." + dir + ".a", file);
    b.c += number(p.value("c", nlohmann::json()), "image.gaussian." + dir + ".c", file);
    if (p.contains("d") && p["d"].is_number()) b.d += p["d"].get<double>();
    ++n;
  }
  if (n == 0) throw InputError(file + ": image.gaussian has no directions");
  b.a /= n;
  b.c /= n;
  b.d /= n;
  const nlohmann::json& angle = field(image, "angle", "image.angle", file);
  b.angle_deg = number(angle.value("mean", nlohmann::json()), "image.angle.mean", file);
  b.gaussian_angle_deg =
      number(field(angle, "gaussian", "image.angle.gaussian", file).value("mean", nlohmann::json()),
             "image.angle.gaussian.mean", file);
  return b;
}

BellCurve bell_from_photo_json(const nlohmann::json& j, const std::string& file) {
  const nlohmann::json& g = field(j, "gaussian", "gaussian", file);
  const nlohmann::json& angle = field(j, "angle", "angle", file);
  BellCurve b;
  b.source = file;
  b.a = number(g.value("a", nlohmann::json()), "gaussian.a", file);
  b.c = number(g.value("c", nlohmann::json()), "gaussian.c", file);
  b.d = g.contains("d") && g["d"].is_number() ? g["d"].get<double>() : 0.0;
  b.angle_deg = number(angle.value("mean", nlohmann::json()), "angle.mean", file);
  b.gaussian_angle_deg =
      number(field(angle, "gaussian", "angle.gaussian", file).value("mean", nlohmann::json()),
             "angle.gaussian.mean", file);
  return b;
}

nlohmann::json comparison_to_json(const BellComparison& c, const BellCurve& sim,
                                  const BellCurve& lab) {
  auto curve = [](const BellCurve& b) {
    return nlohmann::json{{"source", b.source},
                          {"a", b.a},
                          {"c", b.c},
                          {"d", b.d},
                          {"angle", b.angle_deg},
                          {"gaussian_angle", b.gaussian_angle_deg}};
  };
  return {{"simulation", curve(sim)},
          {"lab", curve(lab)},
          {"rms_difference_mm", c.rms_difference},
          {"max_difference_mm", c.max_difference},
          {"angle_difference", c.angle_difference},
          {"gaussian_angle_difference", c.gaussian_angle_difference},
          {"band",
           {{"definition",
             "bells of the lab's height a whose inflection-slope angle is the lab bell's +- 1 "
             "deg: c = a / (tan(theta -+ 1 deg) sqrt(e))"},
            {"c_steep", c.band_c_steep},
            {"c_flat", c.band_c_flat},
            {"simulation_inside_fraction", c.inside_band_fraction}}},
          {"frame", "each bell centred on its own b, heights from its own base, mm"},
          {"length_unit", "mm"}};
}

std::string comparison_csv(const BellComparison& c) {
  std::string out = "x_mm,sim_mm,lab_mm,band_low_mm,band_high_mm\n";
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    bool first = true;
    for (double v : {c.x[k], c.sim[k], c.lab[k], c.band_low[k], c.band_high[k]}) {
      if (!first) out += ',';
      first = false;
      append_number(out, v);
    }
    out += '\n';
  }
  return out;
}

std::string comparison_plot_script(const BellComparison& c, const BellCurve& sim,
                                   const BellCurve& lab, const std::string& csv) {
  char title[256];
  std::snprintf(title, sizeof title,
                "simulation %.2f deg, lab %.2f deg (difference %+.2f deg); RMS difference "
                "%.2f mm",
                sim.angle_deg, lab.angle_deg, c.angle_difference, c.rms_difference);
  return std::string("set encoding utf8\nset datafile separator ','\n") + "set title " +
         gnuplot_quote(title) +
         " noenhanced\nset xlabel 'x - b (mm), each bell centred on its own b'\n"
         "set ylabel 'h (mm) above its own base'\nset grid\nset key top right\n"
         "plot " +
         gnuplot_quote(csv) +
         " skip 1 using 1:4:5 with filledcurves lc rgb '#cfe0f5' "
         "title 'lab bell, slope ±1°', \\\n"
         "  '' skip 1 using 1:3 with lines lw 2 lc rgb '#1f4e9c' title 'lab bell', \\\n"
         "  '' skip 1 using 1:2 with lines lw 2 dt 2 lc rgb '#c0392b' title 'simulated bell'\n";
}

}  // namespace repose
