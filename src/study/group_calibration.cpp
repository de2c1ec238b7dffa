// Calibrating groups (see group_calibration.hpp).
#include "study/group_calibration.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace repose {
namespace fs = std::filesystem;

const std::vector<RuleBPair>& rule_b_pairs() {
  static const std::vector<RuleBPair> pairs = {
      {"pellet", "P-P", "P-Steel"}, {"sinter", "S-S", "S-Steel"}, {"coke", "C-C", "C-Steel"}};
  return pairs;
}

std::vector<GroupCalibration> calibrate_groups(const std::vector<GroupCalibrationRequest>& requests,
                                               const CalibrationProgress& progress) {
  const std::size_t n = requests.size();
  auto index_of = [&](const char* name) {
    for (std::size_t k = 0; k < n; ++k)
      if (requests[k].record.group == name) return k;
    return n;
  };
  // A particle-steel group runs after its particle-particle group, whose choice bounds it
  // (rule (b) while choosing): each steel group whose partner is asked for goes last.
  std::vector<std::size_t> order, steel_after;
  std::vector<std::size_t> partner(n, n);
  for (const RuleBPair& pair : rule_b_pairs()) {
    const std::size_t p = index_of(pair.particle), st = index_of(pair.steel);
    if (p < n && st < n) partner[st] = p;
  }
  for (std::size_t k = 0; k < n; ++k) (partner[k] < n ? steel_after : order).push_back(k);
  order.insert(order.end(), steel_after.begin(), steel_after.end());

  std::vector<GroupCalibration> groups(n);
  std::vector<double> seconds(n, 0.0);
  for (std::size_t k : order) {
    const GroupCalibrationRequest& r = requests[k];
    const auto start = std::chrono::steady_clock::now();
    GroupCalibration& g = groups[k];
    g.request = r;
    if (progress)
      progress(r.record.group + ": " +
               (r.sweep ? "from the sweep " + r.sweep->dir : std::string("adaptive design")));
    if (r.sweep) {
      g.request.record.mode = "sweep";
      g.request.record.source = r.sweep->dir;
      g.outcome = analyse_sweep_runs(r.sweep->cases, r.sweep->jobs, r.settings);
    } else {
      g.request.record.mode = "adaptive";
      g.request.record.source = (fs::path(r.dir) / "cases").string();
      CalibrationSettings settings = r.settings;
      if (partner[k] < n)
        if (const Candidate* c = groups[partner[k]].outcome.analysis.choice())
          settings.below_particle_pair = FrictionPoint{c->mu_s, c->mu_r};
      g.outcome = calibrate_adaptively(r.base, settings, r.dir, progress);
    }
    seconds[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  auto find = [&](const char* name) -> GroupCalibration* {
    const std::size_t k = index_of(name);
    return k < n ? &groups[k] : nullptr;
  };
  for (const RuleBPair& pair : rule_b_pairs()) {
    GroupCalibration* p = find(pair.particle);
    GroupCalibration* s = find(pair.steel);
    if (!p || !s) continue;
    // The marks the steel group's design chose by are against the particle group's choice
    // alone: the rule across the two groups starts without them.
    for (GroupCalibration* g : {p, s})
      for (Candidate& c : g->outcome.analysis.candidates) c.rule_b.reset();
    const bool passed = apply_particle_steel_rule(p->outcome.analysis, s->outcome.analysis);
    p->rule_b = s->rule_b = passed;
    p->rule_b_partner = pair.steel;
    s->rule_b_partner = pair.particle;
  }
  for (std::size_t k = 0; k < groups.size(); ++k) {
    GroupCalibration& g = groups[k];
    const auto start = std::chrono::steady_clock::now();
    const Candidate* c = g.outcome.analysis.choice();
    const std::optional<Verification>& v = g.outcome.verification;
    if (c && (!v || !same_pair(v->mu_s, v->mu_r, c->mu_s, c->mu_r))) {
      const std::string dir =
          (fs::path(g.request.dir) / (g.request.sweep ? "verification" : "cases")).string();
      if (progress)
        progress(g.request.record.group + ": verifying mu_s " + std::to_string(c->mu_s) +
                 ", mu_r " + std::to_string(c->mu_r) + " with " +
                 std::to_string(g.request.settings.verification_replicates) +
                 " fresh replicates first");
      const bool design_verified = v.has_value();
      g.outcome.verification =
          run_verification(g.request.base, c->mu_s, c->mu_r, g.request.settings, dir, progress);
      // Counted by the runs the design did not make (a pair it verified is among them), so
      // that the count is the same when the calibration is run again.
      const int added = runs_outside(g.outcome.verification->folders, g.outcome.run_folders);
      g.outcome.simulations += added;
      if (!g.request.sweep)
        g.outcome.warnings.push_back(
            std::string(design_verified
                            ? "rule b moved the choice off the pair the adaptive design verified"
                            : "the adaptive design ended without a verified choice") +
            ": its verification adds " + std::to_string(added) + " runs beyond the budget");
      g.outcome.runs = merged_data(g.outcome.runs, g.outcome.verification->data);
    }
    // The verification's runs join the surface (the candidates stay as chosen).
    if (g.outcome.verification && !g.outcome.runs.angle.empty())
      refit_surface(g.outcome.analysis, g.outcome.runs);
    if (!c)
      g.outcome.warnings.push_back(g.outcome.analysis.region.empty()
                                       ? "no pair of the box is consistent with the target: "
                                         "nothing to verify"
                                       : "no candidate passes the rules: nothing to verify");
    const std::optional<Verification>& final_check = g.outcome.verification;
    if (c && final_check && !final_check->within_tolerance)
      g.outcome.warnings.push_back(
          g.request.sweep ? "the verification's 95 % interval is not within the tolerance"
                          : "the budget was spent before a verification came within the "
                            "tolerance");
    seconds[k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    g.request.record.wall_seconds = seconds[k];
    g.json = calibration_to_json(g.outcome, g.request.record);
    if (g.rule_b) g.json["rule_b"] = {{"partner", g.rule_b_partner}, {"passed", *g.rule_b}};
  }
  return groups;
}

nlohmann::json groups_json(const std::vector<GroupCalibration>& groups, double wall_seconds) {
  nlohmann::json j;
  j["groups"] = nlohmann::json::array();
  int simulations = 0;
  for (const GroupCalibration& g : groups) {
    j["groups"].push_back(g.json);
    simulations += g.outcome.simulations;
  }
  j["rule_b"] = nlohmann::json::array();
  for (const RuleBPair& pair : rule_b_pairs())
    for (const GroupCalibration& g : groups)
      if (g.request.record.group == pair.particle && g.rule_b)
        j["rule_b"].push_back({{"material", pair.material},
                               {"particle", pair.particle},
                               {"steel", pair.steel},
                               {"passed", *g.rule_b}});
  j["simulations"] = simulations;
  j["wall_seconds"] = wall_seconds;
  return j;
}

}  // namespace repose
