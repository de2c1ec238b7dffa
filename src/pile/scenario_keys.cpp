// The table of scenario keys and what is derived from it: range checks, numeric access by
// dotted name, and the markdown tables of docs/scenarios.md.
#include "pile/scenario_keys.hpp"

#include <sstream>

#include "dem/contact/contact_law.hpp"
#include "dem/errors.hpp"
#include "measure/profile_angle.hpp"

namespace repose {
namespace {

template <auto Member>
auto& top(Scenario& s) {
  return s.*Member;
}
template <auto Part, auto Member>
auto& in(Scenario& s) {
  return (s.*Part).*Member;
}

bool fixed_sizes(const Scenario& s) {
  return s.sample.distribution == "fixed";
}
bool spread_sizes(const Scenario& s) {
  return s.sample.distribution != "fixed";
}
bool normal_sizes(const Scenario& s) {
  return s.sample.distribution == "normal";
}
bool count_from_mass(const Scenario& s) {
  return s.sample.count == 0;
}
bool cylinder(const Scenario& s) {
  return !s.container.is_funnel();
}
bool funnel(const Scenario& s) {
  return s.container.is_funnel();
}
bool particle_base(const Scenario& s) {
  return s.base.kind == "particles";
}

constexpr ValueRange kLabLength = positive_range(kMaxLabLength);            // (0, 10] m
constexpr ValueRange kLabLengthOrZero = non_negative_range(kMaxLabLength);  // [0, 10] m
constexpr ValueRange kPositive = positive_range();
constexpr ValueRange kNonNegative = non_negative_range();
constexpr ValueRange kAny{};
// A scenario's solid is at most 1e13 Pa stiff (diamond has 1.2e12): a stiffer one only makes
// the time step vanish. (The engine itself takes stiffer walls, as verification rigs use.)
constexpr ValueRange kScenarioYoungsModulus = positive_range(1e13);
// A scenario's solid is at most 25000 kg/m^3 dense: osmium, the densest element, has 22590.
constexpr ValueRange kScenarioDensity = positive_range(25000);
// Sample diameters from 10 um to 1 m: finer powders are cohesive, which the contact law
// leaves out, and their Rayleigh time makes the step vanish (a 1 um pellet needs ~1e-8 s); a
// particle of 1 m is beyond any lab test (and beyond a container the domain holds: the
// cylinder is at least two diameters wide and the sample has to fit inside it).
constexpr ValueRange kSampleDiameter{kMinSampleDiameter, true, kMaxSampleDiameter, true};
// Profile bins from 0.25 to 5 diameters: a narrower bin often holds no surface particle of
// the slab, so that its top is a buried particle and the flank comes out too flat or too
// steep; a wider one leaves a pile of ordinary size too few bins for a line.
constexpr ValueRange kBinWidth{kMinBinWidthD, true, kMaxBinWidthD, true};

using S = Scenario;
using C = ContactSpec;
using A = SampleSpec;
using K = ContainerSpec;
using B = BaseSpec;
using P = ProtocolSpec;
using M = MeasureSpec;
using O = OutputSpec;

// Builders of the table's rows, one per kind of key; `rule` says what else is required or
// what 0 / auto means, `applies` when the key is used.
using Applies = bool (*)(const Scenario&);
ScenarioKey key(std::string_view name, KeyType type, KeyField field, std::string_view meaning,
                std::string_view rule = "") {
  ScenarioKey k;
  k.name = name;
  k.type = type;
  k.field = field;
  k.meaning = meaning;
  k.rule = rule;
  return k;
}
ScenarioKey number(std::string_view name, std::string_view unit, ValueRange range,
                   double& (*field)(Scenario&), std::string_view meaning,
                   std::string_view rule = "", Applies applies = nullptr) {
  ScenarioKey k = key(name, KeyType::number, field, meaning, rule);
  k.unit = unit;
  k.range = range;
  k.applies = applies;
  return k;
}
ScenarioKey number_or_auto(std::string_view name, std::string_view unit, ValueRange range,
                           double& (*field)(Scenario&), std::string_view meaning,
                           std::string_view rule, Applies applies = nullptr) {
  ScenarioKey k = number(name, unit, range, field, meaning, rule, applies);
  k.type = KeyType::number_or_auto;
  return k;
}
ScenarioKey integer(std::string_view name, ValueRange range, int& (*field)(Scenario&),
                    std::string_view meaning, std::string_view rule) {
  ScenarioKey k = key(name, KeyType::integer, field, meaning, rule);
  k.range = range;
  return k;
}
ScenarioKey seed(std::string_view name, std::uint64_t& (*field)(Scenario&),
                 std::string_view meaning) {
  return key(name, KeyType::seed, field, meaning);
}
ScenarioKey flag(std::string_view name, bool& (*field)(Scenario&), std::string_view meaning) {
  return key(name, KeyType::boolean, field, meaning);
}
ScenarioKey text(std::string_view name, std::string& (*field)(Scenario&), std::string_view meaning,
                 std::string_view rule) {
  return key(name, KeyType::text, field, meaning, rule);
}
ScenarioKey choice(std::string_view name, std::vector<std::string> choices,
                   std::string& (*field)(Scenario&), std::string_view meaning) {
  ScenarioKey k = key(name, KeyType::text, field, meaning);
  k.choices = std::move(choices);
  return k;
}
ScenarioKey material_name(std::string_view name, std::string& (*field)(Scenario&),
                          std::string_view meaning) {
  return text(name, field, meaning, "a defined material");
}
ScenarioKey per_material(std::string_view name, std::string_view unit, ValueRange range,
                         double Material::*field, std::string_view meaning) {
  ScenarioKey k = key(name, KeyType::number, field, meaning,
                      "required for a material the study does not define");
  k.unit = unit;
  k.range = range;
  return k;
}
ScenarioKey per_pair(std::string_view name, ValueRange range, double PairCoefficients::*field,
                     std::string_view meaning) {
  ScenarioKey k =
      key(name, KeyType::number, field, meaning, "required for a pair the study does not define");
  k.range = range;
  return k;
}

std::vector<ScenarioKey> make_keys() {
  const ValueRange count_range{0, true, static_cast<double>(kMaxParticles), true};
  return {
      // Top level.
      text("name", &top<&S::name>, "names the default output folder runs/NAME-TIMESTAMP",
           "1 to 100 characters: letters, digits, '-', '_', '.', '+', not starting with '.'"),
      seed("seed", &top<&S::seed>,
           "random seed of the particle sizes and positions: the same seed gives the same "
           "numbers on any number of threads"),
      number_or_auto("time_step", "s", kPositive, &top<&S::time_step>,
                     "the integration step; above 40 % of the Rayleigh time, or with fewer than "
                     "20 steps per contact, a warning is printed",
                     "at most the Rayleigh time of the smallest sample or base particle; auto: "
                     "min(time_step_fraction x Rayleigh time, Hertz contact time at 2 m/s / 20)"),
      number("time_step_fraction", "", positive_range(1.0), &top<&S::time_step_fraction>,
             "the automatic step as a fraction of the Rayleigh time"),

      per_material("materials.NAME.density", "kg/m^3", kScenarioDensity, &Material::density,
                   "density of the solid"),
      per_material("materials.NAME.youngs_modulus", "Pa", kScenarioYoungsModulus,
                   &Material::youngs_modulus,
                   "Young's modulus E (not EDEM's shear modulus: E = 2G(1 + nu))"),
      per_material("materials.NAME.poisson_ratio", "", kPoissonRatioRange, &Material::poisson_ratio,
                   "Poisson's ratio"),

      per_pair("pairs.A-B.restitution", kRestitutionRange, &PairCoefficients::restitution,
               "coefficient of restitution e"),
      per_pair("pairs.A-B.mu_s", kFrictionRange, &PairCoefficients::mu_s,
               "Coulomb static friction"),
      per_pair("pairs.A-B.mu_r", kFrictionRange, &PairCoefficients::mu_r,
               "rolling friction: the rolling torque is capped at mu_r R* Fn"),

      choice("contact.normal", normal_model_names(), &in<&S::contact, &C::normal>,
             "normal force: Hertz"),
      choice("contact.damping", damping_model_names(), &in<&S::contact, &C::damping>,
             "viscous: the Hertz-Mindlin damping that gives the pair's restitution; none"),
      choice("contact.tangential", tangential_model_names(), &in<&S::contact, &C::tangential>,
             "mindlin: the no-slip spring with its Coulomb cap; none: frictionless"),
      choice("contact.rolling", rolling_model_names(), &in<&S::contact, &C::rolling>,
             "epsd: elastic-plastic spring-dashpot; epsd2: LIGGGHTS' epsd2 (k_r = k_t R*^2, no "
             "dashpot); cdt: constant torque against the relative spin; edem_rvd: EDEM's RVD, "
             "constant torque against the summed spins; edem_standard: EDEM's standard, each "
             "body braked against its own spin; none"),
      choice("contact.rolling_limiter", rolling_limiter_names(),
             &in<&S::contact, &C::rolling_limiter>,
             "stop: the moment limiter of the constant-torque models (cdt, edem_rvd, "
             "edem_standard): per particle the rolling torques may stop the spin within a step, "
             "never reverse it, so a pile comes to rest instead of chattering; none: the model "
             "as it is"),
      flag("contact.limit_normal_force", &in<&S::contact, &C::limit_normal_force>,
           "clip the total normal force at 0 (no viscous attraction)"),
      number("contact.rolling_viscosity", "", non_negative_range(10),
             &in<&S::contact, &C::rolling_viscosity>,
             "eta_r, the damping ratio of epsd's rolling dashpot"),

      material_name("sample.material", &in<&S::sample, &A::material>,
                    "the material of the sample particles"),
      integer("sample.count", count_range, &in<&S::sample, &A::count>, "number of sample particles",
              "0: as many as make sample.mass"),
      number("sample.mass", "kg", kPositive, &in<&S::sample, &A::mass>,
             "the sample's mass, used when sample.count = 0",
             "at most the mass of 2000000 mean particles", count_from_mass),
      choice("sample.distribution", {"fixed", "uniform", "normal"},
             &in<&S::sample, &A::distribution>,
             "particle sizes: fixed; uniform between min and max; normal, truncated to [min, "
             "max]"),
      number("sample.diameter", "m", kSampleDiameter, &in<&S::sample, &A::diameter>,
             "particle diameter of fixed sizes", "", fixed_sizes),
      number("sample.diameter_min", "m", kSampleDiameter, &in<&S::sample, &A::diameter_min>,
             "smallest diameter of uniform and normal sizes", "", spread_sizes),
      number("sample.diameter_max", "m", kSampleDiameter, &in<&S::sample, &A::diameter_max>,
             "largest diameter of uniform and normal sizes",
             "at least sample.diameter_min (above it for normal)", spread_sizes),
      number("sample.diameter_mean", "m", kSampleDiameter, &in<&S::sample, &A::diameter_mean>,
             "mean diameter of normal sizes", "in [diameter_min, diameter_max]", normal_sizes),
      number("sample.diameter_std", "m", kPositive, &in<&S::sample, &A::diameter_std>,
             "standard deviation of normal sizes",
             "at most 10 x (diameter_max - diameter_min): wider is practically uniform",
             normal_sizes),

      choice("container.kind", {"cylinder", "funnel"}, &in<&S::container, &K::kind>,
             "a cylinder open at both ends, or a funnel (a cone frustum, wide end up, with an "
             "optional neck)"),
      material_name("container.material", &in<&S::container, &K::material>,
                    "the container's material, also the plate under a particle base"),
      number("container.wall_thickness", "m", kLabLength, &in<&S::container, &K::wall_thickness>,
             "thickness of the container's shell"),
      number("container.inner_diameter", "m", kLabLength, &in<&S::container, &K::inner_diameter>,
             "inner diameter of the cylinder", "at least 2 times the largest sample diameter",
             cylinder),
      number("container.height", "m", kLabLength, &in<&S::container, &K::height>,
             "height of the cylinder", "", cylinder),
      number("container.top_diameter", "m", kLabLength, &in<&S::container, &K::top_diameter>,
             "inner diameter at the top of the funnel's cone", "above container.outlet_diameter",
             funnel),
      number("container.outlet_diameter", "m", kLabLength, &in<&S::container, &K::outlet_diameter>,
             "inner diameter at the bottom of the cone and of the neck",
             "at least 3 times the largest sample diameter (narrower outlets arch)", funnel),
      number("container.cone_height", "m", kLabLength, &in<&S::container, &K::cone_height>,
             "height of the funnel's cone", "", funnel),
      number("container.neck_height", "m", kLabLengthOrZero, &in<&S::container, &K::neck_height>,
             "a cylindrical neck of outlet_diameter under the cone", "0: no neck", funnel),
      number("container.outlet_gap", "m", kLabLengthOrZero, &in<&S::container, &K::outlet_gap>,
             "height of the funnel's lower edge above the base",
             "0: standing on the base, outlet closed", funnel),

      choice("base.kind", {"plate", "steel", "particles"}, &in<&S::base, &B::kind>,
             "plate: a flat plate of base.material at z = 0 (steel: the same, its first name); "
             "particles: a glued particle layer on the plate"),
      material_name("base.material", &in<&S::base, &B::material>,
                    "the plate's material, or the layer's particle material"),
      number("base.diameter", "m", positive_range(1.0), &in<&S::base, &B::diameter>,
             "diameter of the layer's particles", "the layer holds at most 2000000 particles",
             particle_base),
      number("base.layer_thickness", "m", kLabLengthOrZero, &in<&S::base, &B::layer_thickness>,
             "thickness of the layer", "0: one diameter (a monolayer)", particle_base),
      number_or_auto("base.radius", "m", kLabLength, &in<&S::base, &B::radius>,
                     "extent of the layer from the axis",
                     "above base.diameter / 2; auto: the footprint of a 15-degree cone of the "
                     "sample + 3 diameters",
                     particle_base),

      flag("protocol.rest_detection", &in<&S::protocol, &P::rest_detection>,
           "phases end on rest; false: each lasts its time exactly (to compare with other "
           "codes)"),
      number("protocol.rest_speed", "m/s", kPositive, &in<&S::protocol, &P::rest_speed>,
             "at rest when the fastest translational speed is below this ..."),
      number("protocol.rest_energy_ratio", "", kPositive, &in<&S::protocol, &P::rest_energy_ratio>,
             "... or the translational kinetic energy is below this x the potential energy "
             "above the base"),
      number("protocol.rest_hold", "s", kNonNegative, &in<&S::protocol, &P::rest_hold>,
             "how long the rest criterion must hold"),
      number("protocol.base_settle_time", "s", kNonNegative,
             &in<&S::protocol, &P::base_settle_time>,
             "particle base settling: the longest (rest detection) or the fixed duration"),
      number("protocol.settle_time", "s", kPositive, &in<&S::protocol, &P::settle_time>,
             "sample settling in the container: the longest or the fixed duration"),
      number("protocol.lift_speed", "m/s", positive_range(10), &in<&S::protocol, &P::lift_speed>,
             "lifting speed of the container, along +z"),
      number_or_auto("protocol.lift_distance", "m", kPositive, &in<&S::protocol, &P::lift_distance>,
                     "how far the container rises",
                     "auto: until the container's lower edge is lift_margin diameters above "
                     "the highest particle; must be set when rest_detection = false"),
      number("protocol.lift_margin", "diameters", kNonNegative, &in<&S::protocol, &P::lift_margin>,
             "clearance above the apex that ends an auto lift"),
      number("protocol.lift_max_time", "s", kPositive, &in<&S::protocol, &P::lift_max_time>,
             "safety limit of an auto lift"),
      number("protocol.final_time", "s", kPositive, &in<&S::protocol, &P::final_time>,
             "pile settling after the lift: the longest or the fixed duration"),

      number("measure.slab_half_width", "diameters", kPositive,
             &in<&S::measure, &M::slab_half_width>,
             "particles this close to the vertical plane of a direction form its profile"),
      number("measure.bin_width", "diameters", kBinWidth, &in<&S::measure, &M::bin_width>,
             "radial bins of the surface profile"),
      choice("measure.flank", {"ruler", "band"}, &in<&S::measure, &M::flank>,
             "ruler: the straight part between toe and top (Theil-Sen); band: least squares "
             "over a band of heights"),
      number("measure.toe_height", "diameters", kNonNegative, &in<&S::measure, &M::toe_height>,
             "ruler: surface points lower than this are the run-out toe"),
      number("measure.top_margin", "diameters", kNonNegative, &in<&S::measure, &M::top_margin>,
             "ruler: surface points above the pile height minus this are left out"),
      number("measure.window_residual", "diameters", kPositive,
             &in<&S::measure, &M::window_residual>,
             "ruler: the window ends where points lie this far below the first line"),
      number("measure.band_low", "pile height", {0, true, 1, false}, &in<&S::measure, &M::band_low>,
             "band: the flank line is fitted over surface heights from this ...",
             "below measure.band_high"),
      number("measure.band_high", "pile height", {0, false, 1, true},
             &in<&S::measure, &M::band_high>, "band: ... to this", "above measure.band_low"),
      flag("measure.diagonals", &in<&S::measure, &M::diagonals>,
           "the headline's mean over 64 directions (the eight named ones and those between); "
           "false: the study's four"),

      flag("output.vtk", &in<&S::output, &O::vtk>,
           "ParaView files particles.pvd and walls.pvd (with frames)"),
      number("output.vtk_interval", "s", kNonNegative, &in<&S::output, &O::vtk_interval>,
             "simulated time between frames",
             "0: the final frame only; else at least the time step (a frame per step at most)"),
  };
}

// The family part of a dotted name: "materials.pellet.density" -> ("pellet", key of
// "materials.NAME.density"); pairs likewise with "A-B".
struct Resolved {
  const ScenarioKey* key = nullptr;
  std::string instance;  // the material or pair name
};

Resolved resolve(std::string_view dotted) {
  const auto first = dotted.find('.');
  const auto last = dotted.rfind('.');
  if (first != std::string_view::npos && last != first) {
    const std::string_view table = dotted.substr(0, first);
    const std::string_view instance = dotted.substr(first + 1, last - first - 1);
    const std::string_view leaf = dotted.substr(last + 1);
    const char* pattern = table == "materials" ? "materials.NAME."
                          : table == "pairs"   ? "pairs.A-B."
                                               : nullptr;
    if (pattern && !instance.empty())
      for (const auto& k : scenario_keys())
        if (k.name == std::string(pattern) + std::string(leaf)) return {&k, std::string(instance)};
  }
  for (const auto& k : scenario_keys())
    if (k.name == dotted && !k.per_material() && !k.per_pair()) return {&k, ""};
  return {};
}

// The value of a per-material or per-pair key, or nullptr when s has no such material or pair.
double* family_value(Scenario& s, const Resolved& r) {
  if (const auto* m = std::get_if<double Material::*>(&r.key->field)) {
    for (auto& material : s.materials)
      if (material.name == r.instance) return &(material.*(*m));
    return nullptr;
  }
  const auto member = std::get<double PairCoefficients::*>(r.key->field);
  const auto dash = r.instance.find('-');
  if (dash == std::string::npos) return nullptr;
  const std::string a = r.instance.substr(0, dash), b = r.instance.substr(dash + 1);
  for (auto& p : s.pairs)
    if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) return &(p.coefficients.*member);
  return nullptr;
}

// The accessors take a mutable scenario so that one table serves reading and writing; reading
// through them never writes.
Scenario& writable(const Scenario& s) {
  return const_cast<Scenario&>(s);
}

std::string with_unit(std::string text, std::string_view unit) {
  if (!unit.empty()) text.append(" ").append(unit);
  return text;
}

// A default as docs/scenarios.md shows it.
std::string default_text(const ScenarioKey& k, const Scenario& d) {
  if (k.per_material() || k.per_pair()) return "the study's";
  if (k.numeric() && k.type != KeyType::number_or_auto &&
      !k.range.contains(scenario_number(d, k.name)))
    return "–";  // no default: to be given when the key is used
  const KeyValue v = key_value(k, d);
  if (const double* x = std::get_if<double>(&v))
    return k.type == KeyType::number_or_auto && *x == 0 ? "\"auto\"" : ValueRange::number_text(*x);
  if (const int* x = std::get_if<int>(&v)) return std::to_string(*x);
  if (const auto* x = std::get_if<std::uint64_t>(&v)) return std::to_string(*x);
  if (const bool* x = std::get_if<bool>(&v)) return *x ? "true" : "false";
  return "\"" + std::get<std::string>(v) + "\"";
}

std::string_view leaf_of(std::string_view name) {
  return name.substr(name.rfind('.') == std::string_view::npos ? 0 : name.rfind('.') + 1);
}
std::string_view table_of(std::string_view name) {
  const auto last = name.rfind('.');
  return last == std::string_view::npos ? std::string_view() : name.substr(0, last);
}

}  // namespace

