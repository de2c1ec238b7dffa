// Lab photos as a job (see photo_job.hpp).
#include "jobs/photo_job.hpp"

#include <filesystem>
#include <set>

#include "dem/errors.hpp"
#include "dem/value_range.hpp"
#include "io/atomic_file.hpp"
#include "io/staged_folder.hpp"
#include "measure/image/overlay.hpp"
#include "measure/image/photo_json.hpp"

namespace repose {
namespace {
namespace fs = std::filesystem;

std::string text(double v) {
  return ValueRange::number_text(v);
}

std::string band_text(const std::pair<double, double>& b) {
  return text(b.first) + "," + text(b.second);
}

}  // namespace

PhotoScale photo_scale(const PhotoSpec& a) {
  PhotoScale s;
  if (a.mm_per_px) {
    s.mm_per_px = *a.mm_per_px;
    if (!(s.mm_per_px >= kMinMmPerPx && s.mm_per_px <= kMaxMmPerPx))
      throw InputError("--mm-per-px " + text(s.mm_per_px) +
                       ": outside the allowed range [0.001, 50] mm/px");
  }
  if (a.ref_width_mm) {
    s.ref_width_mm = *a.ref_width_mm;
    if (!(s.ref_width_mm > 0))
      throw InputError("--ref-width-mm " + text(s.ref_width_mm) + ": must be > 0 mm");
    if (!a.ref_x)
      throw InputError("--ref-width-mm needs --ref-x X1,X2 (the image columns of that width)");
  }
  if (a.ref_x) {
    if (!a.ref_width_mm)
      throw InputError("--ref-x needs --ref-width-mm W (the width in mm between the columns)");
    std::tie(s.ref_x1, s.ref_x2) = *a.ref_x;
  }
  return s;
}

PileImageOptions photo_image_options(const PhotoSpec& a) {
  PileImageOptions o;
  if (a.threshold) {
    o.threshold = *a.threshold;
    if (!(o.threshold >= 0 && o.threshold <= 255))
      throw InputError("--threshold " + text(o.threshold) + ": outside the allowed range [0, 255]");
  }
  if (a.pile == "dark")
    o.polarity = PilePolarity::dark;
  else if (a.pile == "light")
    o.polarity = PilePolarity::light;
  else if (a.pile != "auto")
    throw InputError("--pile '" + a.pile + "': expected dark, light or auto");
  if (a.base_row) {
    o.base_row = *a.base_row;
    if (!(o.base_row >= 0)) throw InputError("--base-row " + text(o.base_row) + ": must be >= 0");
  }
  o.fit_offset = a.fit_offset;
  std::tie(o.flank.band_low, o.flank.band_high) = a.band;
  if (!(o.flank.band_low >= 0 && o.flank.band_low < o.flank.band_high && o.flank.band_high <= 1))
    throw InputError("--band " + band_text(a.band) + ": expected 0 <= LOW < HIGH <= 1");
  if (a.particle_mm) {
    const double d = *a.particle_mm;
    if (!(d > 0 && d <= 1000))
      throw InputError("--particle-mm " + text(d) + ": expected a diameter in (0, 1000] mm");
    o.flank.method = FlankMethod::ruler;
    o.flank.rule = flank_rule_for_diameter(d);
  }
  return o;
}

std::vector<std::string> overlay_file_names(const std::vector<std::string>& files) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string stem = fs::path(files[k]).stem().string();
    std::string n = stem + "-overlay.png";
    if (!used.insert(n).second) {
      n = stem + "-" + std::to_string(k + 1) + "-overlay.png";
      used.insert(n);
    }
    names.push_back(n);
  }
  return names;
}

PhotoJobResult photo_job(const PhotoJobSpec& spec) {
  if (spec.images.empty()) throw InputError("photo: give one or more pictures of the pile");
  PhotoJobResult r;
  const PhotoScale scale = photo_scale(spec.photo);
  r.options = photo_image_options(spec.photo);
  r.set = measure_photo_files(spec.images, scale, r.options);
  r.photo = photo_to_json(r.set.views, r.set.files);
  for (const auto& f : r.set.files) r.names.push_back(fs::path(f).filename().string());
  if (!spec.out && !spec.default_folder) return r;
  StagedFolder folder(
      spec.out.value_or(fs::path(spec.images.front()).replace_extension().string() + "-photo"),
      "--out");
  const std::vector<std::string> overlays = overlay_file_names(r.set.files);
  for (std::size_t k = 0; k < r.set.views.size(); ++k) {
    r.photo["views"][k]["overlay"] = overlays[k];
    write_file_atomically(folder.file(overlays[k]),
                          encode_png(draw_overlay(r.set.images[k], r.set.views[k])));
  }
  write_file_atomically(folder.file("photo.json"), r.photo.dump(2) + "\n");
  write_file_atomically(folder.file("contour.csv"), contour_csv(r.set.views, r.names));
  folder.commit();
  r.folder = folder.final_path();
  return r;
}

}  // namespace repose
