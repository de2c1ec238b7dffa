// `repose photo IMAGE... [--mm-per-px S | --ref-width-mm W --ref-x X1,X2] [--out DIR]`: the
// image measurement of lab photos (several pictures of one pile give one averaged result);
// writes photo.json, contour.csv and an overlay PNG per picture, all or nothing.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/photo_options.hpp"
#include "cli/staged_folder.hpp"
#include "io/atomic_file.hpp"
#include "measure/image/overlay.hpp"
#include "measure/image/photo_json.hpp"

namespace repose::cli {
namespace {

namespace fs = std::filesystem;

struct PhotoCommandArgs {
  std::vector<std::string> images;
  PhotoArgs photo;
  std::optional<std::string> out;  // unset: <first image without its extension>-photo
};

void print_view(const std::string& file, const PileImageMeasurement& m) {
  std::printf(
      "  %s: line %.2f / %.2f deg, bell %.2f deg (a %.2f, c %.2f mm, rms %.2f mm), %s"
      " base, tilt %.2f deg\n",
      file.c_str(), m.line.angles.left, m.line.angles.right, m.gaussian.mean, m.bell.a, m.bell.c,
      m.bell.rms, m.base_origin.c_str(), m.tilt_deg);
}

void run_photo(const PhotoCommandArgs& a) {
  const PhotoScale scale = photo_scale(a.photo);
  const PileImageOptions options = photo_image_options(a.photo);
  std::string out =
      a.out.value_or((fs::path(a.images.front()).replace_extension()).string() + "-photo");
  // Everything is measured before anything is written: bad input leaves no folder behind.
  const PhotoSet set = measure_photo_files(a.images, scale, options);
  StagedFolder folder(out, "--out");
  out = folder.final_path();
  const std::vector<std::string> overlays = overlay_file_names(set.files);
  nlohmann::json j = photo_to_json(set.views, set.files);
  for (std::size_t k = 0; k < set.views.size(); ++k) {
    j["views"][k]["overlay"] = overlays[k];
    write_file_atomically(folder.file(overlays[k]),
                          encode_png(draw_overlay(set.images[k], set.views[k])));
  }
  std::vector<std::string> names;
  for (const auto& f : set.files) names.push_back(fs::path(f).filename().string());
  write_file_atomically(folder.file("photo.json"), j.dump(2) + "\n");
  write_file_atomically(folder.file("contour.csv"), contour_csv(set.views, names));
  folder.commit();

  std::printf("photo: %zu picture%s\n", set.views.size(), set.views.size() == 1 ? "" : "s");
  for (std::size_t k = 0; k < set.views.size(); ++k) print_view(names[k], set.views[k]);
  const auto& ang = j["angle"];
  auto val = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : NAN; };
  std::printf(
      "angle of repose %.2f deg (line fit over %.1f-%.1f H; left %.2f, right %.2f), bell"
      " inflection %.2f deg\n",
      val(ang["mean"]), options.flank.band_low, options.flank.band_high, val(ang["left"]),
      val(ang["right"]), val(ang["gaussian"]["mean"]));
  for (const auto& w : j["warnings"]) std::printf("warning: %s\n", w.get<std::string>().c_str());
  std::printf("wrote %s/photo.json, contour.csv and %zu overlay%s\n", out.c_str(), overlays.size(),
              overlays.size() == 1 ? "" : "s");
}

}  // namespace

void register_photo(CLI::App& app) {
  auto a = std::make_shared<PhotoCommandArgs>();
  CLI::App* c = app.add_subcommand(
      "photo",
      "Angle of repose and Gaussian bell of a pile from side-view photos (PNG, JPEG, TIFF)");
  c->add_option("images", a->images, "one or more pictures of the same pile")->required();
  add_photo_options(c, a->photo);
  c->add_option("--out", a->out, "output folder (default <first image>-photo)");
  c->callback([a]() { run_photo(*a); });
}

}  // namespace repose::cli
