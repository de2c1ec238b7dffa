// Reading and measuring photos (see photo_set.hpp).
#include "measure/image/photo_set.hpp"

#include <cmath>

#include "dem/errors.hpp"

namespace repose {
namespace {

double resolve_scale(const PhotoScale& s, const RasterImage& img, const std::string& file) {
  const bool direct = s.mm_per_px != 0, ref = s.ref_width_mm != 0;
  if (direct && ref)
    throw InputError("give the scale once: --mm-per-px or --ref-width-mm with --ref-x, not both");
  if (!direct && !ref)
    throw InputError("a scale is needed: --mm-per-px S, or --ref-width-mm W with --ref-x X1,X2");
  if (direct) {
    if (!(s.mm_per_px >= kMinMmPerPx && s.mm_per_px <= kMaxMmPerPx))
      throw InputError("--mm-per-px " + std::to_string(s.mm_per_px) +
                       ": outside the allowed range [0.001, 50] mm/px");
    return s.mm_per_px;
  }
  if (!(s.ref_width_mm > 0))
    throw InputError("--ref-width-mm " + std::to_string(s.ref_width_mm) + ": must be > 0 mm");
  for (double x : {s.ref_x1, s.ref_x2})
    if (!(x >= 0 && x <= img.width))
      throw InputError("--ref-x " + std::to_string(x) + " is outside the picture " + file +
                       " (columns 0.." + std::to_string(img.width) + ")");
  const double span = std::abs(s.ref_x2 - s.ref_x1);
  if (span < 2)
    throw InputError("--ref-x " + std::to_string(s.ref_x1) + "," + std::to_string(s.ref_x2) +
                     ": the two positions must be at least 2 px apart");
  const double mm_per_px = s.ref_width_mm / span;
  if (!(mm_per_px >= kMinMmPerPx && mm_per_px <= kMaxMmPerPx))
    throw InputError("--ref-width-mm / --ref-x give " + std::to_string(mm_per_px) +
                     " mm/px, outside the allowed range [0.001, 50] mm/px");
  return mm_per_px;
}

}  // namespace

PhotoSet measure_photo_files(const std::vector<std::string>& files, const PhotoScale& scale,
                             const PileImageOptions& options) {
  if (files.empty()) throw InputError("no image files given");
  PhotoSet set;
  for (const auto& f : files) {
    RasterImage img = read_image_file(f);
    PileImageOptions o = options;
    o.mm_per_px = resolve_scale(scale, img, f);
    set.views.push_back(measure_pile_image(img, o, "image file '" + f + "'"));
    set.images.push_back(std::move(img));
    set.files.push_back(f);
  }
  return set;
}

}  // namespace repose
