// The options shared by `repose photo`, `repose compare` and `repose calibrate` for measuring
// lab photos, as text, and the typed spec they become (jobs/photo_job.hpp).
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "io/option_text.hpp"
#include "jobs/photo_job.hpp"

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

// The options as the typed spec of the image measurement; text that is not a number is refused
// here, ranges by the library.
inline PhotoSpec photo_spec(const PhotoArgs& a) {
  PhotoSpec s;
  auto number = [](const char* flag, const std::string& text, const char* expected) {
    return text.empty() ? std::optional<double>() : option_number(flag, text, expected);
  };
  s.mm_per_px = number("--mm-per-px", a.mm_per_px, "a scale in mm per pixel");
  s.ref_width_mm = number("--ref-width-mm", a.ref_width_mm, "a width in mm");
  if (!a.ref_x.empty()) s.ref_x = option_pair("--ref-x", a.ref_x, ',', "X1,X2 in pixels");
  s.threshold = number("--threshold", a.threshold, "a grey level in [0, 255]");
  s.pile = a.pile;
  s.base_row = number("--base-row", a.base_row, "an image row >= 0");
  s.fit_offset = a.fit_offset;
  s.band = option_pair("--band", a.band, ',', "LOW,HIGH fractions of H");
  s.particle_mm = number("--particle-mm", a.particle_mm, "a diameter in mm");
  return s;
}

}  // namespace repose::cli
