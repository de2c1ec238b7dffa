// TOML -> Scenario with strict keys, typed values and overrides.
#include "io/scenario_toml.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "dem/errors.hpp"
#include "pile/presets.hpp"
#include "study/study_data.hpp"

namespace repose {
namespace {

// Reads the keys of one table, checking types, and refuses any key it was not asked for.
class TableReader {
 public:
  TableReader(const toml::table* t, std::string prefix) : t_(t), prefix_(std::move(prefix)) {}

  void number(const char* key, double& out) {
    if (const toml::node* n = get(key)) {
      if (auto v = n->value<double>(); v && (n->is_integer() || n->is_floating_point()))
        out = *v;
      else
        wrong_type(key, "a number");
    }
  }
  void integer(const char* key, int& out) {
    if (const toml::node* n = get(key)) {
      if (n->is_integer()) {
        const auto v = n->value<std::int64_t>().value();
        if (v < INT32_MIN || v > INT32_MAX) wrong_type(key, "an integer in 32-bit range");
        out = static_cast<int>(v);
      } else {
        wrong_type(key, "an integer");
      }
    }
  }
  void seed(const char* key, std::uint64_t& out) {
    if (const toml::node* n = get(key)) {
      if (n->is_integer() && n->value<std::int64_t>().value() >= 0)
        out = static_cast<std::uint64_t>(n->value<std::int64_t>().value());
      else
        wrong_type(key, "a non-negative integer");
    }
  }
  void boolean(const char* key, bool& out) {
    if (const toml::node* n = get(key)) {
      if (n->is_boolean())
        out = n->value<bool>().value();
      else
        wrong_type(key, "true or false");
    }
  }
  void string(const char* key, std::string& out) {
    if (const toml::node* n = get(key)) {
      if (n->is_string())
        out = n->value<std::string>().value();
      else
        wrong_type(key, "a string");
    }
  }
  // A number, or the string "auto" (stored as 0).
  void number_or_auto(const char* key, double& out) {
    if (const toml::node* n = get(key)) {
      if (n->is_string() && n->value<std::string>().value() == "auto")
        out = 0.0;
      else if (n->is_integer() || n->is_floating_point())
        out = n->value<double>().value();
      else
        wrong_type(key, "a number or \"auto\"");
    }
  }
  const toml::table* table(const char* key) {
    if (const toml::node* n = get(key)) {
      if (!n->is_table()) wrong_type(key, "a table");
      return n->as_table();
    }
    return nullptr;
  }
  // Throws for every key of the table that nobody asked for.
  void finish(std::initializer_list<const char*> extra_known = {}) const {
    if (!t_) return;
    for (const auto& [k, v] : *t_) {
      const std::string key(k.str());
      if (asked_.count(key)) continue;
      bool ok = false;
      for (const char* e : extra_known) ok |= key == e;
      if (ok) continue;
      std::string allowed;
      for (const auto& a : asked_) allowed += (allowed.empty() ? "" : ", ") + a;
      throw InputError("unknown key '" + full(key.c_str()) + "'; allowed here: " + allowed);
    }
  }

 private:
  const toml::table* t_;
  std::string prefix_;
  std::set<std::string> asked_;

