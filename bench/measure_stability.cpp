// How much a pile's measured angles move under what should not matter: the axis shifted by a
// small fraction of a grain in eight directions, and the profile directions (and the surface
// grid) turned about the axis. Prints one row per file and estimator: the angle as measured,
// the largest change over the shifts and over the turns. Used by bench/draped-cones.sh and
// docs/precision.md ("Stability").
//   build/measure-stability FILE... [--keep-frozen] [--base-z Z|auto] [--axis X,Y|auto]
//       [--shift D] [--turns A,B,...] [--slab W] [--bin W] [--window W] [--azimuths N]
//       [--bin-phases K] [--toe H] [--top H] [--silhouettes]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/particle_table_reader.hpp"
#include "measure/pile_selection.hpp"
#include "scenes/draped_cone.hpp"

namespace {

using namespace repose;

struct Args {
  std::vector<std::string> files;
  bool keep_frozen = false, silhouettes = false;
  std::string base_z = "auto", axis = "auto";
  double shift = 0.1;  // d
  std::vector<double> turns{7.5, 15, 22.5, 30, 37.5};
  ProfileOptions rule;
};

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = text.find(',', at);
    out.push_back(std::stod(text.substr(at, comma - at)));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return out;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int k = 1; k < argc; ++k) {
    const std::string s = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) throw std::invalid_argument(s + " needs a value");
      return argv[++k];
    };
    if (s == "--keep-frozen")
      a.keep_frozen = true;
    else if (s == "--silhouettes")
      a.silhouettes = true;
    else if (s == "--base-z")
      a.base_z = value();
    else if (s == "--axis")
      a.axis = value();
    else if (s == "--shift")
      a.shift = std::stod(value());
    else if (s == "--turns")
      a.turns = numbers(value());
    else if (s == "--slab")
      a.rule.slab_half_width = std::stod(value());
    else if (s == "--bin")
      a.rule.bin_width = std::stod(value());
    else if (s == "--bin-phases")
      a.rule.bin_phases = std::stoi(value());
    else if (s == "--top")
      a.rule.top_margin = std::stod(value());
    else if (s == "--toe")
      a.rule.toe_height = std::stod(value());
    else if (s == "--azimuths")
      a.rule.azimuths = std::stoi(value());
    else if (s == "--window")
      a.rule.window_residual = std::stod(value());
    else if (s.rfind("--", 0) == 0)
      throw std::invalid_argument("unknown flag " + s);
    else
      a.files.push_back(s);
  }
  if (a.files.empty()) throw std::invalid_argument("give at least one particle file");
  return a;
}

double largest_change(double base, const std::vector<double>& values) {
  double worst = 0;
  for (double v : values) worst = std::max(worst, std::fabs(v - base));
  return worst;
}

void measure_file(const Args& a, const std::string& file) {
  const ParticleTable table = read_particle_table(file);
  const PileSample pile = pile_particles(table, !a.keep_frozen);
  ProfileOptions o = a.rule;
  o.base_z = a.base_z == "auto" ? auto_base_z(table) : std::stod(a.base_z);
  if (a.axis == "auto") {
    const AxisXY c = centroid_xy(pile);
    o.axis_x = c.x;
    o.axis_y = c.y;
  } else {
    const std::vector<double> xy = numbers(a.axis);
    if (xy.size() != 2) throw std::invalid_argument("--axis X,Y");
    o.axis_x = xy[0];
    o.axis_y = xy[1];
  }
  const double d = mean_diameter(pile);
  auto angles = [&](const ProfileOptions& p) {
    if (a.silhouettes) return measure_estimators(pile, p);
    const PileMeasurement m = measure_pile(pile, p);
    return EstimatorAngles{m.angle_mean, m.four_mean, m.cone_angle_deg, NAN, NAN};
  };
  const EstimatorAngles base = angles(o);
  std::vector<EstimatorAngles> shifted, turned;
  for (int k = 0; k < 8; ++k) {
    ProfileOptions p = o;
    p.axis_x += a.shift * d * std::cos(k * M_PI / 4);
    p.axis_y += a.shift * d * std::sin(k * M_PI / 4);
    shifted.push_back(angles(p));
  }
  for (double t : a.turns) {
    ProfileOptions p = o;
    p.direction_offset_deg = t;
    turned.push_back(angles(p));  // the silhouettes' views do not turn: their change is 0
  }
  const char* names[] = {"profile", "four", "surface", "silhouettes", "bell"};
  for (int e = 0; e < 5; ++e) {
    auto pick = [e](const EstimatorAngles& x) {
      const double v[] = {x.profile, x.four, x.surface, x.silhouettes, x.bell};
      return v[e];
    };
    if (std::isnan(pick(base))) continue;
    std::vector<double> s, t;
    for (const auto& x : shifted) s.push_back(pick(x));
    for (const auto& x : turned) t.push_back(pick(x));
    std::printf("%s\t%s\t%.3f\t%.3f\t%.3f\n", file.c_str(), names[e], pick(base),
                largest_change(pick(base), s), largest_change(pick(base), t));
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    std::printf(
        "file\testimator\tangle\tlargest change, axis shifted %g d\tlargest change, "
        "directions turned\n",
        a.shift);
    for (const auto& f : a.files) measure_file(a, f);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "measure-stability: %s\n", e.what());
    return 2;
  }
  return 0;
}
