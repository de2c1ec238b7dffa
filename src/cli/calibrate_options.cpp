// The options of `repose calibrate` (see calibrate_options.hpp).
#include "cli/calibrate_options.hpp"

#include <algorithm>
#include <filesystem>

#include "cli/arg_parsing.hpp"
#include "cli/staged_folder.hpp"
#include "cli/study_commands.hpp"
#include "io/json_file.hpp"
#include "io/scenario_toml.hpp"
#include "measure/image/bell_compare.hpp"
#include "measure/image/photo_json.hpp"
#include "measure/image/photo_set.hpp"
#include "study/study_data.hpp"

namespace repose::cli {
namespace {
namespace fs = std::filesystem;

double angle_option(const std::string& flag, const std::string& text) {
  const double v = parse_flag_number(flag, text, "an angle in degrees");
  if (!(v > 0 && v < 90))
    throw InputError(flag + " " + text + ": outside the allowed range (0, 90) degrees");
  return v;
}

long whole_option(const std::string& flag, const std::string& text, long low, long high) {
  const double v = parse_flag_number(flag, text, "a whole number");
  if (v != std::floor(v) || v < low || v > high)
    throw InputError(flag + " " + text + ": allowed whole numbers in [" + std::to_string(low) +
                     ", " + std::to_string(high) + "]");
  return static_cast<long>(v);
}

std::optional<BellCurve> lab_bell(CalibrateArgs a) {
  if (!a.photos.empty() && !a.lab.empty())
    throw InputError("--photo and --lab: give the lab pile once, as photos or as photo.json");
  if (!a.photos.empty()) a.lab = a.photos;
  if (a.lab.empty()) return std::nullopt;
  if (a.all) throw InputError("--lab: a lab contour belongs to one group; not with --all");
  if (a.lab.size() == 1 && fs::path(a.lab.front()).extension() == ".json")
    return bell_from_photo_json(read_json(a.lab.front()), a.lab.front());
  const PhotoSet set =
      measure_photo_files(a.lab, photo_scale(a.photo), photo_image_options(a.photo));
  return bell_from_photo_json(photo_to_json(set.views, set.files), a.lab.front());
}

CalibrationTarget target_of(const CalibrateArgs& a, const Scenario& base, const study::Group* g,
                            double tolerance, std::string& source) {
  CalibrationTarget t;
  t.tolerance = tolerance;
  if (!a.target.empty()) {
    t.angle = angle_option("--target", a.target);
    source = "user";
  } else if (g) {
    t.angle = g->lab_angle;
    t.sd = g->lab_relative_std * g->lab_angle;
    source = "study";
  } else {
    throw InputError("--target is needed: '" + base.name +
                     "' is not one of the study's groups (whose lab angles are built in)");
  }
  if (!a.target_sd.empty()) {
    t.sd = parse_flag_number("--target-sd", a.target_sd, "a standard deviation in degrees");
    if (!(t.sd >= 0 && t.sd < 90))
      throw InputError("--target-sd " + a.target_sd +
                       ": outside the allowed range [0, 90) degrees");
  }
  if (!a.target_repeats.empty())
    t.repeats = static_cast<int>(whole_option("--target-repeats", a.target_repeats, 1, 100000));
  return t;
}

// The sweep's two axes must be the varied pair's mu_s and mu_r; the box is theirs.
FrictionBox box_of_sweep(const SweepFolder& f, const std::string& flag) {
  const std::string prefix = varied_pair_prefix(f.base);
  const SweepAxis* s = nullptr;
  const SweepAxis* r = nullptr;
  for (const SweepAxis& x : f.axes) {
    if (x.key == prefix + ".mu_s") s = &x;
    if (x.key == prefix + ".mu_r") r = &x;
  }
  if (f.axes.size() != 2 || !s || !r || s->to <= s->from || r->to <= r->from)
    throw InputError(flag + " " + f.dir + ": a calibration needs a sweep over exactly " + prefix +
                     ".mu_s and " + prefix + ".mu_r, each over a range (this sweep varies " +
                     std::to_string(f.axes.size()) + " keys)");
  return {s->from, s->to, r->from, r->to};
}

void check_sweep_finished(const SweepFolder& f, const std::string& flag) {
  const CalibrationData d = calibration_data(f.cases, f.jobs);
  std::vector<std::pair<double, double>> points;
  for (const Observation& o : d.angle) points.emplace_back(o.mu_s, o.mu_r);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 4)
    throw InputError(flag + " " + f.dir + ": only " + std::to_string(d.angle.size()) + " of " +
                     std::to_string(f.jobs.size()) +
                     " runs have finished (a surface needs 4 points); run the sweep (or collect "
                     "its shards) first");
}

}  // namespace

