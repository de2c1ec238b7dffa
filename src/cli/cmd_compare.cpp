// `repose compare RUN_DIR (PHOTO... | photo.json) [--out DIR]`: the simulated pile's bell
// (from the run's silhouettes) against the lab pile's (from its photos, measured here, or a
// photo.json), in one millimetre frame with a +-1 degree band around the lab bell; writes
// compare.json, compare.csv and the plot (compare.png, compare.svg, compare.gp kept).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/photo_options.hpp"
#include "io/atomic_file.hpp"
#include "io/gnuplot_plot.hpp"
#include "io/json_file.hpp"
#include "io/staged_folder.hpp"
#include "measure/image/bell_compare.hpp"
#include "measure/image/overlay.hpp"
#include "measure/image/photo_json.hpp"

namespace repose::cli {
namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  std::string run_dir;
  std::vector<std::string> lab;  // photos, or one photo.json
  PhotoArgs photo;
  std::optional<std::string> out;  // unset: RUN_DIR/compare; "" is refused
};

// A photo's flank lines by the run's own rule, so that the two line angles compare like with
// like: a run measured by the flank rule lends its mean sphere diameter as the grains' size,
// unless --particle-mm gave one.
void match_run_flank_rule(const nlohmann::json& run, const PhotoArgs& photo,
                          PileImageOptions& options) {
  if (!photo.particle_mm.empty() || !run.contains("method")) return;
  const nlohmann::json& m = run["method"];
  if (m.value("flank", "") != "ruler" || !m.contains("mean_diameter") ||
      !m["mean_diameter"].is_number() || !(m["mean_diameter"].get<double>() > 0))
    return;
  options.flank.method = FlankMethod::ruler;
  options.flank.rule = flank_rule_for_diameter(1e3 * m["mean_diameter"].get<double>());
}

void run_compare(const CompareArgs& a) {
  const std::string result_path = (fs::path(a.run_dir) / "result.json").string();
  if (!fs::is_directory(a.run_dir))
    throw InputError("run folder '" + a.run_dir + "': not a folder (give a `repose run` output)");
  const nlohmann::json run = read_json(result_path);
  const BellCurve sim = bell_from_result_json(run, result_path);

  nlohmann::json photo;
  PhotoSet set;
  std::string lab_source;
  const bool from_json = a.lab.size() == 1 && fs::path(a.lab.front()).extension() == ".json";
  if (from_json) {
    photo = read_json(a.lab.front());
    lab_source = a.lab.front();
  } else {
    PileImageOptions options = photo_image_options(photo_spec(a.photo));
    match_run_flank_rule(run, a.photo, options);
    set = measure_photo_files(a.lab, photo_scale(photo_spec(a.photo)), options);
    photo = photo_to_json(set.views, set.files);
    lab_source =
        a.lab.front() +
        (a.lab.size() > 1 ? " (+" + std::to_string(a.lab.size() - 1) + " more)" : std::string());
  }
  const BellCurve lab = bell_from_photo_json(photo, lab_source);
  const BellComparison c = compare_bells(sim, lab);

  StagedFolder folder(a.out.value_or((fs::path(a.run_dir) / "compare").string()), "--out");
  const std::string& out = folder.final_path();
  nlohmann::json j = comparison_to_json(c, sim, lab);
  if (!from_json) {
    const std::vector<std::string> overlays = overlay_file_names(set.files);
    for (std::size_t k = 0; k < set.views.size(); ++k) {
      photo["views"][k]["overlay"] = overlays[k];
      write_file_atomically(folder.file(overlays[k]),
                            encode_png(draw_overlay(set.images[k], set.views[k])));
    }
    write_file_atomically(folder.file("photo.json"), photo.dump(2) + "\n");
  }
  write_file_atomically(folder.file("compare.csv"), comparison_csv(c));
  const PlotOutcome plot =
      render_gnuplot(folder.path(), "compare", comparison_plot_script(c, sim, lab), out);
  j["plot"] = plot.rendered ? nlohmann::json("compare.png") : nlohmann::json(nullptr);
  if (!plot.rendered) j["warnings"] = {plot.message};
  write_file_atomically(folder.file("compare.json"), j.dump(2) + "\n");
  folder.commit();

  std::printf("compare: simulation %s, lab %s\n", result_path.c_str(), lab_source.c_str());
  std::printf("  simulated bell a %.2f c %.2f mm, angle %.2f deg (bell %.2f deg)\n", sim.a, sim.c,
              sim.angle_deg, sim.gaussian_angle_deg);
  std::printf("  lab bell       a %.2f c %.2f mm, angle %.2f deg (bell %.2f deg)\n", lab.a, lab.c,
              lab.angle_deg, lab.gaussian_angle_deg);
  std::printf(
      "  angle difference %+.2f deg (bell %+.2f deg), RMS contour difference %.2f mm, "
      "%.0f%% of the simulated bell inside the lab's +-1 deg band\n",
      c.angle_difference, c.gaussian_angle_difference, c.rms_difference,
      100 * c.inside_band_fraction);
  if (!plot.rendered) std::printf("  warning: %s\n", plot.message.c_str());
  std::printf("wrote %s/compare.json, compare.csv%s\n", out.c_str(),
              plot.rendered ? ", compare.png, compare.svg, compare.gp" : ", compare.gp");
}

}  // namespace

void register_compare(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* c = app.add_subcommand(
      "compare", "Simulated against lab pile contour: both Gaussian bells, +-1 deg band, plot");
  c->add_option("run_dir", a->run_dir, "a `repose run` output folder")->required();
  c->add_option("lab", a->lab,
                "lab photos of the pile (scale options as for photo), or a "
                "photo.json")
      ->required();
  add_photo_options(c, a->photo);
  c->add_option("--out", a->out, "output folder (default RUN_DIR/compare)");
  c->callback([a]() { run_compare(*a); });
}

}  // namespace repose::cli