std::string ScenarioKey::allowed() const {
  switch (type) {
    case KeyType::number:
      return with_unit(range.text(), unit);
    case KeyType::number_or_auto:
      return with_unit(range.text(), unit) + " or \"auto\"";
    case KeyType::integer:
      return "an integer in " + range.text();
    case KeyType::seed:
      return "an integer in [0, 2^63)";
    case KeyType::boolean:
      return "true or false";
    case KeyType::text: {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
      return list;
    }
  }
  return "";
}

KeyValue key_value(const ScenarioKey& k, const Scenario& s) {
  return std::visit(
      [&](auto field) -> KeyValue {
        if constexpr (std::is_member_object_pointer_v<decltype(field)>)
          throw InputError("key '" + std::string(k.name) + "' needs a material or pair name");
        else
          return field(writable(s));
      },
      k.field);
}

const std::vector<ScenarioKey>& scenario_keys() {
  static const std::vector<ScenarioKey> keys = make_keys();
  return keys;
}

const ScenarioKey* find_scenario_key(std::string_view dotted) {
  return resolve(dotted).key;
}

double scenario_number(const Scenario& s, std::string_view dotted) {
  const Resolved r = resolve(dotted);
  if (!r.key || !r.key->numeric())
    throw InputError("'" + std::string(dotted) + "' is not a numeric scenario key");
  if (r.key->per_material() || r.key->per_pair()) {
    const double* v = family_value(writable(s), r);
    if (!v)
      throw InputError("key '" + std::string(dotted) + "' names an undefined " +
                       (r.key->per_material() ? "material" : "pair"));
    return *v;
  }
  const KeyValue v = key_value(*r.key, s);
  if (const double* x = std::get_if<double>(&v)) return *x;
  if (const int* x = std::get_if<int>(&v)) return *x;
  return static_cast<double>(std::get<std::uint64_t>(v));
}

