// Names of the contact sub-models as scenarios give them: one table per family, which both
// the parsers and the scenario's key table (its allowed values) read.
#include "dem/contact/contact_law.hpp"

#include <utility>

#include "dem/errors.hpp"

namespace repose {
namespace {

template <class Model>
using NameTable = std::initializer_list<std::pair<const char*, Model>>;

constexpr NameTable<NormalModel> kNormal = {{"hertz", NormalModel::hertz}};
constexpr NameTable<DampingModel> kDamping = {{"viscous", DampingModel::viscous},
                                              {"none", DampingModel::none}};
constexpr NameTable<TangentialModel> kTangential = {{"mindlin", TangentialModel::mindlin},
                                                    {"none", TangentialModel::none}};
constexpr NameTable<RollingModel> kRolling = {{"epsd", RollingModel::epsd},
                                              {"epsd2", RollingModel::epsd2},
                                              {"cdt", RollingModel::cdt},
                                              {"edem_rvd", RollingModel::edem_rvd},
                                              {"edem_standard", RollingModel::edem_standard},
                                              {"none", RollingModel::none}};
constexpr NameTable<RollingLimiter> kLimiter = {{"none", RollingLimiter::none},
                                                {"stop", RollingLimiter::stop}};

template <class Model>
std::vector<std::string> names_of(NameTable<Model> table) {
  std::vector<std::string> names;
  for (const auto& [name, model] : table) names.emplace_back(name);
  return names;
}

template <class Model>
Model parse(NameTable<Model> table, const std::string& name, const char* key, const char* what) {
  for (const auto& [n, model] : table)
    if (name == n) return model;
  std::string allowed;
  for (const auto& [n, model] : table) allowed += (allowed.empty() ? "" : ", ") + std::string(n);
  throw InputError(std::string("key '") + key + "' = \"" + name + "\" is not " + what +
                   "; allowed: " + allowed);
}

}  // namespace

std::vector<std::string> normal_model_names() {
  return names_of(kNormal);
}
std::vector<std::string> damping_model_names() {
  return names_of(kDamping);
}
std::vector<std::string> tangential_model_names() {
  return names_of(kTangential);
}
std::vector<std::string> rolling_model_names() {
  return names_of(kRolling);
}
std::vector<std::string> rolling_limiter_names() {
  return names_of(kLimiter);
}

NormalModel parse_normal_model(const std::string& name) {
  return parse(kNormal, name, "contact.normal", "a normal model");
}
DampingModel parse_damping_model(const std::string& name) {
  return parse(kDamping, name, "contact.damping", "a damping model");
}
TangentialModel parse_tangential_model(const std::string& name) {
  return parse(kTangential, name, "contact.tangential", "a tangential model");
}
RollingModel parse_rolling_model(const std::string& name) {
  return parse(kRolling, name, "contact.rolling", "a rolling model");
}
RollingLimiter parse_rolling_limiter(const std::string& name) {
  return parse(kLimiter, name, "contact.rolling_limiter", "a rolling limiter");
}

const char* rolling_model_name(RollingModel m) {
  for (const auto& [name, model] : kRolling)
    if (model == m) return name;
  return "?";
}

}  // namespace repose
