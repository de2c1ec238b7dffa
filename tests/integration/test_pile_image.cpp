// The image measurement of a real simulated pile: 600 pellets settle and are lifted (one
// thread, seconds), then the four rendered silhouettes give an angle within 2 degrees of
// the profile method on the same pile, and the run's image files and JSON are complete.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/run_image_files.hpp"
#include "io/scenario_toml.hpp"
#include "pile/protocol.hpp"

namespace repose {
namespace {

TEST(PileImage, SilhouettesAgreeWithTheProfileMethod) {
  // A high-friction pile, tall enough (about 5 d) for the profile method to have several bins
  // in its band in every direction; a squatter pile makes its directions scatter by 5 deg.
  // The container and the rolling model are given in full (the narrow 0.10 m cylinder; 600
  // pellets would fill the presets' squat one only 2 d high) so a preset change cannot change
  // this pile.
  // docs/image.md gives the differences over more piles.
  const PileResult r = simulate_pile(load_scenario(
      "P-Steel",
      {"sample.count=600", "container.kind=cylinder", "container.inner_diameter=0.10",
       "container.height=0.30", "pairs.pellet-pellet.mu_s=0.6", "pairs.pellet-pellet.mu_r=0.5",
       "pairs.pellet-steel.mu_s=0.6", "pairs.pellet-steel.mu_r=0.5", "contact.rolling=epsd",
       "contact.rolling_limiter=none"}));
  ASSERT_TRUE(std::isfinite(r.measurement.angle_mean));
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("repose-pile-image-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::vector<std::string> warnings;
  const nlohmann::json j = run_images_json(r, warnings);
  write_run_images(r, dir.string());
  ASSERT_FALSE(j.contains("error")) << j.dump();
  const double image = j["angle"]["mean"].get<double>();
  std::printf(
      "600-pellet pile: profile %.3f deg (std %.2f), silhouettes %.3f deg (std %.2f), "
      "bell %.3f deg\n",
      r.measurement.angle_mean, r.measurement.angle_std, image, j["angle"]["std"].get<double>(),
      j["angle"]["gaussian"]["mean"].get<double>());
  // The silhouettes read flanks low (on draped cones of known slope by 1.5-2.5 deg at 15-20
  // deg, the profile by 0.8-1.5; docs/precision.md), and this small pile's eight named
  // directions scatter by 6.5 deg: the two agree within 2 deg.
  EXPECT_NEAR(image, r.measurement.angle_mean, 2.0);
  for (const char* d : {"+x", "-x", "+y", "-y"}) {
    EXPECT_TRUE(j["directions"][d]["mean"].is_number()) << d;
    EXPECT_GT(j["gaussian"][d]["a"].get<double>(), 0.5 * r.measurement.height * 1e3) << d;
    // The bell is centred on the cylinder's axis within a few pellets.
    EXPECT_LT(std::abs(j["gaussian"][d]["b"].get<double>()), 3 * r.measurement.mean_diameter * 1e3)
        << d;
    for (const std::string suffix : {".png", "-overlay.png"})
      EXPECT_GT(std::filesystem::file_size(dir / ("silhouette-" + std::string(d) + suffix)), 0u);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace repose