  std::string full(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  const toml::node* get(const char* key) {
    asked_.insert(key);
    return t_ ? t_->get(key) : nullptr;
  }
  [[noreturn]] void wrong_type(const char* key, const char* want) const {
    throw InputError("key '" + full(key) + "' must be " + want);
  }
};

// Updates the keys a [materials.NAME] table gives; a material the study does not define
// must give all three.
void read_material(const std::string& name, const toml::table* t, Scenario& s) {
  Material* m = nullptr;
  for (auto& existing : s.materials)
    if (existing.name == name) m = &existing;
  if (!m) {
    for (const char* key : {"density", "youngs_modulus", "poisson_ratio"})
      if (!t->contains(key))
        throw InputError("key 'materials." + name + "." + key +
                         "' is required for a material the study does not define");
    s.materials.push_back({name, 0, 0, 0});
    m = &s.materials.back();
  }
  TableReader r(t, "materials." + name);
  r.number("density", m->density);
  r.number("youngs_modulus", m->youngs_modulus);
  r.number("poisson_ratio", m->poisson_ratio);
  r.finish();
}

// The study's materials and pairs (docs/study.md): always defined, a scenario may change them.
void add_study_defaults(Scenario& s) {
  for (const auto& m : study::materials()) s.materials.push_back(m.material);
  for (const auto& p : study::pairs()) s.pairs.push_back({p.a, p.b, p.coefficients});
}

Scenario from_table(const toml::table& root) {
  Scenario s;
  add_study_defaults(s);
  TableReader r(&root, "");
  r.string("name", s.name);
  r.seed("seed", s.seed);
  r.number_or_auto("time_step", s.time_step);
  r.number("time_step_fraction", s.time_step_fraction);

  if (const toml::table* mats = r.table("materials")) {
    for (const auto& [k, v] : *mats) {
      const std::string name(k.str());
      if (!v.is_table()) throw InputError("key 'materials." + name + "' must be a table");
      read_material(name, v.as_table(), s);
    }
  }
  if (const toml::table* pairs = r.table("pairs")) {
    for (const auto& [k, v] : *pairs) {
      const std::string key(k.str());
      const auto dash = key.find('-');
      if (dash == std::string::npos || key.find('-', dash + 1) != std::string::npos)
        throw InputError("key 'pairs." + key + "' must name two materials joined by '-'");
      if (!v.is_table()) throw InputError("key 'pairs." + key + "' must be a table");
      const std::string a = key.substr(0, dash), b = key.substr(dash + 1);
      if (pairs->contains(b + "-" + a) && a != b)
        throw InputError("pair '" + key + "' is given twice (in either order)");
      PairSpec* p = nullptr;
      for (auto& existing : s.pairs)
        if ((existing.a == a && existing.b == b) || (existing.a == b && existing.b == a))
          p = &existing;
      if (!p) {  // a new pair must say everything
        for (const char* c : {"restitution", "mu_s", "mu_r"})
          if (!v.as_table()->contains(c))
            throw InputError("key 'pairs." + key + "." + c +
                             "' is required for a pair the study does not define");
        s.pairs.push_back({a, b, {}});
        p = &s.pairs.back();
      }
      TableReader pr(v.as_table(), "pairs." + key);
      pr.number("restitution", p->coefficients.restitution);
      pr.number("mu_s", p->coefficients.mu_s);
      pr.number("mu_r", p->coefficients.mu_r);
      pr.finish();
    }
  }
  {
    TableReader c(r.table("contact"), "contact");
    c.string("normal", s.contact.normal);
    c.string("damping", s.contact.damping);
    c.string("tangential", s.contact.tangential);
    c.string("rolling", s.contact.rolling);
    c.boolean("limit_normal_force", s.contact.limit_normal_force);
    c.number("rolling_viscosity", s.contact.rolling_viscosity);
    c.finish();
  }
  {
    TableReader a(r.table("sample"), "sample");
    a.string("material", s.sample.material);
    a.integer("count", s.sample.count);
    a.number("mass", s.sample.mass);
    a.string("distribution", s.sample.distribution);
    a.number("diameter", s.sample.diameter);
    a.number("diameter_min", s.sample.diameter_min);
    a.number("diameter_max", s.sample.diameter_max);
    a.number("diameter_mean", s.sample.diameter_mean);
    a.number("diameter_std", s.sample.diameter_std);
    a.finish();
  }
  if (root.contains("cylinder"))
    throw InputError(
        "table 'cylinder' is now 'container' (kind = \"cylinder\" with inner_diameter, height, "
        "wall_thickness, material; or kind = \"funnel\"): rename [cylinder] to [container]");
  {
    TableReader c(r.table("container"), "container");
    ContainerSpec& k = s.container;
    c.string("kind", k.kind);
    c.string("material", k.material);
    c.number("wall_thickness", k.wall_thickness);
    c.number("inner_diameter", k.inner_diameter);
    c.number("height", k.height);
    c.number("top_diameter", k.top_diameter);
    c.number("outlet_diameter", k.outlet_diameter);
    c.number("cone_height", k.cone_height);
    c.number("neck_height", k.neck_height);
    c.number("outlet_gap", k.outlet_gap);
    c.finish();
  }
  {
    TableReader b(r.table("base"), "base");
    b.string("kind", s.base.kind);
    b.string("material", s.base.material);
    b.number("diameter", s.base.diameter);
    b.number("layer_thickness", s.base.layer_thickness);
    b.number_or_auto("radius", s.base.radius);
    b.finish();
  }
  {
    TableReader p(r.table("protocol"), "protocol");
    ProtocolSpec& q = s.protocol;
    p.boolean("rest_detection", q.rest_detection);
    p.number("rest_speed", q.rest_speed);
    p.number("rest_energy_ratio", q.rest_energy_ratio);
    p.number("rest_hold", q.rest_hold);
    p.number("base_settle_time", q.base_settle_time);
    p.number("settle_time", q.settle_time);
    p.number("lift_speed", q.lift_speed);
    p.number_or_auto("lift_distance", q.lift_distance);
    p.number("lift_margin", q.lift_margin);
    p.number("lift_max_time", q.lift_max_time);
    p.number("final_time", q.final_time);
    p.finish();
  }
  {
    TableReader m(r.table("measure"), "measure");
    m.number("slab_half_width", s.measure.slab_half_width);
    m.number("bin_width", s.measure.bin_width);
    m.number("band_low", s.measure.band_low);
    m.number("band_high", s.measure.band_high);
    m.boolean("diagonals", s.measure.diagonals);
    m.finish();
  }
  {
    TableReader o(r.table("output"), "output");
    o.boolean("vtk", s.output.vtk);
    o.number("vtk_interval", s.output.vtk_interval);
    o.finish();
  }
  r.finish();
  return s;
}

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

// Where each key of the merged table came from: the file (or preset) for what it holds,
// and the --set that last gave it for an override (and the tables that --set created).
// Messages are prefixed with the origins of the keys they name, so an error is blamed on the
// value that caused it.
class KeyOrigins {
 public:
  explicit KeyOrigins(std::string source) : source_(std::move(source)) {}

