// JSON and CSV of a finished pile test.
#include "io/result_files.hpp"

#include <sstream>

#include "io/json_number.hpp"
#include "io/number_text.hpp"
#include "io/scenario_toml.hpp"
#include "measure/measurement_json.hpp"

namespace repose {
nlohmann::json result_to_json(const PileResult& r, int threads) {
  nlohmann::json j = measurement_to_json(r.measurement, r.measurement_options);
  j["scenario"] = scenario_to_json(r.scenario);
  j["pile"]["settled_height"] = json_number(r.settled_height);
  j["particles"] = r.particles;
  j["base_particles"] = r.base_particles;
  j["steps"] = r.steps;
  j["time_step"] = r.time_step;
  j["simulated_seconds"] = r.simulated_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["particle_steps_per_second"] = r.particle_steps_per_second;
  j["threads"] = threads;
  j["max_overlap_ratio"] = r.max_overlap_ratio;
  j["neighbour_builds"] = r.neighbour_builds;
  j["phases"] = nlohmann::json::array();
  for (const auto& p : r.phases)
    j["phases"].push_back({{"name", p.name},
                           {"simulated_seconds", p.simulated_seconds},
                           {"wall_seconds", p.wall_seconds},
                           {"steps", p.steps},
                           {"particles", p.particles},
                           {"at_rest", p.at_rest},
                           {"reused", p.reused}});
  j["warnings"] = r.warnings;  // the measurement's warnings are among them
  j["version"] = "0.1.0";
  return j;
}

std::string final_csv(const PileResult& r) {
  const Particles& p = r.final_state;
  std::string out = "id,x,y,z,radius,material,frozen\n";
  out.reserve(out.size() + 96 * p.size());
  // Rows in id order (the engine may have reordered them), so files compare line by line.
  std::vector<int> row_of_id(p.size());
  for (int i = 0; i < p.size(); ++i) row_of_id[p.id[i]] = i;
  for (int i : row_of_id) {
    out += std::to_string(p.id[i]);
    for (double v : {p.position[i].x, p.position[i].y, p.position[i].z, p.radius[i]}) {
      out += ',';
      append_number(out, v);
    }
    out += ',';
    out += r.material_names.at(p.material[i]);
    out += p.frozen[i] ? ",1\n" : ",0\n";
  }
  return out;
}

}  // namespace repose
