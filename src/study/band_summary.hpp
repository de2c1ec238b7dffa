// What one lab angle leaves of two coefficients, in numbers and words: the band of pairs
// consistent with it summarised by its principal direction, its two ends, its length and
// width, and for each coefficient the range the band spans and its width at a fixed value of
// the other, so that a report says which coefficient the angle determines (and within what
// range) and which it does not, where a bounding box reads as "anything goes".
#pragma once

#include <string>
#include <vector>

#include "study/candidate_region.hpp"
#include "study/response_surface.hpp"

namespace repose {

struct CoefficientSpan {
  double low = 0, high = 0;   // the 5th and 95th percentiles over the band's points
  double min = 0, max = 0;    // the smallest and largest over them
  double box_fraction = 0;    // (high - low) over the box's width
  double at_fixed_other = 0;  // the band's median width at one value of the other coefficient
  bool determined = false;    // box_fraction <= kDeterminedFraction
};

struct BandSummary {
  int points = 0;
  // The principal direction (unit, in box widths: mu_s, mu_r) and d mu_r / d mu_s along it.
  double direction_mu_s = 0, direction_mu_r = 0, slope = 0;
  FrictionPoint end_low, end_high;  // the points at the 5th and 95th percentile along it
  double length = 0, width = 0;     // in box widths, 5th to 95th percentile along and across
  CoefficientSpan mu_s, mu_r;
};

// A coefficient whose band covers at most this fraction of its box is "determined".
inline constexpr double kDeterminedFraction = 0.4;
// A band wider than this (in box widths, across its direction) is no band: it fills the box.
inline constexpr double kFilledWidth = 0.5;

// The summary of grid points (of a grid whose steps are the box's width / (grid - 1)); all
// zero for no point.
BandSummary summarise_band(const std::vector<FrictionPoint>& region, const FrictionBox& box,
                           int grid);

// The answer in a sentence or three: which coefficient is determined and within what range,
// which is not, how the two trade along the band. `pair` names the pair ("glass–aluminium").
std::string band_in_words(const BandSummary& band, const FrictionBox& box, const std::string& pair);

}  // namespace repose