void set_scenario_number(Scenario& s, std::string_view dotted, double value) {
  const Resolved r = resolve(dotted);
  if (!r.key || !r.key->numeric())
    throw InputError("'" + std::string(dotted) + "' is not a numeric scenario key");
  check_key_range(*r.key, dotted, value);
  if (r.key->per_material() || r.key->per_pair()) {
    double* v = family_value(s, r);
    if (!v)
      throw InputError("key '" + std::string(dotted) + "' names an undefined " +
                       (r.key->per_material() ? "material" : "pair"));
    *v = value;
    return;
  }
  std::visit(
      [&](auto field) {
        using F = decltype(field);
        if constexpr (std::is_same_v<F, double& (*)(Scenario&)>) {
          field(s) = value;
        } else if constexpr (std::is_same_v<F, int& (*)(Scenario&)> ||
                             std::is_same_v<F, std::uint64_t& (*)(Scenario&)>) {
          if (value != std::floor(value))
            throw InputError("key '" + std::string(dotted) +
                             "' = " + ValueRange::number_text(value) + " must be an integer");
          field(s) = static_cast<std::remove_reference_t<decltype(field(s))>>(value);
        }
      },
      r.key->field);
}

void check_key_range(const ScenarioKey& k, std::string_view dotted, double v) {
  if (!k.numeric()) return;
  if (k.type == KeyType::number_or_auto && v == 0) return;
  if (k.type == KeyType::seed) {
    if (v >= 0 && v < 9.2233720368547758e18 && v == std::floor(v)) return;
  } else if (k.range.contains(v)) {
    return;
  }
  std::string msg = "key '" + std::string(dotted) + "' = " + ValueRange::number_text(v) +
                    " is out of range; allowed " + k.allowed();
  if (!k.rule.empty()) msg += " (" + std::string(k.rule) + ")";
  throw InputError(msg);
}

