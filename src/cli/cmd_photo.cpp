// `repose photo IMAGE... [--mm-per-px S | --ref-width-mm W --ref-x X1,X2] [--out DIR]`: the
// photo job (jobs/photo_job.hpp): one pile's pictures measured into photo.json, contour.csv
// and an overlay PNG per picture, all or nothing.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/photo_options.hpp"
#include "io/json_number.hpp"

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
  PhotoJobSpec spec;
  spec.images = a.images;
  spec.photo = photo_spec(a.photo);
  spec.out = a.out;
  spec.default_folder = true;
  const PhotoJobResult r = photo_job(spec);
  const nlohmann::json& j = r.photo;
  const std::size_t n = r.set.views.size();
  std::printf("photo: %zu picture%s\n", n, n == 1 ? "" : "s");
  for (std::size_t k = 0; k < n; ++k) print_view(r.names[k], r.set.views[k]);
  const auto& ang = j["angle"];
  std::printf(
      "angle of repose %.2f deg (line fit over %.1f-%.1f H; left %.2f, right %.2f), bell"
      " inflection %.2f deg\n",
      json_or_nan(ang["mean"]), r.options.flank.band_low, r.options.flank.band_high,
      json_or_nan(ang["left"]), json_or_nan(ang["right"]), json_or_nan(ang["gaussian"]["mean"]));
  for (const auto& w : j["warnings"]) std::printf("warning: %s\n", w.get<std::string>().c_str());
  std::printf("wrote %s/photo.json, contour.csv and %zu overlay%s\n", r.folder.c_str(), n,
              n == 1 ? "" : "s");
}

}  // namespace

void register_photo(CLI::App& app) {
  auto a = std::make_shared<PhotoCommandArgs>();
  CLI::App* c = app.add_subcommand(
      "photo",
      "Angle of repose and Gaussian bell of a pile from side-view photos (PNG, JPEG, TIFF, BMP)");
  c->add_option("images", a->images, "one or more pictures of the same pile")->required();
  add_photo_options(c, a->photo);
  c->add_option("--out", a->out, "output folder (default <first image>-photo)");
  c->callback([a]() { run_photo(*a); });
}

}  // namespace repose::cli
