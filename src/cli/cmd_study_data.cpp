// `repose study-data`: the study's groups, materials and pairs (docs/study.md), as the
// markdown tables of that page or as JSON for scripts.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "study/study_data.hpp"

namespace repose::cli {
namespace {

nlohmann::json study_json() {
  nlohmann::json j;
  for (const auto& g : study::groups())
    j["groups"][g.name] = {{"pile", g.pile},
                           {"base", g.base},
                           {"varied_pair", g.varied_a + "-" + g.varied_b},
                           {"lab_angle", g.lab_angle},
                           {"lab_relative_std", g.lab_relative_std}};
  for (const auto& m : study::materials())
    j["materials"][m.material.name] = {{"diameter", m.diameter},
                                       {"density", m.material.density},
                                       {"youngs_modulus", m.material.youngs_modulus},
                                       {"poisson_ratio", m.material.poisson_ratio}};
  for (const auto& p : study::pairs())
    j["pairs"][p.a + "-" + p.b] = {{"restitution", p.coefficients.restitution},
                                   {"mu_s", p.coefficients.mu_s},
                                   {"mu_r", p.coefficients.mu_r},
                                   {"varied_only", p.varied_only}};
  j["protocol"] = {{"time_step", study::kTimeStep},
                   {"lift_speed", study::kLiftSpeed},
                   {"rolling", study::kRollingModel}};
  return j;
}

// Both flags live as long as the callback that holds them: CLI11 writes into them while it
// parses, after register_study_data has returned.
struct StudyDataArgs {
  bool json = false, markdown = false;
};

}  // namespace

void register_study_data(CLI::App& app) {
  auto a = std::make_shared<StudyDataArgs>();
  CLI::App* c = app.add_subcommand(
      "study-data", "Print the study's groups, lab angles, materials and pairs (docs/study.md)");
  CLI::Option* md =
      c->add_flag("--markdown", a->markdown, "as the markdown tables of docs/study.md (default)");
  c->add_flag("--json", a->json, "as JSON (groups, materials, pairs, protocol)")->excludes(md);
  c->callback([a]() {
    if (a->json)
      std::printf("%s\n", study_json().dump(2).c_str());
    else
      std::fputs(study::markdown_tables().c_str(), stdout);
  });
}

}  // namespace repose::cli
