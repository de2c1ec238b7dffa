// One consistent set of pairs for several groups (see consistent_calibration.hpp).
#include "study/consistent_calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "dem/errors.hpp"
#include "io/number_text.hpp"
#include "io/scenario_toml.hpp"
#include "pile/scenario_keys.hpp"
#include "study/job_figures.hpp"

namespace repose {
namespace fs = std::filesystem;
namespace {

using Values = std::map<std::string, std::pair<double, double>>;  // "a-b" -> (mu_s, mu_r)

MaterialPair sorted_pair(const std::string& a, const std::string& b) {
  return a < b ? MaterialPair{a, b} : MaterialPair{b, a};
}

std::string pair_name(const MaterialPair& p) {
  return p.first + "-" + p.second;
}

// The pair a request calibrates: its key prefix is "pairs.<sample>-<other>".
MaterialPair own_pair(const GroupCalibrationRequest& r) {
  const std::string& sample = r.base.sample.material;
  const std::string rest = r.settings.pair.substr(std::string("pairs.").size());
  return sorted_pair(sample, rest.substr(sample.size() + 1));
}

// The values of the set's pairs that the group's test touches (its own left out), as the set
// has them, or as the scenario has them (`from_set` false).
Values other_pairs(const GroupCalibrationRequest& r, const MaterialPair& own, const PairSet& set,
                   bool from_set) {
  Values v;
  for (const MaterialPair& p : pairs_in_test(r.base)) {
    const auto in_set = set.find(p);
    if (p == own || in_set == set.end()) continue;
    if (from_set) {
      v[pair_name(p)] = {in_set->second.mu_s, in_set->second.mu_r};
    } else {
      const PairSpec* spec = r.base.find_pair(p.first, p.second);
      v[pair_name(p)] = {spec->coefficients.mu_s, spec->coefficients.mu_r};
    }
  }
  return v;
}

CalibrationData shifted(const CalibrationData& d, double by) {
  CalibrationData s = d;
  for (Observation& o : s.angle) o.value += by;
  return s;
}

std::string pass_line(int pass, const std::string& group, const char* what, double mu_s,
                      double mu_r) {
  char line[200];
  std::snprintf(line, sizeof line, "pass %d, %s: %s mu_s %.4f mu_r %.4f", pass, group.c_str(), what,
                mu_s, mu_r);
  return line;
}

// A group's folder for the runs under one set of its other pairs: named by the values, so
// that runs under other values are never taken for these.
fs::path set_folder(const std::string& group_dir, const Values& under) {
  std::string text;
  for (const auto& [pair, values] : under) {
    text += pair + ' ';
    append_number(text, values.first);
    text += ' ';
    append_number(text, values.second);
    text += ';';
  }
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  char name[32];
  std::snprintf(name, sizeof name, "set-%016llx", static_cast<unsigned long long>(h));
  return fs::path(group_dir) / name;
}

// The finished runs in a group's set folders.
int runs_in(const std::string& group_dir) {
  int n = 0;
  if (!fs::exists(group_dir)) return 0;
  for (const auto& d : fs::directory_iterator(group_dir))
    if (d.is_directory() && d.path().filename().string().rfind("set-", 0) == 0)
      n += finished_jobs_under(d.path().string());
  return n;
}

// For a particle-steel group, the set's particle-particle pair of its material (rule (b)).
std::optional<FrictionPoint> particle_pair_of(const GroupCalibrationRequest& r,
                                              const PairSet& set) {
  for (const RuleBPair& rule : rule_b_pairs())
    if (r.record.group == rule.steel)
      for (const auto& [pair, entry] : set)
        if (entry.group == rule.particle) return FrictionPoint{entry.mu_s, entry.mu_r};
  return std::nullopt;
}

ConsistentStep step_of(int pass, const std::string& group, const char* action) {
  ConsistentStep s;
  s.pass = pass;
  s.group = group;
  s.action = action;
  return s;
}

}  // namespace

std::vector<MaterialPair> pairs_in_test(const Scenario& s) {
  std::vector<MaterialPair> pairs;
  for (const PairSpec& p : s.pairs)
    if (s.in_test(p.a) && s.in_test(p.b)) pairs.push_back(sorted_pair(p.a, p.b));
  return pairs;
}

Scenario with_pair_set(const Scenario& s, const PairSet& set, const MaterialPair& own) {
  Scenario out = s;
  for (const PairSpec& p : s.pairs) {
    const MaterialPair key = sorted_pair(p.a, p.b);
    const auto in_set = set.find(key);
    if (key == own || in_set == set.end()) continue;
    const std::string prefix = "pairs." + p.a + "-" + p.b;
    set_scenario_number(out, prefix + ".mu_s", in_set->second.mu_s);
    set_scenario_number(out, prefix + ".mu_r", in_set->second.mu_r);
  }
  return out;
}

std::vector<std::size_t> dependence_order(const std::vector<GroupCalibrationRequest>& requests) {
  std::vector<MaterialPair> own;
  for (const GroupCalibrationRequest& r : requests) own.push_back(own_pair(r));
  auto touched = [&](std::size_t k) {
    int n = 0;
    for (const MaterialPair& p : pairs_in_test(requests[k].base))
      if (p != own[k] && std::find(own.begin(), own.end(), p) != own.end()) ++n;
    return n;
  };
  auto key = [&](std::size_t k) {
    const bool pile_pair = own[k].first == own[k].second;
    return std::make_pair(pile_pair ? 0 : 1, touched(k));
  };
  std::vector<std::size_t> order(requests.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  return order;
}

std::vector<std::size_t> later_pass_order(const std::vector<GroupCalibrationRequest>& requests) {
  std::vector<std::size_t> order = dependence_order(requests);
  std::stable_partition(order.begin(), order.end(), [&](std::size_t k) {
    const MaterialPair own = own_pair(requests[k]);
    return own.first != own.second;
  });
  return order;
}

ConsistentCalibration calibrate_consistently(const std::vector<GroupCalibrationRequest>& requests,
                                             const ConsistentSettings& settings,
                                             const CalibrationProgress& progress) {
  if (requests.size() < 2) throw InputError("a consistent calibration needs two groups or more");
  ConsistentCalibration out;
  const std::size_t n = requests.size();
  std::vector<MaterialPair> own;
  for (const GroupCalibrationRequest& r : requests) own.push_back(own_pair(r));
  std::vector<double> seconds(n, 0.0);
  auto clock = [] { return std::chrono::steady_clock::now(); };
  auto since = [](auto start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  if (progress) progress("pass 1: each group with the other pairs at its scenario's values");
  out.groups = calibrate_groups(requests, progress);
  out.group_by_group = out.groups;
  // The first pass's warnings stay in its record; the final state gathers its own.
  for (GroupCalibration& g : out.groups) g.outcome.warnings.clear();
  out.passes = 1;
  for (std::size_t k = 0; k < n; ++k) {
    seconds[k] = out.groups[k].request.record.wall_seconds;
    if (const Candidate* c = out.groups[k].outcome.analysis.choice())
      out.set[own[k]] = {out.groups[k].request.record.group, out.groups[k].request.settings.pair,
                         c->mu_s, c->mu_r};
  }
  // The other pairs each group's current verification ran with.
  std::vector<Values> under(n);
  for (std::size_t k = 0; k < n; ++k) {
    under[k] = other_pairs(requests[k], own[k], out.set, false);
    const GroupCalibration& g = out.groups[k];
    ConsistentStep step = step_of(1, g.request.record.group, "calibrated");
    if (const Candidate* c = g.outcome.analysis.choice()) step.mu_s = c->mu_s, step.mu_r = c->mu_r;
    if (g.outcome.verification) {
      step.angle = g.outcome.verification->angle;
      step.within_tolerance = g.outcome.verification->within_tolerance;
    }
    step.simulations = g.outcome.simulations;
    step.under = under[k];
    out.steps.push_back(step);
  }
  auto verified_under_set = [&](std::size_t k) {
    const GroupCalibration& g = out.groups[k];
    const Candidate* c = g.outcome.analysis.choice();
    const std::optional<Verification>& v = g.outcome.verification;
    return c && v && same_pair(v->mu_s, v->mu_r, c->mu_s, c->mu_r) &&
           under[k] == other_pairs(requests[k], own[k], out.set, true);
  };
  auto holds = [&](std::size_t k) {
    return verified_under_set(k) && out.groups[k].outcome.verification->within_tolerance;
  };
  auto all_hold = [&] {
    for (std::size_t k = 0; k < n; ++k)
      if (!holds(k)) return false;  // a group without a choice does not hold either
    return true;
  };
  auto set_choice = [&](std::size_t k) {
    const Candidate* c = out.groups[k].outcome.analysis.choice();
    if (!c) return false;
    SetEntry& e = out.set[own[k]];
    const bool moved = !same_pair(e.mu_s, e.mu_r, c->mu_s, c->mu_r);
    e = {out.groups[k].request.record.group, out.groups[k].request.settings.pair, c->mu_s, c->mu_r};
    return moved;
  };
  const int correction_budget = settings.correction_budget > 0
                                    ? settings.correction_budget
                                    : 2 * requests.front().settings.verification_replicates +
                                          2 * requests.front().settings.design_batch;

  const std::vector<std::size_t> order = later_pass_order(requests);
  for (int pass = 2; pass <= settings.max_passes; ++pass) {
    if (all_hold()) {
      out.stopped = "every group's verification under the set holds";
      break;
    }
    out.passes = pass;
    if (progress) progress("pass " + std::to_string(pass) + ": each group with the set");
    bool moved = false;
    for (std::size_t k : order) {
      const auto start = clock();
      GroupCalibration& g = out.groups[k];
      const Candidate* c = g.outcome.analysis.choice();
      if (!c || holds(k)) continue;
      const double mu_s = c->mu_s, mu_r = c->mu_r;
      const double predicted = c->angle.mean;
      const Scenario scenario = with_pair_set(requests[k].base, out.set, own[k]);
      const Values now = other_pairs(requests[k], own[k], out.set, true);
      const fs::path dir = set_folder(g.request.dir, now);
      CalibrationSettings s = g.request.settings;
      s.earlier_stages.clear();
      ConsistentStep step = step_of(pass, g.request.record.group, "verified");
      step.under = now;
      // A verification of the choice under this very set (it missed) is not run again: its
      // runs are already on this set's scale and in the group's data.
      CalibrationData runs = g.outcome.runs;
      if (!verified_under_set(k)) {
        if (progress) progress(pass_line(pass, g.request.record.group, "verifying", mu_s, mu_r));
        const Verification v =
            run_verification(scenario, mu_s, mu_r, s, (dir / "verification").string(), progress);
        if (progress) {
          char line[240];
          std::snprintf(line, sizeof line,
                        "pass %d, %s: %.2f +- %.2f deg (95 %%) under the set against %.2f: %s",
                        pass, g.request.record.group.c_str(), v.angle.mean,
                        v.angle.ci95_high - v.angle.mean, s.target.angle,
                        v.within_tolerance ? "holds" : "misses, choosing again");
          progress(line);
        }
        step.simulations = v.runs();
        under[k] = now;
        // The group's runs on this set's scale: shifted by what the set moved the angle at
        // the choice (the surface's prediction there against the fresh replicates' mean).
        const double prediction =
            runs.angle.size() >= 4 ? ResponseSurface(runs.angle, s.box, "angle", kAngleNoisePrior)
                                         .predict(mu_s, mu_r)
                                         .mean
                                   : predicted;
        step.shift = v.angle.mean - prediction;
        runs = merged_data(shifted(runs, step.shift), v.data);
        g.outcome.verification = v;
      }
      if (g.outcome.verification->within_tolerance) {
        g.outcome.runs = runs;
        refit_surface(g.outcome.analysis, runs);
      } else {
        step.action = "chose again";
        s.budget = correction_budget;
        // Rule (b) while choosing, against the particle-particle pair of the set.
        if (const std::optional<FrictionPoint> p = particle_pair_of(requests[k], out.set))
          s.below_particle_pair = p;
        const CalibrationOutcome o = calibrate_adaptively(scenario, s, dir.string(), progress,
                                                          DesignPrior{runs, {{mu_s, mu_r}}});
        g.outcome.analysis = o.analysis;
        g.outcome.runs = o.runs;
        g.outcome.ended = o.ended;
        step.simulations += o.simulations;
        // The design's verification, else the one of the old choice stays.
        if (o.verification) g.outcome.verification = o.verification;
        if (!o.analysis.choice()) {
          char line[160];
          std::snprintf(line, sizeof line,
                        "pass %d: no candidate under the set; the set keeps mu_s %.4f, mu_r %.4f",
                        pass, mu_s, mu_r);
          g.outcome.warnings.push_back(line);
        }
        moved = set_choice(k) || moved;
      }
      if (const Candidate* chosen = g.outcome.analysis.choice())
        step.mu_s = chosen->mu_s, step.mu_r = chosen->mu_r;
      step.angle = g.outcome.verification->angle;
      step.within_tolerance = g.outcome.verification->within_tolerance;
      out.steps.push_back(step);
      seconds[k] += since(start);
    }
    // Rule (b) between each material's particle-particle and particle-steel groups, recorded
    // on the surfaces under the set; the steel groups' designs preferred it already.
    for (const RuleBPair& rule : rule_b_pairs()) {
      std::size_t p = n, st = n;
      for (std::size_t k = 0; k < n; ++k) {
        if (requests[k].record.group == rule.particle) p = k;
        if (requests[k].record.group == rule.steel) st = k;
      }
      if (p == n || st == n) continue;
      const bool passed =
          mark_particle_steel_rule(out.groups[p].outcome.analysis, out.groups[st].outcome.analysis);
      out.groups[p].rule_b = out.groups[st].rule_b = passed;
    }
    if (!moved) {
      out.stopped = "no pair moved in pass " + std::to_string(pass);
      break;
    }
  }
  if (out.stopped.empty())
    out.stopped = all_hold() ? "every group's verification under the set holds"
                             : "the last pass (" + std::to_string(settings.max_passes) +
                                   ") ended with pairs still moving";

  // Every reported verification is of the final set.
  for (std::size_t k : order) {
    GroupCalibration& g = out.groups[k];
    const Candidate* c = g.outcome.analysis.choice();
    if (!c || verified_under_set(k)) continue;
    const auto start = clock();
    if (progress)
      progress(pass_line(out.passes, g.request.record.group, "final check of", c->mu_s, c->mu_r));
    const Scenario scenario = with_pair_set(requests[k].base, out.set, own[k]);
    CalibrationSettings s = g.request.settings;
    const Values now = other_pairs(requests[k], own[k], out.set, true);
    const Verification v =
        run_verification(scenario, c->mu_s, c->mu_r, s,
                         (set_folder(g.request.dir, now) / "verification").string(), progress);
    g.outcome.verification = v;
    under[k] = now;
    ConsistentStep step = step_of(out.passes, g.request.record.group, "final check");
    step.mu_s = c->mu_s, step.mu_r = c->mu_r;
    step.angle = v.angle;
    step.within_tolerance = v.within_tolerance;
    step.simulations = v.runs();
    step.under = under[k];
    out.steps.push_back(step);
    seconds[k] += since(start);
  }
  out.all_within = all_hold();
  if (out.all_within && out.stopped.rfind("the last pass", 0) == 0)
    out.stopped = "after the last pass (" + std::to_string(out.passes) +
                  "), every group's verification under the final set holds";
  for (std::size_t k = 0; k < n; ++k) {
    GroupCalibration& g = out.groups[k];
    g.request.record.wall_seconds = seconds[k];
    const std::optional<Verification>& v = g.outcome.verification;
    const Candidate* c = g.outcome.analysis.choice();
    if (c && v && !v->within_tolerance)
      g.outcome.warnings.push_back(
          "under the set, the verification's 95 % interval is not "
          "within the tolerance");
    // Every run of the later passes once: those in the group's set folders.
    g.outcome.simulations = out.group_by_group[k].outcome.simulations + runs_in(g.request.dir);
    out.simulations += g.outcome.simulations;
    g.json = calibration_to_json(g.outcome, g.request.record);
    if (g.rule_b) g.json["rule_b"] = {{"partner", g.rule_b_partner}, {"passed", *g.rule_b}};
    g.json["under"] = nlohmann::json::object();
    for (const auto& [pair, values] : under[k])
      g.json["under"][pair] = {values.first, values.second};
  }
  return out;
}

nlohmann::json consistent_json(const ConsistentCalibration& c) {
  nlohmann::json j;
  j["passes"] = c.passes;
  j["stopped"] = c.stopped;
  j["all_within"] = c.all_within;
  j["simulations"] = c.simulations;
  j["set"] = nlohmann::json::array();
  for (const auto& [pair, e] : c.set) {
    nlohmann::json row = {{"pair", e.prefix.substr(std::string("pairs.").size())},
                          {"group", e.group},
                          {"mu_s", e.mu_s},
                          {"mu_r", e.mu_r}};
    for (std::size_t k = 0; k < c.groups.size(); ++k) {
      if (c.groups[k].request.record.group != e.group) continue;
      if (const Candidate* first = c.group_by_group[k].outcome.analysis.choice()) {
        row["group_by_group"] = {{"mu_s", first->mu_s}, {"mu_r", first->mu_r}};
        row["moved"] = {{"mu_s", e.mu_s - first->mu_s}, {"mu_r", e.mu_r - first->mu_r}};
      }
      if (const std::optional<Verification>& v = c.groups[k].outcome.verification)
        row["verification"] = {{"mean", v->angle.mean},
                               {"ci95", {v->angle.ci95_low, v->angle.ci95_high}},
                               {"n", v->angle.n},
                               {"within_tolerance", v->within_tolerance},
                               {"target", c.groups[k].request.settings.target.angle}};
      if (const std::optional<Verification>& v = c.group_by_group[k].outcome.verification)
        row["group_by_group"]["verification"] = {{"mean", v->angle.mean},
                                                 {"ci95", {v->angle.ci95_low, v->angle.ci95_high}}};
    }
    j["set"].push_back(row);
  }
  j["steps"] = nlohmann::json::array();
  for (const ConsistentStep& s : c.steps) {
    nlohmann::json row = {{"pass", s.pass},     {"group", s.group},
                          {"action", s.action}, {"mu_s", s.mu_s},
                          {"mu_r", s.mu_r},     {"within_tolerance", s.within_tolerance},
                          {"shift", s.shift},   {"simulations", s.simulations}};
    row["angle"] = s.angle ? nlohmann::json{{"mean", s.angle->mean},
                                            {"ci95", {s.angle->ci95_low, s.angle->ci95_high}},
                                            {"n", s.angle->n}}
                           : nlohmann::json();
    row["under"] = nlohmann::json::object();
    for (const auto& [pair, values] : s.under) row["under"][pair] = {values.first, values.second};
    j["steps"].push_back(row);
  }
  return j;
}

std::string pair_set_toml(const ConsistentCalibration& c) {
  nlohmann::json tables = {{"materials", nlohmann::json::object()},
                           {"pairs", nlohmann::json::object()}};
  std::vector<MaterialPair> seen;
  for (const GroupCalibration& g : c.groups) {
    const nlohmann::json s = scenario_to_json(g.request.base);
    if (!tables.contains("contact")) tables["contact"] = s["contact"];
    for (const auto& [name, m] : s["materials"].items())
      if (!tables["materials"].contains(name)) tables["materials"][name] = m;
    for (const PairSpec& p : g.request.base.pairs) {
      const MaterialPair key = sorted_pair(p.a, p.b);
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
      seen.push_back(key);
      nlohmann::json row = s["pairs"][p.a + "-" + p.b];
      if (const auto e = c.set.find(key); e != c.set.end()) {
        row["mu_s"] = e->second.mu_s;
        row["mu_r"] = e->second.mu_r;
      }
      tables["pairs"][p.a + "-" + p.b] = row;
    }
  }
  std::string head =
      "# One consistent set of pairs: every group's pile, run with all of them, reproduces its "
      "lab\n# angle. Calibrated here:";
  for (const auto& [pair, e] : c.set) head += " " + pair_name(pair) + " (" + e.group + ")";
  head +=
      ".\n# The other pairs keep their scenarios' values. Paste the tables into a scenario.\n\n";
  return head + toml_text_of_tables(tables, "the consistent set");
}

}  // namespace repose
