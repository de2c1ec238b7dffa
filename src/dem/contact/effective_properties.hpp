// Effective (equivalent) contact properties of a material pair, physics.md (E1)-(E5).
#pragma once

#include <cmath>

#include "dem/material.hpp"

namespace repose {

// (E1) 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j
inline double effective_youngs(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

// (E2) 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j  (Mindlin form)
inline double effective_shear(const Material& a, const Material& b) {
  return 1.0 / ((2.0 - a.poisson_ratio) / a.shear_modulus() +
                (2.0 - b.poisson_ratio) / b.shear_modulus());
}

// (E5) beta = ln e / sqrt(ln^2 e + pi^2); 0 for e = 1.
inline double damping_beta(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + M_PI * M_PI);
}

// Everything about a material pair that the contact law needs, precomputed once.
template <class T>
struct PairParamsT {
  T E_eff{};            // E* (Pa)
  T G_eff{};            // G* (Pa)
  T beta{};             // (E5)
  T mu_s{};             // Coulomb coefficient
  T mu_r{};             // rolling coefficient
  T sqrt_st_over_sn{};  // sqrt(St/Sn) = sqrt(4 G*/E*): tangential damping from normal
};
using PairParams = PairParamsT<double>;

inline PairParams make_pair_params(const Material& a, const Material& b,
                                   const PairCoefficients& c) {
  PairParams p;
  p.E_eff = effective_youngs(a, b);
  p.G_eff = effective_shear(a, b);
  p.beta = damping_beta(c.restitution);
  p.mu_s = c.mu_s;
  p.mu_r = c.mu_r;
  p.sqrt_st_over_sn = std::sqrt(4.0 * p.G_eff / p.E_eff);
  return p;
}

}  // namespace repose