  void record_file(const toml::table& t, const std::string& prefix = "") {
    for (const auto& [k, v] : t) {
      const std::string key = prefix + std::string(k.str());
      origin_[key] = source_;
      if (const toml::table* sub = v.as_table()) record_file(*sub, key + ".");
    }
  }
  // path: the key as applied (a pair in the file's order); existing parents keep theirs.
  void record_set(const std::vector<std::string>& path, const std::string& assignment) {
    std::string key;
    for (std::size_t k = 0; k < path.size(); ++k) {
      key += (k ? "." : "") + path[k];
      if (k + 1 == path.size() || !origin_.count(key))
        origin_[key] = "command line (--set " + assignment + ")";
    }
  }
  // "ORIGIN: msg" for the origins of the keys the message quotes ('a.b'), in order;
  // the source when it quotes none that anybody gave.
  std::string attribute(const std::string& msg) const {
    std::vector<std::string> found;
    for (auto open = msg.find('\''); open != std::string::npos;) {
      const auto close = msg.find('\'', open + 1);
      if (close == std::string::npos) break;
      const std::string o = of(msg.substr(open + 1, close - open - 1));
      if (!o.empty() && std::find(found.begin(), found.end(), o) == found.end()) found.push_back(o);
      open = msg.find('\'', close + 1);
    }
    if (found.empty()) return source_ + ": " + msg;
    std::string who;
    for (const auto& o : found) who += (who.empty() ? "" : " and ") + o;
    return who + ": " + msg;
  }

