// Lab photos as a job: the options of the image measurement as typed values with their checks
// (the scale, the threshold, the pile's polarity, the base row, the flank rule), and the
// measurement of one pile's pictures into photo.json, contour.csv and an overlay per picture,
// written all or nothing. `repose photo`, the lab pile of `repose calibrate` and `repose
// compare`, and the Python module's photo() use it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "measure/image/photo_set.hpp"

namespace repose {

// Every field unset means the measurement's default.
struct PhotoSpec {
  std::optional<double> mm_per_px;                 // in [0.001, 50]
  std::optional<double> ref_width_mm;              // > 0, with ref_x
  std::optional<std::pair<double, double>> ref_x;  // image columns (px) of that width
  std::optional<double> threshold;                 // grey level in [0, 255]; unset: Otsu
  std::string pile = "auto";                       // dark, light or auto
  std::optional<double> base_row;                  // >= 0; unset: found
  bool fit_offset = false;
  std::pair<double, double> band{0.2, 0.8};  // line-fit band, fractions of the pile height
  std::optional<double> particle_mm;         // (0, 1000]: the ruler rule instead of the band
};

// Each throws InputError naming the option (as the command line spells it) and its range.
PhotoScale photo_scale(const PhotoSpec& s);
PileImageOptions photo_image_options(const PhotoSpec& s);

// One overlay name per picture: <stem>-overlay.png, numbered when two stems are the same.
std::vector<std::string> overlay_file_names(const std::vector<std::string>& files);

struct PhotoJobSpec {
  std::vector<std::string> images;
  PhotoSpec photo;
  // The folder. Unset: with default_folder <first image without its extension>-photo, else
  // nothing is written.
  std::optional<std::string> out;
  bool default_folder = false;
};

struct PhotoJobResult {
  PhotoSet set;
  PileImageOptions options;
  nlohmann::json photo;            // photo.json, whether written or not
  std::vector<std::string> names;  // the pictures' file names
  std::string folder;              // "" when nothing was written
};

// Everything is measured before anything is written: bad input leaves no folder behind.
PhotoJobResult photo_job(const PhotoJobSpec& spec);

}  // namespace repose
