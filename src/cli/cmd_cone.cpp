// `repose cone`: a rough cone of known slope draped with a scenario's sample material
// (scenes/draped_cone.hpp), measured by every estimator; writes final.csv (the cone's grains
// frozen), cone.json and profile.csv into a new folder. `repose measure DIR/final.csv
// --keep-frozen --base-z 0 --axis 0,0` measures the same pile again.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/arg_parsing.hpp"
#include "cli/commands.hpp"
#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/json_number.hpp"
#include "io/result_files.hpp"
#include "io/scenario_toml.hpp"
#include "io/staged_folder.hpp"
#include "measure/measurement_json.hpp"
#include "scenes/draped_cone.hpp"

namespace repose::cli {
namespace {

struct ConeArgs {
  std::string scenario = "P-Steel";
  std::vector<std::string> overrides;
  std::optional<std::string> out;
  DrapedConeOptions cone;
};

nlohmann::json estimators_json(const EstimatorAngles& a, double truth) {
  nlohmann::json j = nlohmann::json::object();
  const std::pair<const char*, double> rows[] = {{"profile", a.profile},
                                                 {"four_directions", a.four},
                                                 {"surface_fit", a.surface},
                                                 {"silhouettes_line", a.silhouettes},
                                                 {"bell_inflection", a.bell}};
  for (const auto& [name, v] : rows)
    j[name] = {{"angle", json_number(v)}, {"error", json_number(v - truth)}};
  return j;
}

void run_cone(const ConeArgs& a) {
  const std::string out = a.out.value_or(default_output_folder("cone"));
  checked_output_folder(out, "--out");
  if (const std::string problem = draped_cone_problem(a.cone); !problem.empty())
    throw InputError("repose cone: " + problem);
  const Scenario s = load_scenario(a.scenario, a.overrides);
  const DrapedConeResult c = simulate_draped_cone(s, a.cone);
  const PileResult& r = c.pile;
  const EstimatorAngles& e = c.angles;
  std::printf(
      "cone %.2f deg (%s, seed %llu): %d glued + %d poured grains, %.3f s simulated in %.1f s "
      "wall%s\n",
      c.true_angle_deg, s.name.c_str(), static_cast<unsigned long long>(a.cone.seed),
      c.cone_particles, c.drape_particles, r.simulated_seconds, r.wall_seconds,
      r.phases.empty() || r.phases.back().at_rest ? "" : " (not at rest)");
  std::printf(
      "profile %.2f, four directions %.2f, surface fit %.2f, silhouettes %.2f, bell %.2f deg; "
      "pile height %.4f m\n",
      e.profile, e.four, e.surface, e.silhouettes, e.bell, r.measurement.height);
  std::printf("poured layer: slope %.2f deg, %.2f d deep near the top and %.2f d at the foot\n",
              c.drape.angle_deg, c.drape.depth_top / r.measurement.mean_diameter,
              c.drape.depth_foot / r.measurement.mean_diameter);
  for (const auto& w : r.warnings) std::printf("warning: %s\n", w.c_str());

  nlohmann::json j;
  j["true_angle"] = c.true_angle_deg;
  j["scenario"] = s.name;
  j["seed"] = a.cone.seed;
  j["cone_height_d"] = a.cone.cone_height;
  j["drape_depth_d"] = a.cone.drape_depth;
  j["cone_particles"] = c.cone_particles;
  j["drape_particles"] = c.drape_particles;
  j["foot_radius"] = c.foot_radius;
  j["drape"] = {{"angle", json_number(c.drape.angle_deg)},
                {"depth_top", json_number(c.drape.depth_top)},
                {"depth_foot", json_number(c.drape.depth_foot)}};
  j["rolling"] = s.contact.rolling;
  j["at_rest"] = !r.phases.empty() && r.phases.back().at_rest;
  j["simulated_seconds"] = r.simulated_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["estimators"] = estimators_json(e, c.true_angle_deg);
  j["measurement"] = measurement_to_json(r.measurement, r.measurement_options);
  j["image"] = r.silhouettes.empty() ? nlohmann::json{{"error", r.silhouette_error}}
                                     : silhouettes_to_json(r.silhouettes);
  j["warnings"] = r.warnings;

  StagedFolder folder(out, "--out");
  write_file_atomically(folder.file("final.csv"), final_csv(r));
  write_file_atomically(folder.file("cone.json"), j.dump(2) + "\n");
  write_file_atomically(folder.file("profile.csv"), profile_csv(r.measurement));
  folder.commit();
  std::printf("wrote %s/final.csv, cone.json and profile.csv\n", folder.final_path().c_str());
}

}  // namespace

void register_cone(CLI::App& app) {
  auto a = std::make_shared<ConeArgs>();
  CLI::App* c = app.add_subcommand(
      "cone", "A rough cone of known slope draped with a sample material, measured (a check)");
  c->add_option("scenario", a->scenario,
                "preset or .toml whose materials, pairs, contact model and sample are poured")
      ->capture_default_str();
  c->add_option("--set", a->overrides, "override a scenario key, e.g. contact.rolling=edem_rvd")
      ->allow_extra_args(false);
  c->add_option("--angle", a->cone.angle_deg, "the cone's slope in degrees, (0, 60)")
      ->capture_default_str();
  c->add_option("--cone-height", a->cone.cone_height,
                "the apex grain's top above the plate, in sample diameters")
      ->capture_default_str();
  c->add_option("--drape", a->cone.drape_depth, "the poured layer's depth, in sample diameters")
      ->capture_default_str();
  c->add_option("--max-time", a->cone.max_time, "longest pour (s) before rest")
      ->capture_default_str();
  c->add_option("--seed", a->cone.seed, "random seed of the cone's rings and the poured grains")
      ->capture_default_str();
  c->add_option("--threads", a->cone.threads, "OpenMP threads")->capture_default_str();
  c->add_option("--out", a->out, "new folder (default runs/cone-<time>)");
  c->callback([a]() { run_cone(*a); });
}

}  // namespace repose::cli
