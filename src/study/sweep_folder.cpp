// A sweep read back from its folder (see sweep_folder.hpp).
#include "study/sweep_folder.hpp"

#include <filesystem>

#include "dem/errors.hpp"
#include "io/json_file.hpp"
#include "io/scenario_toml.hpp"
#include "pile/presets.hpp"

namespace repose {
namespace fs = std::filesystem;

namespace {

// The scenario of a sweep.json without a resolved scenario, rebuilt from its name and
// overrides as they resolve now; a failure names the folder and, for a relative path, the
// directory it was looked for in.
Scenario scenario_by_name(const std::string& name, const std::vector<std::string>& overrides,
                          const std::string& dir, const std::string& flag) {
  try {
    return load_scenario(name, overrides);
  } catch (const InputError& e) {
    std::string where;
    if (find_preset(name) == nullptr && fs::path(name).is_relative())
      where = "; '" + name + "' is a relative path, resolved against the current directory " +
              fs::current_path().string() +
              ": run the command from the directory the sweep was run from";
    throw InputError(flag + " " + dir + ": sweep.json holds no resolved scenario, and its " +
                     "scenario '" + name + "' cannot be read by its name (" + e.what() + ")" +
                     where);
  }
}

}  // namespace

SweepFolder load_sweep_folder(const std::string& dir, const std::string& flag) {
  const fs::path file = fs::path(dir) / "sweep.json";
  if (!fs::exists(file))
    throw InputError(flag + " " + dir + ": no sweep.json (not a sweep folder)");
  SweepFolder f;
  f.dir = dir;
  f.definition = read_json(file.string());
  const nlohmann::json& d = f.definition;
  try {
    const std::string name = d.at("scenario").get<std::string>();
    const auto overrides = d.at("set").get<std::vector<std::string>>();
    if (d.contains("resolved_scenario")) {
      try {
        f.base = scenario_from_json(d["resolved_scenario"], file.string() + " resolved_scenario");
      } catch (const InputError& e) {
        throw InputError(flag + " " + dir + ": the scenario the sweep ran cannot be read (" +
                         e.what() + "); was the folder written by another version of repose?");
      }
    } else {
      f.base = scenario_by_name(name, overrides, dir, flag);
      f.warning = file.string() + " predates the record of the resolved scenario: its scenario '" +
                  name + "' (with its --set options) is read as it resolves now, which differs " +
                  "from what the sweep ran if that preset or file has changed since";
    }
    for (const auto& v : d.at("vary"))
      f.axes.push_back({v.at("key").get<std::string>(), v.at("from").get<double>(),
                        v.at("to").get<double>(), v.at("step").get<double>()});
    f.cases = sweep_cases(f.base, f.axes);
    f.jobs = sweep_jobs(dir, f.cases, d.at("replicates").get<int>(),
                        d.at("first_seed").get<std::uint64_t>());
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string() +
                     ": not a sweep definition (needs scenario, set, vary, "
                     "replicates and first_seed)");
  }
  return f;
}

}  // namespace repose
