// Silhouettes of a run's final pile and their measurement (see run_image_files.hpp).
#include "io/run_image_files.hpp"

#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "measure/image/overlay.hpp"
#include "measure/image/run_silhouettes.hpp"

namespace repose {

nlohmann::json write_run_images(const PileResult& r, const std::string& dir,
                                std::vector<std::string>& warnings) {
  PileSample pile;
  const Particles& p = r.final_state;
  for (int i = 0; i < p.size(); ++i)
    if (!p.frozen[i]) {
      pile.centre.push_back(p.position[i]);
      pile.radius.push_back(p.radius[i]);
    }
  SilhouetteSetOptions o;
  o.axis_x = r.measurement_options.axis_x;
  o.axis_y = r.measurement_options.axis_y;
  o.base_z = r.measurement_options.base_z;
  o.band_low = r.measurement_options.band_low;
  o.band_high = r.measurement_options.band_high;
  try {
    const std::vector<SilhouetteView> views = measure_silhouettes(pile, o);
    nlohmann::json j = silhouettes_to_json(views);
    for (const auto& v : views) {
      const std::string stem = "silhouette-" + v.silhouette.view;
      write_file_atomically(dir + "/" + stem + ".png", encode_png(v.silhouette.image));
      write_file_atomically(dir + "/" + stem + "-overlay.png",
                            encode_png(draw_overlay(v.silhouette.image, v.measurement)));
      j["directions"][v.silhouette.view]["files"] = {stem + ".png", stem + "-overlay.png"};
    }
    for (const auto& w : j["warnings"]) warnings.push_back(w.get<std::string>());
    return j;
  } catch (const InputError& e) {
    const std::string msg = std::string("image measurement: ") + e.what();
    warnings.push_back(msg);
    return {{"error", msg}};
  }
}

}  // namespace repose
