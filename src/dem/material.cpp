// Validation and storage of materials and pair coefficients.
#include "dem/material.hpp"

#include <cmath>
#include <sstream>

#include "dem/errors.hpp"

namespace repose {
namespace {

// Rejects v unless lo < v < hi (open) or lo <= v <= hi (closed ends as flagged).
void require_range(double v, const std::string& key, double lo, bool lo_closed, double hi,
                   bool hi_closed, const char* unit) {
  bool ok = std::isfinite(v) && (lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi);
  if (ok) return;
  std::ostringstream msg;
  msg << "key '" << key << "' = " << v << " is out of range; allowed " << (lo_closed ? '[' : '(')
      << lo << ", ";
  if (std::isinf(hi))
    msg << "inf)";
  else
    msg << hi << (hi_closed ? ']' : ')');
  if (unit[0] != '\0') msg << " " << unit;
  throw InputError(msg.str());
}

constexpr double kInf = INFINITY;

}  // namespace

void validate_material(const Material& m) {
  if (m.name.empty()) throw InputError("material has an empty name");
  const std::string k = "materials." + m.name + ".";
  require_range(m.density, k + "density", 0.0, false, kInf, false, "kg/m^3");
  require_range(m.youngs_modulus, k + "youngs_modulus", 0.0, false, kInf, false, "Pa");
  // Poisson's ratio of a stable isotropic solid lies in (-1, 0.5).
  require_range(m.poisson_ratio, k + "poisson_ratio", -1.0, false, 0.5, false, "");
}

void validate_pair(const std::string& a, const std::string& b, const PairCoefficients& c) {
  const std::string k = "pairs." + a + "-" + b + ".";
  // e = 0 would need infinite damping (ln 0); e > 1 would create energy.
  require_range(c.restitution, k + "restitution", 0.0, false, 1.0, true, "");
  require_range(c.mu_s, k + "mu_s", 0.0, true, kInf, false, "");
  require_range(c.mu_r, k + "mu_r", 0.0, true, kInf, false, "");
}

void MaterialTable::grow() {
  const int n = size();
  std::vector<PairCoefficients> pairs(n * n);
  std::vector<char> set(n * n, 0);
  for (int a = 0; a < n - 1; ++a)
    for (int b = 0; b < n - 1; ++b) {
      pairs[a * n + b] = pairs_[a * (n - 1) + b];
      set[a * n + b] = pair_set_[a * (n - 1) + b];
    }
  pairs_ = std::move(pairs);
  pair_set_ = std::move(set);
}

int MaterialTable::add(const Material& m) {
  validate_material(m);
  for (const auto& existing : materials_)
    if (existing.name == m.name) throw InputError("material '" + m.name + "' is defined twice");
  materials_.push_back(m);
  grow();
  return size() - 1;
}

void MaterialTable::set_pair(int a, int b, const PairCoefficients& c) {
  validate_pair(material(a).name, material(b).name, c);
  const int n = size();
  pairs_[a * n + b] = pairs_[b * n + a] = c;
  pair_set_[a * n + b] = pair_set_[b * n + a] = 1;
}

void MaterialTable::set_pair(const std::string& a, const std::string& b,
                             const PairCoefficients& c) {
  set_pair(id(a), id(b), c);
}

int MaterialTable::id(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (materials_[i].name == name) return i;
  throw InputError("unknown material '" + name + "'");
}

bool MaterialTable::has_pair(int a, int b) const {
  return pair_set_.at(a * size() + b) != 0;
}

const PairCoefficients& MaterialTable::pair(int a, int b) const {
  if (!has_pair(a, b))
    throw InputError("pairs." + material(a).name + "-" + material(b).name +
                     " is needed but not defined");
  return pairs_[a * size() + b];
}

}  // namespace repose
