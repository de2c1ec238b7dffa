// Names of the contact sub-models as used in scenarios.
#include "dem/contact/contact_law.hpp"

#include "dem/errors.hpp"

namespace repose {

NormalModel parse_normal_model(const std::string& name) {
  if (name == "hertz") return NormalModel::hertz;
  throw InputError("key 'contact.normal' = \"" + name + "\" is not a normal model; allowed: hertz");
}

DampingModel parse_damping_model(const std::string& name) {
  if (name == "viscous") return DampingModel::viscous;
  if (name == "none") return DampingModel::none;
  throw InputError("key 'contact.damping' = \"" + name +
                   "\" is not a damping model; allowed: viscous, none");
}

TangentialModel parse_tangential_model(const std::string& name) {
  if (name == "mindlin") return TangentialModel::mindlin;
  if (name == "none") return TangentialModel::none;
  throw InputError("key 'contact.tangential' = \"" + name +
                   "\" is not a tangential model; allowed: mindlin, none");
}

RollingModel parse_rolling_model(const std::string& name) {
  if (name == "none") return RollingModel::none;
  if (name == "cdt") return RollingModel::cdt;
  if (name == "epsd") return RollingModel::epsd;
  if (name == "epsd2") return RollingModel::epsd2;
  throw InputError("key 'contact.rolling' = \"" + name +
                   "\" is not a rolling model; allowed: epsd, epsd2, cdt, none");
}

const char* rolling_model_name(RollingModel m) {
  switch (m) {
    case RollingModel::none:
      return "none";
    case RollingModel::cdt:
      return "cdt";
    case RollingModel::epsd2:
      return "epsd2";
    case RollingModel::epsd:
    default:
      return "epsd";
  }
}

}  // namespace repose
