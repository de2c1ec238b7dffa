// Silhouette rendering by exact disc coverage of pixel centres (no anti-aliasing): a pixel
// is pile when its centre lies inside the projection of some sphere above the base.
#include "measure/image/silhouette_render.hpp"

#include <algorithm>
#include <cmath>

#include "dem/errors.hpp"

namespace repose {
namespace {

struct ViewAxes {
  double rx, ry;  // horizontal unit vector of the image's right-hand side
  const char* right;
  const char* left;
};

// The camera stands on the `view` side looking at the axis, z up; its right-hand side is
// forward x up with forward = -view.
ViewAxes view_axes(const std::string& view) {
  if (view == "+x") return {0, 1, "+y", "-y"};
  if (view == "-x") return {0, -1, "-y", "+y"};
  if (view == "+y") return {-1, 0, "-x", "+x"};
  if (view == "-y") return {1, 0, "+x", "-x"};
  throw InputError("silhouette view '" + view + "': expected +x, -x, +y or -y");
}

}  // namespace

Silhouette render_silhouette(const PileSample& sample, const SilhouetteOptions& o) {
  if (sample.centre.empty() || sample.centre.size() != sample.radius.size())
    throw InputError("silhouette: the pile has no particles");
  const ViewAxes ax = view_axes(o.view);
  double d_sum = 0, s_min = 1e300, s_max = -1e300, top = 0;
  for (std::size_t k = 0; k < sample.centre.size(); ++k) {
    const Vec3& c = sample.centre[k];
    const double r = sample.radius[k];
    const double s = (c.x - o.axis_x) * ax.rx + (c.y - o.axis_y) * ax.ry;
    d_sum += 2 * r;
    s_min = std::min(s_min, s - r);
    s_max = std::max(s_max, s + r);
    top = std::max(top, c.z + r - o.base_z);
  }
  const double d_mean = d_sum / static_cast<double>(sample.centre.size());
  const double mm_per_px = o.mm_per_px > 0 ? o.mm_per_px : 1e3 * d_mean / 20.0;
  if (!(mm_per_px > 0) || !std::isfinite(mm_per_px))
    throw InputError("silhouette: mm_per_px must be > 0");
  const double px_per_m = 1e3 / mm_per_px;
  const double w_px = (s_max - s_min) * px_per_m + 2.0 * o.margin_px;
  const double h_px = std::max(0.0, top) * px_per_m + o.margin_px + o.plate_px;
  if (w_px > 20000 || h_px > 20000)
    throw InputError("silhouette: " + std::to_string(mm_per_px) +
                     " mm/px makes the image larger than 20000 px; choose a coarser scale");

  Silhouette out;
  out.view = o.view;
  out.right_dir = std::string(ax.right);
  out.left_dir = std::string(ax.left);
  out.mm_per_px = mm_per_px;
  RasterImage& img = out.image;
  img.width = static_cast<int>(std::ceil(w_px));
  img.height = static_cast<int>(std::ceil(h_px));
  img.channels = 1;
  img.pixels.assign(static_cast<std::size_t>(img.width) * img.height, 255);
  out.base_row = img.height - o.plate_px;
  out.origin_px = o.margin_px - s_min * px_per_m;
  for (int i = static_cast<int>(out.base_row); i < img.height; ++i)
    std::fill_n(img.pixels.begin() + static_cast<std::ptrdiff_t>(i) * img.width, img.width, 128);

  for (std::size_t k = 0; k < sample.centre.size(); ++k) {
    const Vec3& c = sample.centre[k];
    const double cx =
        out.origin_px + ((c.x - o.axis_x) * ax.rx + (c.y - o.axis_y) * ax.ry) * px_per_m;
    const double cy = out.base_row - (c.z - o.base_z) * px_per_m;
    const double r = sample.radius[k] * px_per_m;
    // Rows whose centre (i + 0.5) is inside the disc, clipped to the part above the base.
    const int i0 = std::max(0, static_cast<int>(std::ceil(cy - r - 0.5)));
    const int i1 =
        std::min(static_cast<int>(out.base_row) - 1, static_cast<int>(std::floor(cy + r - 0.5)));
    for (int i = i0; i <= i1; ++i) {
      const double dy = i + 0.5 - cy, half = std::sqrt(std::max(0.0, r * r - dy * dy));
      const int j0 = std::max(0, static_cast<int>(std::ceil(cx - half - 0.5)));
      const int j1 = std::min(img.width - 1, static_cast<int>(std::floor(cx + half - 0.5)));
      if (j1 >= j0)
        std::fill_n(img.pixels.begin() + static_cast<std::ptrdiff_t>(i) * img.width + j0,
                    j1 - j0 + 1, 0);
    }
  }
  return out;
}

}  // namespace repose
