// A group calibrated from several lab conditions (see condition_calibration.hpp).
#include "study/condition_calibration.hpp"

#include <chrono>
#include <filesystem>

#include "study/band_summary.hpp"
#include "study/joint_calibration.hpp"

namespace repose {
namespace {
namespace fs = std::filesystem;

// A joint candidate as the single calibration lists it: its angle is the scenario's as given,
// its probability that of every condition at once.
Candidate as_candidate(const JointCandidate& j) {
  Candidate c;
  c.mu_s = j.mu_s;
  c.mu_r = j.mu_r;
  c.angle = j.angle.front();
  c.probability = j.probability;
  c.rule_a = j.rule_a;
  return c;
}

nlohmann::json condition_json(const std::string& name, const std::string& text,
                              const CalibrationAnalysis& a, const CalibrationTarget& target,
                              const std::string& source, const std::optional<Verification>& v,
                              const std::string& pair) {
  nlohmann::json j = {
      {"condition", name},
      {"target_text", text},
      {"target", target_to_json(target, "user")},
      {"source", source},
      {"seed_sd", a.fit.seed_sd},
      {"region_points", a.region.size()},
      {"extent", region_extent_json(a.region)},
      {"band", band_in_words(summarise_band(a.region, a.box, kSurfaceGrid), a.box, pair)},
      {"iso",
       {{"target", points_json(a.iso)},
        {"low", points_json(a.iso_low)},
        {"high", points_json(a.iso_high)}}},
      {"verification", v ? verification_to_json(*v, target) : nlohmann::json(nullptr)}};
  return j;
}

}  // namespace

GroupCalibration calibrate_conditions(const GroupCalibrationRequest& request,
                                      const std::vector<ConditionRequest>& conditions,
                                      const CalibrationProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  GroupCalibration g;
  g.request = request;
  g.request.record.mode = "sweep";
  g.request.record.source = request.sweep->dir;
  const CalibrationSettings& settings = request.settings;
  if (progress)
    progress(request.record.group + ": " + std::to_string(conditions.size() + 1) +
             " lab conditions, from the sweeps " + request.sweep->dir + " and " +
             conditions.front().sweep.dir + (conditions.size() > 1 ? ", ..." : ""));

  std::vector<ConditionRuns> runs;
  runs.push_back({"", calibration_data(request.sweep->cases, request.sweep->jobs, settings.pair),
                  settings.target});
  for (const ConditionRequest& c : conditions)
    runs.push_back({c.condition.name(),
                    calibration_data(c.sweep.cases, c.sweep.jobs, settings.pair), c.target});
  JointAnalysis joint = analyse_conditions(runs, settings.box, settings.rule_a);

  // The single calibration's record of the scenario as given, with the joint region and the
  // joint candidates in place of its own.
  CalibrationAnalysis& a = g.outcome.analysis;
  a = joint.conditions.front();
  a.region = joint.region.points;
  a.candidates.clear();
  for (const JointCandidate& c : joint.candidates) a.candidates.push_back(as_candidate(c));
  a.chosen = joint.chosen;
  g.outcome.runs = runs.front().data;

  // The verification under every condition, each from seeds after its sweep's.
  std::vector<std::optional<Verification>> verified(runs.size());
  if (const Candidate* c = a.choice()) {
    for (std::size_t k = 0; k < runs.size(); ++k) {
      CalibrationSettings s = settings;
      s.target = runs[k].target;
      const Scenario& base = k == 0 ? request.base : conditions[k - 1].base;
      const std::string dir = k == 0 ? (fs::path(request.dir) / "verification").string()
                                     : conditions[k - 1].verification_dir;
      if (k > 0) s.verification_first_seed = conditions[k - 1].verification_first_seed;
      if (progress)
        progress(request.record.group + ": verifying mu_s " + std::to_string(c->mu_s) + ", mu_r " +
                 std::to_string(c->mu_r) + " under " +
                 (k == 0 ? std::string("the scenario as given") : runs[k].name) + " with " +
                 std::to_string(s.verification_replicates) + " fresh replicates first");
      verified[k] = run_verification(base, c->mu_s, c->mu_r, s, dir, progress);
      g.outcome.simulations += verified[k]->runs();
      // Its runs join that condition's surface (the candidates stay as chosen).
      refit_surface(joint.conditions[k], merged_data(runs[k].data, verified[k]->data));
      if (!verified[k]->within_tolerance)
        g.outcome.warnings.push_back(
            "the verification's 95 % interval under " +
            (k == 0 ? std::string("the scenario as given") : runs[k].name) +
            " is not within the tolerance");
    }
    g.outcome.verification = verified.front();
    g.outcome.runs = merged_data(g.outcome.runs, verified.front()->data);
    // The joint region of the refitted surfaces; the candidates and the choice stay.
    std::vector<ConditionSurface> surfaces;
    for (std::size_t k = 0; k < runs.size(); ++k)
      surfaces.push_back({runs[k].name, &joint.conditions[k].surface, runs[k].target});
    joint.region = joint_region(surfaces);
    std::vector<Candidate> candidates = std::move(a.candidates);
    const int chosen = a.chosen;
    a = joint.conditions.front();
    a.candidates = std::move(candidates);
    a.chosen = chosen;
    a.region = joint.region.points;
  } else {
    g.outcome.warnings.push_back(a.region.empty()
                                     ? "no pair of the box is consistent with every condition: "
                                       "nothing to verify"
                                     : "no candidate passes the rules: nothing to verify");
  }

  g.request.record.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  g.json = calibration_to_json(g.outcome, g.request.record);
  const std::string pair = pair_name(settings.pair);
  nlohmann::json list = nlohmann::json::array();
  bool every = a.choice() != nullptr;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    list.push_back(condition_json(
        runs[k].name, k == 0 ? std::string() : conditions[k - 1].condition.text,
        joint.conditions[k], runs[k].target,
        k == 0 ? request.sweep->dir : conditions[k - 1].sweep.dir, verified[k], pair));
    if (k == 0) list.back()["target"]["source"] = request.record.target_source;
    every = every && verified[k] && verified[k]->within_tolerance;
  }
  g.json["conditions"] = list;
  g.json["joint"] = {{"region_points", joint.region.points.size()},
                     {"grid_points", joint.region.grid_points},
                     {"single_points", joint.region.single},
                     {"shrink", joint.region.shrink()},
                     {"limit", joint_limit(static_cast<int>(runs.size()))},
                     {"extent", region_extent_json(joint.region.points)},
                     {"summary", joint_region_summary(joint.region)}};
  g.json["verified_every_condition"] = every;
  return g;
}

}  // namespace repose
