// The study's figures (docs/study.md) and the markdown tables made from them.
#include "study/study_data.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace repose::study {

const std::vector<StudyMaterial>& materials() {
  static const std::vector<StudyMaterial> all = {
      {{"pellet", 2284.0, 2.5e7, 0.25}, 0.010},
      {{"sinter", 3300.0, 3.5e9, 0.25}, 0.008},
      {{"coke", 1050.0, 5.37e8, 0.22}, 0.013},
      {{"steel", 7800.0, 2e11, 0.30}, 0.0},
  };
  return all;
}

const std::vector<StudyPair>& pairs() {
  static const std::vector<StudyPair> all = {
      {"pellet", "pellet", {0.42, 0.65, 0.24}},
      {"sinter", "sinter", {0.35, 0.76, 0.38}},
      {"coke", "coke", {0.39, 0.87, 0.46}},
      {"pellet", "steel", {0.62, 0.36, 0.16}},
      {"sinter", "steel", {0.40, 0.52, 0.25}},
      {"coke", "steel", {0.42, 0.50, 0.31}},
      // The study gives only e = 0.40 (the friction pair is always varied): the friction
      // defaults are pellet-pellet's until a calibration gives better ones.
      {"pellet", "coke", {0.40, 0.65, 0.24}, true},
  };
  return all;
}

const std::vector<Group>& groups() {
  static const std::vector<Group> all = {
      {"P-P", "pellet", "pellet", "pellet", "pellet", 24.73, 0.086},
      {"S-S", "sinter", "sinter", "sinter", "sinter", 24.96, 0.095},
      {"C-C", "coke", "coke", "coke", "coke", 27.40, 0.049},
      {"P-C", "pellet", "coke", "pellet", "coke", 24.91, 0.044},
      {"P-Steel", "pellet", "steel", "pellet", "steel", 17.68, 0.075},
      {"S-Steel", "sinter", "steel", "sinter", "steel", 23.72, 0.063},
      {"C-Steel", "coke", "steel", "coke", "steel", 27.22, 0.086},
  };
  return all;
}

const StudyMaterial* find_material(std::string_view name) {
  for (const auto& m : materials())
    if (m.material.name == name) return &m;
  return nullptr;
}

const StudyPair* find_pair(std::string_view a, std::string_view b) {
  for (const auto& p : pairs())
    if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) return &p;
  return nullptr;
}

const Group* find_group(std::string_view name) {
  for (const auto& g : groups())
    if (g.name == name) return &g;
  return nullptr;
}

Material pellet() {
  return find_material("pellet")->material;
}
Material sinter() {
  return find_material("sinter")->material;
}
Material coke() {
  return find_material("coke")->material;
}
Material steel() {
  return find_material("steel")->material;
}

MaterialTable table() {
  MaterialTable t;
  for (const auto& m : materials()) t.add(m.material);
  for (const auto& p : pairs()) t.set_pair(p.a, p.b, p.coefficients);
  // Not in the study; needed only when those materials meet.
  t.set_pair("pellet", "sinter", {0.38, 0.70, 0.30});
  t.set_pair("sinter", "coke", {0.37, 0.80, 0.42});
  t.set_pair("steel", "steel", {0.5, 0.3, 0.0});
  return t;
}

namespace {

// A number as the study's tables print it: plain below a million (2284, 0.25), else the
// shortest exponent form that reads back exactly (2.5e7, 2e11).
std::string figure(double v) {
  char buf[32];
  if (std::fabs(v) < 1e6) {
    for (int decimals = 0; decimals <= 6; ++decimals) {
      std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
      if (std::stod(buf) == v) break;
    }
    return buf;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
    if (std::stod(buf) == v) break;
  }
  std::string s = buf;  // e.g. 2.5e+07
  const auto e = s.find('e');
  std::string exponent = s.substr(e + 1);
  if (exponent[0] == '+') exponent.erase(0, 1);
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return s.substr(0, e) + "e" + exponent;
}

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::string markdown_tables() {
  std::ostringstream md;
  md << "### Groups\n\n"
     << "| group | pile | base | varied pair | lab angle (°) | lab rel. std. dev. |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& g : groups())
    md << "| " << g.name << " | " << g.pile << " | "
       << (g.particle_base() ? g.base + " layer" : std::string("steel plate")) << " | "
       << g.varied_a << "–" << g.varied_b << " | " << fixed(g.lab_angle, 2) << " | "
       << fixed(g.lab_relative_std, 3) << " |\n";
  md << "\n### Materials\n\n"
     << "| material | diameter (mm) | density (kg/m³) | Young's modulus (Pa) | Poisson's ratio |\n"
     << "|---|---|---|---|---|\n";
  for (const auto& m : materials())
    md << "| " << m.material.name << " | "
       << (m.diameter > 0 ? figure(std::round(m.diameter * 1e4) / 10) : std::string("–")) << " | "
       << figure(m.material.density) << " | " << figure(m.material.youngs_modulus) << " | "
       << fixed(m.material.poisson_ratio, 2) << " |\n";
  md << "\n### Pairs\n\n"
     << "| pair | restitution | μs | μr |\n"
     << "|---|---|---|---|\n";
  for (const auto& p : pairs())
    md << "| " << p.a << "–" << p.b << " | " << fixed(p.coefficients.restitution, 2) << " | "
       << fixed(p.coefficients.mu_s, 2) << (p.varied_only ? " (varied)" : "") << " | "
       << fixed(p.coefficients.mu_r, 2) << (p.varied_only ? " (varied)" : "") << " |\n";
  return md.str();
}

}  // namespace repose::study
