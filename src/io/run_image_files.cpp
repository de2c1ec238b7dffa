// The image files of a finished run: its silhouettes as PNGs (see run_image_files.hpp).
#include "io/run_image_files.hpp"

#include "io/atomic_file.hpp"
#include "measure/image/overlay.hpp"
#include "measure/image/run_silhouettes.hpp"

namespace repose {

nlohmann::json write_run_images(const PileResult& r, const std::string& dir,
                                std::vector<std::string>& warnings) {
  if (!r.silhouette_error.empty() || r.silhouettes.empty())
    return {{"error", r.silhouette_error.empty() ? "image measurement: no silhouettes"
                                                 : r.silhouette_error}};
  nlohmann::json j = silhouettes_to_json(r.silhouettes);
  for (const auto& v : r.silhouettes) {
    const std::string stem = "silhouette-" + v.silhouette.view;
    write_file_atomically(dir + "/" + stem + ".png", encode_png(v.silhouette.image));
    write_file_atomically(dir + "/" + stem + "-overlay.png",
                          encode_png(draw_overlay(v.silhouette.image, v.measurement)));
    j["directions"][v.silhouette.view]["files"] = {stem + ".png", stem + "-overlay.png"};
  }
  for (const auto& w : j["warnings"]) warnings.push_back(w.get<std::string>());
  return j;
}

}  // namespace repose