std::pair<double, double> parse_box_range(const std::string& flag, const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw InputError(flag + " '" + text + "': expected FROM:TO, e.g. 0.1:0.6");
  const double low = parse_flag_number(flag, text.substr(0, colon), "FROM:TO");
  const double high = parse_flag_number(flag, text.substr(colon + 1), "FROM:TO");
  if (!(low >= 0 && high > low)) throw InputError(flag + " '" + text + "': allowed 0 <= FROM < TO");
  return {low, high};
}

void add_calibrate_options(CLI::App* c, CalibrateArgs& a) {
  c->add_option("scenario", a.scenario, "a group (preset name) or a scenario .toml");
  c->add_flag("--all", a.all, "calibrate all seven groups of the study (lab angles built in)");
  c->add_option("--groups", a.groups, "with --all: only these groups, e.g. P-P,P-Steel")
      ->delimiter(',');
  c->add_option("--target", a.target,
                "the lab angle in degrees, in (0, 90) (default: the group's)");
  c->add_option("--target-sd", a.target_sd,
                "standard deviation of the lab's repeats in degrees (default: the group's)");
  c->add_option("--target-repeats", a.target_repeats, "how many repeats the lab mean is of (10)");
  c->add_option("--tolerance", a.tolerance, "degrees, > 0")->capture_default_str();
  c->add_option("--from", a.from,
                "a sweep folder of the varied pair's mu_s and mu_r (with --all: a folder of "
                "one sweep per group, DIR/<group>/)");
  c->add_option("--budget", a.budget,
                "simulations for the adaptive design, verification included (default " +
                    std::to_string(kDefaultBudget) + ")");
  c->add_option("--batch", a.batch,
                "the adaptive design's runs per round, in [1, " + std::to_string(kMaxDesignBatch) +
                    "] (default " + std::to_string(kDefaultDesignBatch) +
                    "; part of the design, so the same on any machine)");
  c->add_option("--mu-s", a.mu_s, "FROM:TO, the adaptive design's mu_s range")
      ->capture_default_str();
  c->add_option("--mu-r", a.mu_r, "FROM:TO, the adaptive design's mu_r range")
      ->capture_default_str();
  c->add_option("--lab", a.lab, "the lab pile's photo.json, or its photos (scale options below)");
  c->add_option("--photo", a.photos, "the lab pile's photos (as --lab IMG...)");
  add_photo_options(c, a.photo);
  c->add_option("--replicates", a.replicates, "fresh replicates of the verification, in [2, 1000]")
      ->capture_default_str();
  c->add_option("--jobs", a.jobs, "runs at a time (0: one per core)")->capture_default_str();
  c->add_option("--set", a.overrides, "override a scenario key, e.g. output.vtk=false");
  c->add_option("--out", a.out, "folder (default runs/calibrate-<name>-<time>); a rerun resumes");
  c->add_option("--report", a.report, "write the report of a finished calibration folder again");
  c->add_flag("--quiet", a.quiet, "no progress lines");
  c->footer(
      "Exit 0 when the calibration finished (no candidate passing the rules, or a verification "
      "outside the tolerance, is a warning), 2 for bad input (nothing is created), 3 when the "
      "runs failed.\n");
}

