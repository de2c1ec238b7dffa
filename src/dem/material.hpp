// Materials (density, Young's modulus, Poisson's ratio) and the symmetric table of pair
// coefficients (restitution, static and rolling friction), with range validation.
#pragma once

#include <string>
#include <vector>

#include "dem/value_range.hpp"

namespace repose {

struct Material {
  std::string name;
  double density = 0.0;         // kg/m^3
  double youngs_modulus = 0.0;  // Pa
  double poisson_ratio = 0.0;   // -
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

struct PairCoefficients {
  double restitution = 0.5;  // e in (0, 1]
  double mu_s = 0.5;         // Coulomb static friction, >= 0
  double mu_r = 0.0;         // rolling friction (lever-arm fraction), >= 0
};

// The allowed values of a material's and a pair's keys. Poisson's ratio of a stable isotropic
// solid lies in (-1, 0.5). A restitution of 0 would need infinite damping
// (ln 0); above 1 it would create energy.
inline constexpr ValueRange kDensityRange = positive_range();        // kg/m^3
inline constexpr ValueRange kYoungsModulusRange = positive_range();  // Pa
inline constexpr ValueRange kPoissonRatioRange{-1.0, false, 0.5, false};
inline constexpr ValueRange kRestitutionRange = positive_range(1.0);
inline constexpr ValueRange kFrictionRange = non_negative_range();  // mu_s and mu_r

// Throws InputError naming the dotted key (materials.<name>.<key>) and the allowed range.
void validate_material(const Material& m);
// Throws InputError naming pairs.<a>-<b>.<key> and the allowed range.
void validate_pair(const std::string& a, const std::string& b, const PairCoefficients& c);

// Materials by id, and a symmetric pair table indexed by two material ids. Every pair that a
// simulation touches must have been set; a missing pair is an input error.
class MaterialTable {
 public:
  int add(const Material& m);  // validates; returns the new id
  void set_pair(int a, int b, const PairCoefficients& c);
  void set_pair(const std::string& a, const std::string& b, const PairCoefficients& c);

  int id(const std::string& name) const;  // throws InputError if unknown
  bool has_pair(int a, int b) const;
  const PairCoefficients& pair(int a, int b) const;  // throws InputError if unset
  const Material& material(int id) const { return materials_.at(id); }
  int size() const { return static_cast<int>(materials_.size()); }

 private:
  std::vector<Material> materials_;
  std::vector<PairCoefficients> pairs_;  // size()*size(), symmetric
  std::vector<char> pair_set_;
  void grow();
};

}  // namespace repose