void check_scenario_keys(const Scenario& s) {
  for (const auto& k : scenario_keys()) {
    if (!k.used_by(s)) continue;
    if (const auto* member = std::get_if<double Material::*>(&k.field)) {
      const std::string leaf(leaf_of(k.name));
      for (const auto& material : s.materials)
        check_key_range(k, "materials." + material.name + "." + leaf, material.*(*member));
      continue;
    }
    if (const auto* member = std::get_if<double PairCoefficients::*>(&k.field)) {
      const std::string leaf(leaf_of(k.name));
      for (const auto& p : s.pairs)
        check_key_range(k, "pairs." + p.a + "-" + p.b + "." + leaf, p.coefficients.*(*member));
      continue;
    }
    if (k.type == KeyType::text && !k.choices.empty()) {
      const std::string v = std::get<std::string>(key_value(k, s));
      bool ok = false;
      for (const auto& c : k.choices) ok = ok || v == c;
      if (!ok)
        throw InputError("key '" + std::string(k.name) + "' = \"" + v +
                         "\" is not allowed; allowed: " + k.allowed());
      continue;
    }
    if (k.numeric()) check_key_range(k, k.name, scenario_number(s, k.name));
  }
}

std::string scenario_keys_markdown() {
  Scenario defaults;
  std::ostringstream md;
  std::string_view table = "-";  // none yet
  for (const auto& k : scenario_keys()) {
    const std::string_view t = table_of(k.name);
    if (t != table) {
      if (table != "-") md << "\n";
      md << "### " << (t.empty() ? std::string("Top level") : "`[" + std::string(t) + "]`")
         << "\n\n| key | default | allowed | meaning |\n|---|---|---|---|\n";
      table = t;
    }
    std::string allowed = k.allowed();
    if (!k.rule.empty())
      allowed += allowed.empty() ? std::string(k.rule) : "; " + std::string(k.rule);
    md << "| `" << leaf_of(k.name) << "` | " << default_text(k, defaults) << " | " << allowed
       << " | " << k.meaning << " |\n";
  }
  return md.str();
}

}  // namespace repose