 private:
  std::string source_;
  std::map<std::string, std::string> origin_;

  // The key's origin, or its nearest given table's (a required key missing from a table);
  // "" for a default. A pair may be named in either order.
  std::string of(const std::string& key) const {
    for (std::string k = key; !k.empty();) {
      if (auto it = origin_.find(k); it != origin_.end()) return it->second;
      if (auto it = origin_.find(swap_pair(k)); it != origin_.end()) return it->second;
      const auto dot = k.rfind('.');
      k = dot == std::string::npos ? "" : k.substr(0, dot);
    }
    return "";
  }
  static std::string swap_pair(const std::string& key) {
    const auto parts = split_dots(key);
    if (parts.size() < 2 || parts[0] != "pairs") return key;
    const auto dash = parts[1].find('-');
    if (dash == std::string::npos) return key;
    std::string k = "pairs." + parts[1].substr(dash + 1) + "-" + parts[1].substr(0, dash);
    for (std::size_t i = 2; i < parts.size(); ++i) k += "." + parts[i];
    return k;
  }
};

// Applies "a.b.c=value" to the table. A pair named in the other order than in the file
// ("steel-pellet" for "pellet-steel") updates the existing pair.
void apply_override(toml::table& root, const std::string& assignment, KeyOrigins& origins) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "' must have the form key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  std::vector<std::string> path = split_dots(key);
  for (const auto& p : path)
    if (p.empty()) throw InputError("--set '" + assignment + "': empty part in the key");
  if (path.size() >= 2 && path[0] == "pairs") {
    const auto dash = path[1].find('-');
    if (dash != std::string::npos) {
      const std::string swapped = path[1].substr(dash + 1) + "-" + path[1].substr(0, dash);
      const toml::table* pairs = root["pairs"].as_table();
      if (pairs && !pairs->contains(path[1]) && pairs->contains(swapped)) path[1] = swapped;
    }
  }
  // The value as TOML; anything that does not parse is taken as a bare string.
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", text}};
  }
  toml::table* t = &root;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    toml::node* n = t->get(path[k]);
    if (!n) {
      t->insert(path[k], toml::table{});
      n = t->get(path[k]);
    }
    if (!n->is_table())
      throw InputError("--set '" + assignment + "': '" + path[k] + "' is not a table");
    t = n->as_table();
  }
  t->insert_or_assign(path.back(), *parsed.get("v"));
  origins.record_set(path, assignment);
}

// A scenario file that sets nothing (empty, only a BOM, blanks or comments) is almost surely
// a wrong or truncated file; the defaults are not what its author meant.
void refuse_empty(const std::string& text, const std::string& what) {
  toml::table t;
  try {
    t = toml::parse(text, what);
  } catch (const toml::parse_error&) {
    return;  // parse_scenario reports it with line and column
  }
  if (t.empty())
    throw InputError("'" + what +
                     "' holds no keys (empty, or only comments); a scenario file "
                     "must set at least one key, e.g. name = \"custom\"");
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << source << ":" << e.source().begin.line << ":" << e.source().begin.column
      << ": TOML syntax error: " << e.description();
    throw InputError(m.str());
  }
  KeyOrigins origins(source);
  origins.record_file(root);
  for (const auto& o : overrides) apply_override(root, o, origins);
  try {
    Scenario s = from_table(root);
    validate_scenario(s);
    return s;
  } catch (const InputError& e) {
    throw InputError(origins.attribute(e.what()));
  }
}

