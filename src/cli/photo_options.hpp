// The options shared by `repose photo` and `repose compare` for measuring lab photos.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/arg_parsing.hpp"
#include "measure/image/photo_set.hpp"

namespace repose::cli {

// Numbers are kept as text so that "not given" and "given as 0" differ, and every value is
// checked with a message naming its flag.
struct PhotoArgs {
  std::string mm_per_px;
  std::string ref_width_mm;
  std::string ref_x;
  std::string threshold;
  std::string pile = "auto";
  std::string base_row;
  bool fit_offset = false;
  std::string band = "0.2,0.8";
  std::string particle_mm;
};

inline void add_photo_options(CLI::App* c, PhotoArgs& a) {
  c->add_option("--mm-per-px", a.mm_per_px, "scale in mm per pixel, in [0.001, 50]");
  c->add_option("--ref-width-mm", a.ref_width_mm,
                "a known width in mm between the --ref-x columns");
  c->add_option("--ref-x", a.ref_x, "X1,X2: the image columns (px) of that known width");
  c->add_option("--threshold", a.threshold, "grey threshold in [0, 255] (default: Otsu)");
  c->add_option("--pile", a.pile, "dark, light or auto: the pile against the background")
      ->capture_default_str();
  c->add_option("--base-row", a.base_row, "image row of the base top (default: found)");
  c->add_flag("--fit-offset", a.fit_offset, "fit h = a exp(...) + d instead of d = 0");
  c->add_option("--band", a.band, "line-fit band LOW,HIGH as fractions of the pile height")
      ->capture_default_str();
  c->add_option("--particle-mm", a.particle_mm,
                "the grains' diameter in mm, in (0, 1000]: fit the straight part of each flank "
                "(the ruler rule) instead of the --band");
}

// One overlay name per picture: <stem>-overlay.png, numbered when two stems are the same.
inline std::vector<std::string> overlay_file_names(const std::vector<std::string>& files) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string stem = std::filesystem::path(files[k]).stem().string();
    std::string n = stem + "-overlay.png";
    if (!used.insert(n).second) {
      n = stem + "-" + std::to_string(k + 1) + "-overlay.png";
      used.insert(n);
    }
    names.push_back(n);
  }
  return names;
}

inline PhotoScale photo_scale(const PhotoArgs& a) {
  PhotoScale s;
  if (!a.mm_per_px.empty()) {
    s.mm_per_px = parse_flag_number("--mm-per-px", a.mm_per_px, "a scale in mm per pixel");
    if (!(s.mm_per_px >= kMinMmPerPx && s.mm_per_px <= kMaxMmPerPx))
      throw InputError("--mm-per-px " + a.mm_per_px +
                       ": outside the allowed range [0.001, 50] mm/px");
  }
  if (!a.ref_width_mm.empty()) {
    s.ref_width_mm = parse_flag_number("--ref-width-mm", a.ref_width_mm, "a width in mm");
    if (!(s.ref_width_mm > 0))
      throw InputError("--ref-width-mm " + a.ref_width_mm + ": must be > 0 mm");
    if (a.ref_x.empty())
      throw InputError("--ref-width-mm needs --ref-x X1,X2 (the image columns of that width)");
  }
  if (!a.ref_x.empty()) {
    if (a.ref_width_mm.empty())
      throw InputError("--ref-x needs --ref-width-mm W (the width in mm between the columns)");
    std::tie(s.ref_x1, s.ref_x2) = parse_flag_pair("--ref-x", a.ref_x, "X1,X2 in pixels");
  }
  return s;
}

inline PileImageOptions photo_image_options(const PhotoArgs& a) {
  PileImageOptions o;
  if (!a.threshold.empty()) {
    o.threshold = parse_flag_number("--threshold", a.threshold, "a grey level in [0, 255]");
    if (!(o.threshold >= 0 && o.threshold <= 255))
      throw InputError("--threshold " + a.threshold + ": outside the allowed range [0, 255]");
  }
  if (a.pile == "dark")
    o.polarity = PilePolarity::dark;
  else if (a.pile == "light")
    o.polarity = PilePolarity::light;
  else if (a.pile != "auto")
    throw InputError("--pile '" + a.pile + "': expected dark, light or auto");
  if (!a.base_row.empty()) {
    o.base_row = parse_flag_number("--base-row", a.base_row, "an image row >= 0");
    if (o.base_row < 0) throw InputError("--base-row " + a.base_row + ": must be >= 0");
  }
  o.fit_offset = a.fit_offset;
  std::tie(o.flank.band_low, o.flank.band_high) =
      parse_flag_pair("--band", a.band, "LOW,HIGH fractions of H");
  if (!(o.flank.band_low >= 0 && o.flank.band_low < o.flank.band_high && o.flank.band_high <= 1))
    throw InputError("--band " + a.band + ": expected 0 <= LOW < HIGH <= 1");
  if (!a.particle_mm.empty()) {
    const double d = parse_flag_number("--particle-mm", a.particle_mm, "a diameter in mm");
    if (!(d > 0 && d <= 1000))
      throw InputError("--particle-mm " + a.particle_mm + ": expected a diameter in (0, 1000] mm");
    o.flank.method = FlankMethod::ruler;
    o.flank.rule = flank_rule_for_diameter(d);
  }
  return o;
}

}  // namespace repose::cli
