// repose.Scenario, repose.presets() and repose.keys() (see py_scenario.hpp).
#include <pybind11/stl.h>

#include <filesystem>

#include "dem/errors.hpp"
#include "io/number_text.hpp"
#include "pile/presets.hpp"
#include "pile/scenario_keys.hpp"
#include "python/bindings.hpp"
#include "python/json_python.hpp"
#include "python/py_scenario.hpp"
#include "study/sweep_definition.hpp"

namespace repose::python {
namespace {

std::string preset_list() {
  std::string s;
  for (const Preset& p : presets()) s += (s.empty() ? "" : ", ") + std::string(p.name);
  return s;
}

PyScenario named(const std::string& what) {
  PyScenario s;
  s.given = what;
  s.named = true;
  s.source = read_scenario_source(what);
  s.parse();
  return s;
}

PyScenario from_text(const std::string& text, const std::string& source) {
  PyScenario s;
  s.given = source;
  s.source = {text, source};
  s.parse();
  return s;
}

// A Python value as the text of `--set key=value`.
std::string value_text(const py::handle& v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v);
  if (py::isinstance<py::str>(v)) {
    std::string q = "\"";
    for (char c : v.cast<std::string>()) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  }
  if (py::isinstance<py::float_>(v) || py::hasattr(v, "__float__")) {
    std::string t;
    append_number(t, v.cast<double>());
    return t;
  }
  throw InputError("--set " + key + ": expected a number, true/false or a string, got " +
                   std::string(py::str(v.get_type().attr("__name__"))));
}

// One more override, as `--set` text: kept when the scenario still parses, else dropped and
// the error raised.
PyScenario& apply_override(PyScenario& s, const std::string& assignment) {
  s.overrides.push_back(assignment);
  try {
    s.parse();
  } catch (...) {
    s.overrides.pop_back();
    throw;
  }
  return s;
}

// The value of a dotted key in the scenario's JSON form.
py::object get_key(const PyScenario& s, const std::string& key) {
  const nlohmann::json j = scenario_to_json(s.parsed);
  const nlohmann::json* at = &j;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = key.find('.', from);
    const std::string part = key.substr(from, dot == std::string::npos ? dot : dot - from);
    if (!at->is_object() || !at->contains(part))
      throw InputError("unknown key '" + key + "' in " + s.source.source +
                       " (repose.keys() lists the keys)");
    at = &(*at)[part];
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  return to_python(*at);
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario",
                         "A lifting-cylinder test: a preset, a TOML file or text, plus overrides "
                         "set key by key (as `--set`), checked on every change.")
      .def_static(
          "preset",
          [](const std::string& name) {
            if (!find_preset(name))
              throw InputError("unknown preset '" + name + "'; the presets are " + preset_list());
            return named(name);
          },
          py::arg("name"), "One of the study's seven groups, e.g. 'P-Steel'.")
      .def_static(
          "from_toml",
          [](const py::object& path) { return named(py::str(path).cast<std::string>()); },
          py::arg("path"), "A scenario .toml file.")
      .def_static("from_text", &from_text, py::arg("text"), py::arg("source") = "<text>",
                  "TOML text; `source` names it in messages.")
      .def_static(
          "from_dict",
          [](const py::dict& d, const std::string& source) {
            return from_text(toml_text_of_tables(to_json(d, source), source), source);
          },
          py::arg("tables"), py::arg("source") = "<dict>",
          "Nested dicts as the TOML tables (what to_dict() returns reads back).")
      .def(
          "set",
          [](PyScenario& s, const std::string& key, const py::object& value) -> PyScenario& {
            return apply_override(s, key + "=" + value_text(value, key));
          },
          py::arg("key"), py::arg("value"), py::return_value_policy::reference_internal,
          "Sets a dotted key (e.g. 'pairs.pellet-steel.mu_s') as `--set key=value` does; returns "
          "the scenario.")
      .def("apply", &apply_override, py::arg("assignment"),
           py::return_value_policy::reference_internal,
           "Applies one `--set` option as its text, 'key=value' (e.g. from a script's own "
           "command line), read as the command line reads it; returns the scenario.")
      .def("get", &get_key, py::arg("key"), "The value of a dotted key.")
      .def(
          "check",
          [](const PyScenario& s) -> const PyScenario& {
            s.checked();
            return s;
          },
          py::return_value_policy::reference_internal,
          "Checks the rules between keys, as a run does; returns the scenario.")
      .def("copy", [](const PyScenario& s) { return s; })
      .def("__copy__", [](const PyScenario& s) { return s; })
      .def("__deepcopy__", [](const PyScenario& s, py::dict) { return s; })
      .def(
          "to_dict", [](const PyScenario& s) { return to_python(scenario_to_json(s.parsed)); },
          "Every key the scenario uses, as result.json's 'scenario' holds it.")
      .def_property_readonly("name", [](const PyScenario& s) { return s.parsed.name; })
      .def_property_readonly("seed", [](const PyScenario& s) { return s.parsed.seed; })
      .def_property_readonly(
          "varied_pair", [](const PyScenario& s) { return varied_pair_prefix(s.parsed); },
          "The pair a calibration varies: 'pairs.SAMPLE-BASE'.")
      .def_property_readonly("source", [](const PyScenario& s) { return s.given; })
      .def_property_readonly("text", [](const PyScenario& s) { return s.source.text; })
      .def_property_readonly("overrides", [](const PyScenario& s) { return s.overrides; })
      .def("__repr__", [](const PyScenario& s) {
        return "<repose.Scenario " + s.parsed.name + " from " + s.given + " with " +
               std::to_string(s.overrides.size()) + " override(s)>";
      });

  m.def(
      "presets",
      [] {
        std::vector<std::string> names;
        for (const Preset& p : presets()) names.emplace_back(p.name);
        return names;
      },
      "The names of the built-in presets.");
  m.def(
      "keys",
      [] {
        py::list keys;
        for (const ScenarioKey& k : scenario_keys()) {
          py::dict d;
          d["key"] = std::string(k.name);
          d["unit"] = std::string(k.unit);
          d["allowed"] = k.allowed();
          d["rule"] = std::string(k.rule);
          d["meaning"] = std::string(k.meaning);
          keys.append(d);
        }
        return keys;
      },
      "Every scenario key with its unit, allowed values and meaning (as `repose keys`).");
}

}  // namespace repose::python