Scenario load_scenario(const std::string& what, const std::vector<std::string>& overrides) {
  if (const std::string* text = find_preset(what))
    return parse_scenario(*text, "preset " + what, overrides);
  if (!std::filesystem::exists(what)) {
    std::string names;
    for (const auto& p : presets()) names += (names.empty() ? "" : ", ") + p.name;
    throw InputError("'" + what + "' is neither a preset (" + names + ") nor a readable file");
  }
  // A directory reads as empty and would run the defaults; so would a device or a pipe.
  if (!std::filesystem::is_regular_file(what))
    throw InputError("'" + what + "' is not a regular file; give a scenario .toml or a preset");
  std::ifstream in(what, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in && !in.eof()) throw InputError("cannot read '" + what + "'");
  refuse_empty(ss.str(), what);
  return parse_scenario(ss.str(), what, overrides);
}

nlohmann::json scenario_to_json(const Scenario& s) {
  nlohmann::json j;
  j["name"] = s.name;
  j["seed"] = s.seed;
  j["time_step"] = s.time_step > 0 ? nlohmann::json(s.time_step) : nlohmann::json("auto");
  j["time_step_fraction"] = s.time_step_fraction;
  for (const auto& m : s.materials)
    j["materials"][m.name] = {{"density", m.density},
                              {"youngs_modulus", m.youngs_modulus},
                              {"poisson_ratio", m.poisson_ratio}};
  for (const auto& p : s.pairs)
    j["pairs"][p.a + "-" + p.b] = {{"restitution", p.coefficients.restitution},
                                   {"mu_s", p.coefficients.mu_s},
                                   {"mu_r", p.coefficients.mu_r}};
  const ContactSpec& c = s.contact;
  j["contact"] = {{"normal", c.normal},
                  {"damping", c.damping},
                  {"tangential", c.tangential},
                  {"rolling", c.rolling},
                  {"limit_normal_force", c.limit_normal_force},
                  {"rolling_viscosity", c.rolling_viscosity}};
  const SampleSpec& a = s.sample;
  j["sample"] = {{"material", a.material},
                 {"count", a.count},
                 {"mass", a.mass},
                 {"distribution", a.distribution},
                 {"diameter", a.diameter},
                 {"diameter_min", a.diameter_min},
                 {"diameter_max", a.diameter_max},
                 {"diameter_mean", a.diameter_mean},
                 {"diameter_std", a.diameter_std}};
  const ContainerSpec& k = s.container;
  j["container"] = {
      {"kind", k.kind}, {"material", k.material}, {"wall_thickness", k.wall_thickness}};
  if (k.is_funnel()) {
    j["container"].update({{"top_diameter", k.top_diameter},
                           {"outlet_diameter", k.outlet_diameter},
                           {"cone_height", k.cone_height},
                           {"neck_height", k.neck_height},
                           {"outlet_gap", k.outlet_gap}});
  } else {
    j["container"].update({{"inner_diameter", k.inner_diameter}, {"height", k.height}});
  }
  j["base"] = {{"kind", s.base.kind},
               {"material", s.base.material},
               {"diameter", s.base.diameter},
               {"layer_thickness", s.base.layer_thickness},
               {"radius", s.base.radius > 0 ? nlohmann::json(s.base.radius) : "auto"}};
  const ProtocolSpec& p = s.protocol;
  j["protocol"] = {
      {"rest_detection", p.rest_detection},
      {"rest_speed", p.rest_speed},
      {"rest_energy_ratio", p.rest_energy_ratio},
      {"rest_hold", p.rest_hold},
      {"base_settle_time", p.base_settle_time},
      {"settle_time", p.settle_time},
      {"lift_speed", p.lift_speed},
      {"lift_distance", p.lift_distance > 0 ? nlohmann::json(p.lift_distance) : "auto"},
      {"lift_margin", p.lift_margin},
      {"lift_max_time", p.lift_max_time},
      {"final_time", p.final_time}};
  j["measure"] = {{"slab_half_width", s.measure.slab_half_width},
                  {"bin_width", s.measure.bin_width},
                  {"band_low", s.measure.band_low},
                  {"band_high", s.measure.band_high},
                  {"diagonals", s.measure.diagonals}};
  j["output"] = {{"vtk", s.output.vtk}, {"vtk_interval", s.output.vtk_interval}};
  return j;
}

}  // namespace repose