CalibrationPlan plan_calibration(const CalibrateArgs& a) {
  check_jobs(a.jobs);
  if (a.all && !a.scenario.empty())
    throw InputError("--all calibrates every group; give no GROUP_OR_SCENARIO with it");
  if (!a.all && a.scenario.empty() && a.from.empty())
    throw InputError("calibrate: give a GROUP_OR_SCENARIO, --from SWEEP_DIR or --all");
  if (a.all && !a.target.empty())
    throw InputError("--target: with --all each group has its lab angle; not both");
  if (!a.from.empty() && !a.budget.empty())
    throw InputError(
        "--from and --budget: calibrate from a sweep or by the adaptive design, "
        "not both");
  if (!a.from.empty() && !a.batch.empty())
    throw InputError(
        "--batch: the adaptive design's runs per round; a calibration --from a "
        "sweep has no design");
  const double tolerance = parse_flag_number("--tolerance", a.tolerance, "degrees");
  if (!(tolerance > 0 && tolerance < 90))
    throw InputError("--tolerance " + a.tolerance + ": allowed (0, 90) degrees");
  const int replicates = static_cast<int>(whole_option("--replicates", a.replicates, 2, 1000));
  int budget = 0;
  const int batch = a.batch.empty()
                        ? kDefaultDesignBatch
                        : static_cast<int>(whole_option("--batch", a.batch, 1, kMaxDesignBatch));
  if (a.from.empty()) {
    budget = a.budget.empty() ? kDefaultBudget
                              : static_cast<int>(whole_option("--budget", a.budget, 0, 100000));
    const int least = minimum_adaptive_budget(replicates);
    if (budget < least)
      throw InputError("--budget " + std::to_string(budget) + ": the adaptive design needs at " +
                       "least " + std::to_string(least) + " simulations (its first design of 11 " +
                       "and one verification of --replicates " + std::to_string(replicates) + ")");
  }
  const std::optional<BellCurve> bell = lab_bell(a);
  FrictionBox box;
  std::tie(box.mu_s_low, box.mu_s_high) = parse_box_range("--mu-s", a.mu_s);
  std::tie(box.mu_r_low, box.mu_r_high) = parse_box_range("--mu-r", a.mu_r);

  if (!a.groups.empty() && !a.all)
    throw InputError("--groups: chooses among the groups of --all; give --all with it");
  for (const std::string& g : a.groups)
    if (!study::find_group(g))
      throw InputError("--groups " + g +
                       ": not a group of the study; allowed P-P, S-S, C-C, "
                       "P-C, P-Steel, S-Steel, C-Steel");
  std::vector<std::string> names;
  if (a.all) {
    for (const study::Group& g : study::groups())
      if (a.groups.empty() || std::find(a.groups.begin(), a.groups.end(), g.name) != a.groups.end())
        names.push_back(g.name);
  } else
    names.push_back(a.scenario);

  CalibrationPlan plan;
  std::string label = a.all ? "all" : a.scenario;
  std::optional<SweepFolder> single_sweep;
  if (!a.all && !a.from.empty()) {
    single_sweep = load_sweep_folder(a.from, "--from");
    warn_of_sweep_folder(*single_sweep);
    const std::string swept = single_sweep->definition.value("scenario", std::string());
    if (!a.scenario.empty() && a.scenario != swept)
      throw InputError("--from " + a.from + ": a sweep of '" + swept + "', not of '" + a.scenario +
                       "'");
    names = {swept};
    label = single_sweep->base.name;
  }
  plan.out = a.out.empty() ? default_output_folder("calibrate-" + label)
                           : output_folder_path(a.out, "--out").string();
  nlohmann::json resolved = nlohmann::json::array();
  for (const std::string& name : names) {
    GroupCalibrationRequest r;
    if (a.from.empty()) {
      r.base = load_scenario(name, a.overrides);
      r.settings.box = box;
      for (double s : {box.mu_s_low, box.mu_s_high})
        for (double m : {box.mu_r_low, box.mu_r_high}) friction_case(r.base, s, m);
    } else {
      if (a.all) {
        r.sweep = load_sweep_folder((fs::path(a.from) / name).string(), "--from");
        warn_of_sweep_folder(*r.sweep);
      } else {
        r.sweep = *single_sweep;
      }
      if (!a.overrides.empty())
        throw InputError(
            "--set: a calibration from a sweep runs the sweep's scenario; give the "
            "overrides to the sweep");
      r.base = r.sweep->base;
      r.settings.box = box_of_sweep(*r.sweep, "--from");
      check_sweep_finished(*r.sweep, "--from");
      const std::uint64_t after = r.sweep->definition.value("first_seed", std::uint64_t{1}) +
                                  r.sweep->definition.value("replicates", std::uint64_t{1});
      r.settings.verification_first_seed = std::max<std::uint64_t>(1001, after);
    }
    const study::Group* group = study::find_group(r.base.name);
    r.settings.target = target_of(a, r.base, group, tolerance, r.record.target_source);
    r.settings.lab_bell = bell;
    r.settings.verification_replicates = replicates;
    r.settings.jobs = a.jobs;
    r.settings.budget = budget;
    r.settings.design_batch = batch;
    r.record.group = r.base.name;
    r.record.scenario = name;
    r.dir = a.all ? (fs::path(plan.out) / r.base.name).string() : plan.out;
    resolved.push_back(scenario_to_json(r.base));
    plan.requests.push_back(std::move(r));
  }
  plan.definition = {{"command", "calibrate"},
                     {"groups", names},
                     {"all", a.all},
                     {"set", a.overrides},
                     {"resolved_scenarios", resolved},
                     {"from", a.from},
                     {"budget", budget},
                     {"batch", a.from.empty() ? nlohmann::json(batch) : nlohmann::json()},
                     {"box", {box.mu_s_low, box.mu_s_high, box.mu_r_low, box.mu_r_high}},
                     {"target", a.target},
                     {"target_sd", a.target_sd},
                     {"target_repeats", a.target_repeats},
                     {"tolerance", tolerance},
                     {"replicates", replicates},
                     {"lab", a.lab.empty() ? a.photos : a.lab}};
  return plan;
}

}  // namespace repose::cli
