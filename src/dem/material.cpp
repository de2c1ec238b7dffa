// Validation and storage of materials and pair coefficients.
#include "dem/material.hpp"

#include <sstream>

#include "dem/errors.hpp"

namespace repose {
namespace {

void require_range(double v, const std::string& key, const ValueRange& range, const char* unit) {
  if (range.contains(v)) return;
  std::ostringstream msg;
  msg << "key '" << key << "' = " << v << " is out of range; allowed " << range.text();
  if (unit[0] != '\0') msg << " " << unit;
  throw InputError(msg.str());
}

}  // namespace

void validate_material(const Material& m) {
  if (m.name.empty()) throw InputError("material has an empty name");
  const std::string k = "materials." + m.name + ".";
  require_range(m.density, k + "density", kDensityRange, "kg/m^3");
  require_range(m.youngs_modulus, k + "youngs_modulus", kYoungsModulusRange, "Pa");
  require_range(m.poisson_ratio, k + "poisson_ratio", kPoissonRatioRange, "");
}

void validate_pair(const std::string& a, const std::string& b, const PairCoefficients& c) {
  const std::string k = "pairs." + a + "-" + b + ".";
  require_range(c.restitution, k + "restitution", kRestitutionRange, "");
  require_range(c.mu_s, k + "mu_s", kFrictionRange, "");
  require_range(c.mu_r, k + "mu_r", kFrictionRange, "");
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
