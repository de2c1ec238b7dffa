// The image files of a finished run: its silhouettes as PNGs (see run_image_files.hpp).
#include "io/run_image_files.hpp"

#include "io/atomic_file.hpp"
#include "measure/image/overlay.hpp"
#include "measure/image/run_silhouettes.hpp"

namespace repose {

namespace {

std::string stem_of(const SilhouetteView& v) {
  return "silhouette-" + v.silhouette.view;
}

bool has_images(const PileResult& r) {
  return r.silhouette_error.empty() && !r.silhouettes.empty();
}

}  // namespace

nlohmann::json run_images_json(const PileResult& r, std::vector<std::string>& warnings) {
  if (!has_images(r))
    return {{"error", r.silhouette_error.empty() ? "image measurement: no silhouettes"
                                                 : r.silhouette_error}};
  nlohmann::json j = silhouettes_to_json(r.silhouettes);
  for (const auto& v : r.silhouettes)
    j["directions"][v.silhouette.view]["files"] = {stem_of(v) + ".png",
                                                   stem_of(v) + "-overlay.png"};
  for (const auto& w : j["warnings"]) warnings.push_back(w.get<std::string>());
  return j;
}

void write_run_images(const PileResult& r, const std::string& dir) {
  if (!has_images(r)) return;
  for (const auto& v : r.silhouettes) {
    write_file_atomically(dir + "/" + stem_of(v) + ".png", encode_png(v.silhouette.image));
    write_file_atomically(dir + "/" + stem_of(v) + "-overlay.png",
                          encode_png(draw_overlay(v.silhouette.image, v.measurement)));
  }
}

}  // namespace repose
