// The image pipeline, stage after stage (see pile_image.hpp).
#include "measure/image/pile_image.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "dem/errors.hpp"
#include "measure/image/mat_view.hpp"

namespace repose {
namespace {

void check_options(const PileImageOptions& o, const std::string& label, const cv::Mat& gray) {
  // 50 mm/px puts 200 m of scene on a 4000 px photo, 1e-3 mm/px only 4 mm: beyond either
  // the number is a mistake (metres for millimetres, pixels per mm for mm per pixel).
  if (!(o.mm_per_px >= kMinMmPerPx && o.mm_per_px <= kMaxMmPerPx))
    throw InputError(label + ": scale " + std::to_string(o.mm_per_px) +
                     " mm/px is outside the allowed range [0.001, 50] mm/px");
  if (o.threshold > 255 || std::isnan(o.threshold))
    throw InputError(label + ": threshold " + std::to_string(o.threshold) +
                     " is outside the allowed range [0, 255]");
  if (o.base_row >= gray.rows)
    throw InputError(label + ": base row (--base-row) " + std::to_string(o.base_row) +
                     " is outside the picture (rows 0.." + std::to_string(gray.rows) + ")");
  const FlankSettings& f = o.flank;
  if (f.method == FlankMethod::band &&
      !(f.band_low >= 0 && f.band_low < f.band_high && f.band_high <= 1))
    throw InputError(label + ": line-fit band must satisfy 0 <= low < high <= 1");
  if (f.method == FlankMethod::ruler && !flank_rule_problem(f.rule).empty())
    throw InputError(label + ": flank rule: " + flank_rule_problem(f.rule));
  if (gray.cols < 16 || gray.rows < 16)
    throw InputError(label + ": picture of " + std::to_string(gray.cols) + " x " +
                     std::to_string(gray.rows) + " px is too small (at least 16 x 16)");
}

// -1 or 1 when a pixel of the blob lies next to a filled corner on the picture's left or
// right half, else 0.
int filled_corner_touched(const cv::Mat& blob, const FilledCorners& corners) {
  if (corners.count == 0) return 0;
  cv::Mat near;
  cv::dilate(blob, near, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  const cv::Mat met = near & corners.outside;
  if (cv::countNonZero(met) == 0) return 0;
  const cv::Rect where = cv::boundingRect(met);
  return where.x + 0.5 * where.width < 0.5 * blob.cols ? -1 : 1;
}

}  // namespace

PileImageMeasurement measure_pile_image(const RasterImage& image, const PileImageOptions& o,
                                        const std::string& label) {
  const cv::Mat gray = to_gray(image);
  check_options(o, label, gray);
  PileImageMeasurement m;
  m.width = gray.cols;
  m.height = gray.rows;
  m.mm_per_px = o.mm_per_px;
  m.flank = o.flank;

  // 0. Corners an editor filled when it levelled the photo are outside the picture.
  const FilledCorners corners = find_filled_corners(gray);
  m.filled_corners = corners.count;
  // 1. The base line: given, or the plate's edge. Without either, the blob's bottom (below).
  bool have_base = false;
  if (o.base_row >= 0) {
    m.base.row0 = o.base_row;
    m.base_origin = "given";
    have_base = true;
  } else if (auto plate = find_plate_line(gray, corners)) {
    m.base = *plate;
    m.base_origin = "plate edge";
    have_base = true;
  }
  // 2. Binarize and keep the blob on the base.
  BinarizeOptions bo;
  bo.threshold = o.threshold;
  bo.polarity = o.polarity;
  const Binarized bin = binarize(gray, have_base ? &m.base : nullptr, bo, corners);
  m.threshold = bin.threshold;
  m.pile_dark = bin.pile_dark;
  const cv::Mat blob = pile_blob(bin.mask, have_base ? &m.base : nullptr);
  if (blob.empty())
    throw InputError(label + ": no pile found (no " +
                     std::string(bin.pile_dark ? "dark" : "light") +
                     " blob stands on the base line; try --threshold)");
  if (!have_base) {
    m.base = blob_bottom(blob);
    m.base_origin = "blob bottom";
  }
  const LevelFrame frame(m.base);
  m.base_row = m.base.y_at(0.5 * gray.cols);
  m.tilt_deg = frame.tilt_deg();

  cv::Rect box = cv::boundingRect(blob);
  if (box.x == 0 || box.x + box.width == gray.cols)
    throw InputError(label + ": the pile touches the picture's " +
                     std::string(box.x == 0 ? "left" : "right") +
                     " edge; its whole outline must be in view");
  if (const int side = filled_corner_touched(blob, corners))
    throw InputError(label + ": the pile touches the picture's filled corner on the " +
                     std::string(side < 0 ? "left" : "right") +
                     " (its edge before the picture was rotated); its whole outline must be "
                     "in view");
  if (box.height < 5 || box.width < 10)
    throw InputError(label + ": no pile found (the largest blob on the base is only " +
                     std::to_string(box.width) + " x " + std::to_string(box.height) + " px)");

  // 3. Outline, bell, angles.
  m.contour = upper_outline(gray, blob, bin, m.base, o.mm_per_px);
  std::vector<double> x, h;
  for (const auto& p : m.contour) {
    x.push_back(p.x_mm);
    h.push_back(p.h_mm);
  }
  m.bell = fit_bell(x, h, o.fit_offset);
  if (!m.bell.converged) m.warnings.push_back(label + ": the bell fit did not converge");
  m.gaussian = bell_angles(m.bell);
  m.line = line_angles(x, h, o.flank);
  m.pile_height_mm = m.line.height;
  m.pile_width_mm = x.back() - x.front();
  if (!m.line.left.valid || !m.line.right.valid)
    m.warnings.push_back(label + ": too few outline points for a flank line on the " +
                         std::string(!m.line.left.valid ? "left" : "right") + " flank");
  if (m.filled_corners > 0)
    m.warnings.push_back(label + ": " + std::to_string(m.filled_corners) +
                         " corner(s) filled with a flat colour (a rotated picture) were left out");
  if (std::abs(m.tilt_deg) > 3.0)
    m.warnings.push_back(label + ": the base line is tilted by " + std::to_string(m.tilt_deg) +
                         " deg; the picture was levelled by it");
  return m;
}

}  // namespace repose
