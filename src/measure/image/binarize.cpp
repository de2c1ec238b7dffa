// Thresholding, polarity, clean-up and blob selection (see binarize.hpp).
#include "measure/image/binarize.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "measure/image/otsu.hpp"

namespace repose {
namespace {

bool above_base(const BaseLine* base, int i, int j) {
  // A pixel is above the base when its centre is at least half a pixel above the line
  // (the row the line runs through belongs to the plate).
  return base == nullptr || i + 0.5 < base->y_at(j + 0.5) - 0.5;
}

double median_of_top_rows(const cv::Mat& gray, const FilledCorners& corners) {
  const int rows = std::max(2, gray.rows / 30);
  std::vector<uchar> v;
  for (int i = 0; i < std::min(rows, gray.rows); ++i)
    for (int j = 0; j < gray.cols; ++j)
      if (!corners.is_outside(i, j)) v.push_back(gray.at<uchar>(i, j));
  if (v.empty()) return 255.0;  // cannot happen: a corner is shorter than the whole edge
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

Binarized binarize(const cv::Mat& gray, const BaseLine* base, const BinarizeOptions& o,
                   const FilledCorners& corners) {
  // The histogram leaves out the plate and the 3 px above its (blurred) edge.
  std::array<double, 256> hist{};
  for (int i = 0; i < gray.rows; ++i)
    for (int j = 0; j < gray.cols; ++j)
      if (above_base(base, i + 3, j) && !corners.is_outside(i, j)) hist[gray.at<uchar>(i, j)] += 1;
  OtsuSplit split;
  if (o.threshold >= 0) {
    split = split_at(hist, o.threshold);
  } else {
    // Otsu finds the two classes; the midpoint of their means (one isodata step, repeated)
    // then sits where a blurred edge is half-way between them, which is where the outline
    // is read to a fraction of a pixel.
    split = otsu_split(hist);
    for (int k = 0; k < 10; ++k) {
      const double t = 0.5 * (split.mean_low + split.mean_high);
      if (std::abs(t - split.threshold) < 0.01) break;
      split = split_at(hist, t);
    }
  }
  Binarized b;
  b.threshold = split.threshold;
  if (o.polarity == PilePolarity::automatic)
    b.pile_dark = median_of_top_rows(gray, corners) >= b.threshold;
  else
    b.pile_dark = o.polarity == PilePolarity::dark;
  b.background_grey = b.pile_dark ? split.mean_high : split.mean_low;
  b.pile_grey = b.pile_dark ? split.mean_low : split.mean_high;

  cv::threshold(gray, b.mask, b.threshold, 255,
                b.pile_dark ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY);
  auto outside = [&](int i, int j) { return !above_base(base, i, j) || corners.is_outside(i, j); };
  if (base || corners.count > 0)
    for (int i = 0; i < b.mask.rows; ++i)
      for (int j = 0; j < b.mask.cols; ++j)
        if (outside(i, j)) b.mask.at<uchar>(i, j) = 0;
  // Opening removes specks of grain noise, closing fills pinholes in the pile; 3 px keeps
  // the outline where it is.
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3});
  cv::morphologyEx(b.mask, b.mask, cv::MORPH_OPEN, k);
  cv::morphologyEx(b.mask, b.mask, cv::MORPH_CLOSE, k);
  if (base || corners.count > 0)  // closing must not grow the pile into the plate or a corner
    for (int i = 0; i < b.mask.rows; ++i)
      for (int j = 0; j < b.mask.cols; ++j)
        if (outside(i, j)) b.mask.at<uchar>(i, j) = 0;
  return b;
}

cv::Mat pile_blob(const cv::Mat& mask, const BaseLine* base) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<char> touches(n, base == nullptr);
  if (base)
    for (int i = 0; i < labels.rows; ++i)
      for (int j = 0; j < labels.cols; ++j) {
        const int l = labels.at<int>(i, j);
        if (l > 0 && i + 0.5 >= base->y_at(j + 0.5) - 4.0) touches[l] = 1;
      }
  int best = 0, best_area = 0;
  for (int l = 1; l < n; ++l)
    if (touches[l] && stats.at<int>(l, cv::CC_STAT_AREA) > best_area) {
      best = l;
      best_area = stats.at<int>(l, cv::CC_STAT_AREA);
    }
  if (best == 0) return {};
  cv::Mat blob = labels == best;  // CV_8U 0 / 255
  return blob;
}

BaseLine blob_bottom(const cv::Mat& blob) {
  int lowest = -1;
  for (int i = blob.rows - 1; i >= 0 && lowest < 0; --i)
    if (cv::countNonZero(blob.row(i)) > 0) lowest = i;
  BaseLine l;
  l.row0 = lowest + 1.0;  // the lower boundary of the lowest pile row
  return l;
}

}  // namespace repose
