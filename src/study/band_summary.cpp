// The band of consistent pairs in numbers and words (see band_summary.hpp).
#include "study/band_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace repose {
namespace {

// The value at fraction q of the sorted values (nearest rank).
double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  return v[k];
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The band's median width along one coefficient at each value of the other: on each grid
// line of constant `other`, the extent of `along` plus one grid step (a single point is one
// step wide).
template <class Along, class Other>
double width_at_fixed(const std::vector<FrictionPoint>& region, Along along, Other other,
                      double step) {
  std::map<long, std::pair<double, double>> lines;
  for (const FrictionPoint& p : region) {
    const long key = std::lround(other(p) * 1e6);
    auto [it, fresh] = lines.try_emplace(key, along(p), along(p));
    if (!fresh) {
      it->second.first = std::min(it->second.first, along(p));
      it->second.second = std::max(it->second.second, along(p));
    }
  }
  std::vector<double> widths;
  for (const auto& [key, range] : lines) widths.push_back(range.second - range.first + step);
  return median(widths);
}

CoefficientSpan span_of(const std::vector<double>& values, double box_low, double box_high,
                        double at_fixed_other) {
  CoefficientSpan s;
  s.low = percentile(values, 0.05);
  s.high = percentile(values, 0.95);
  s.min = percentile(values, 0.0);
  s.max = percentile(values, 1.0);
  s.box_fraction = (s.high - s.low) / (box_high - box_low);
  s.at_fixed_other = at_fixed_other;
  s.determined = s.box_fraction <= kDeterminedFraction;
  return s;
}

std::string number(double v, int digits = 3) {
  char s[32];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}

}  // namespace

BandSummary summarise_band(const std::vector<FrictionPoint>& region, const FrictionBox& box,
                           int grid) {
  BandSummary b;
  b.points = static_cast<int>(region.size());
  if (region.empty()) return b;
  const double ws = box.mu_s_high - box.mu_s_low, wr = box.mu_r_high - box.mu_r_low;
  const double step_s = ws / (grid - 1), step_r = wr / (grid - 1);
  // Principal axes of the points in box widths, where both coefficients weigh alike.
  double ms = 0, mr = 0;
  for (const FrictionPoint& p : region)
    ms += (p.mu_s - box.mu_s_low) / ws, mr += (p.mu_r - box.mu_r_low) / wr;
  ms /= b.points, mr /= b.points;
  double css = 0, crr = 0, csr = 0;
  for (const FrictionPoint& p : region) {
    const double x = (p.mu_s - box.mu_s_low) / ws - ms, y = (p.mu_r - box.mu_r_low) / wr - mr;
    css += x * x, crr += y * y, csr += x * y;
  }
  const double theta = 0.5 * std::atan2(2 * csr, css - crr);
  b.direction_mu_s = std::cos(theta);
  b.direction_mu_r = std::sin(theta);
  b.slope = std::abs(b.direction_mu_s) < 1e-12 ? INFINITY
                                               : b.direction_mu_r * wr / (b.direction_mu_s * ws);
  std::vector<std::pair<double, std::size_t>> along;
  std::vector<double> across, s, r;
  for (std::size_t k = 0; k < region.size(); ++k) {
    const double x = (region[k].mu_s - box.mu_s_low) / ws - ms;
    const double y = (region[k].mu_r - box.mu_r_low) / wr - mr;
    along.push_back({x * b.direction_mu_s + y * b.direction_mu_r, k});
    across.push_back(-x * b.direction_mu_r + y * b.direction_mu_s);
    s.push_back(region[k].mu_s);
    r.push_back(region[k].mu_r);
  }
  std::sort(along.begin(), along.end());
  const auto at = [&](double q) {
    return along[static_cast<std::size_t>(std::lround(q * static_cast<double>(along.size() - 1)))];
  };
  b.end_low = region[at(0.05).second];
  b.end_high = region[at(0.95).second];
  b.length = at(0.95).first - at(0.05).first;
  b.width = percentile(across, 0.95) - percentile(across, 0.05);
  b.mu_s = span_of(s, box.mu_s_low, box.mu_s_high,
                   width_at_fixed(
                       region, [](const FrictionPoint& p) { return p.mu_s; },
                       [](const FrictionPoint& p) { return p.mu_r; }, step_s));
  b.mu_r = span_of(r, box.mu_r_low, box.mu_r_high,
                   width_at_fixed(
                       region, [](const FrictionPoint& p) { return p.mu_r; },
                       [](const FrictionPoint& p) { return p.mu_s; }, step_r));
  return b;
}

std::string band_in_words(const BandSummary& b, const FrictionBox& box, const std::string& pair) {
  if (b.points == 0)
    return "No pair of the box is consistent with the target: it lies outside the box's angles "
           "or the surface is too uncertain there.";
  const std::string s = "μs " + pair, r = "μr " + pair;
  auto range = [](const CoefficientSpan& c) { return number(c.low) + "–" + number(c.high); };
  auto of_box = [](const CoefficientSpan& c) {
    return number(100 * c.box_fraction, 0) + " % of the box";
  };
  if (b.mu_s.determined && b.mu_r.determined)
    return "Both coefficients are determined: " + s + " " + range(b.mu_s) + " and " + r + " " +
           range(b.mu_r) + " (5–95 % of the band's points).";
  if (b.mu_s.determined)
    return s + " is determined: " + range(b.mu_s) + " (5–95 % of the band's points, " +
           of_box(b.mu_s) + ") whatever " + r + "; " + r + " is not: the band spans " +
           range(b.mu_r) + " (" + of_box(b.mu_r) + "'s " + number(box.mu_r_low) + "–" +
           number(box.mu_r_high) + ").";
  if (b.mu_r.determined)
    return r + " is determined: " + range(b.mu_r) + " (5–95 % of the band's points, " +
           of_box(b.mu_r) + ") whatever " + s + "; " + s + " is not: the band spans " +
           range(b.mu_s) + " (" + of_box(b.mu_s) + "'s " + number(box.mu_s_low) + "–" +
           number(box.mu_s_high) + ").";
  if (b.width > kFilledWidth) {
    // A patch, not a band: what it says is where it ends inside the box.
    std::string bounds;
    auto bound = [&](const char* name, const CoefficientSpan& c, double low, double high) {
      const double step = 0.1 * (high - low);  // a patch this near an edge reaches it
      std::string t;
      if (c.min > low + step) t += std::string(name) + " at least " + number(c.min);
      if (c.max < high - step)
        t += (t.empty() ? std::string(name) + " at most " : std::string(" and at most ")) +
             number(c.max);
      if (!t.empty()) bounds += (bounds.empty() ? "" : ", ") + t;
    };
    bound("μs", b.mu_s, box.mu_s_low, box.mu_s_high);
    bound("μr", b.mu_r, box.mu_r_low, box.mu_r_high);
    return "Neither coefficient is determined" +
           (bounds.empty() ? std::string() : ", but the angle bounds them: " + bounds) +
           ". The consistent pairs fill a broad patch of the box rather than a band (μs " +
           range(b.mu_s) + ", " + of_box(b.mu_s) + "; μr " + range(b.mu_r) + ", " + of_box(b.mu_r) +
           "): the angle changes little across it, so more runs or replicates narrow it only "
           "a little; a second observable (a lab contour, another lift speed or base) tells "
           "its pairs apart.";
  }
  std::string w = "Neither coefficient is determined by this angle alone: the band runs from (μs " +
                  number(b.end_low.mu_s) + ", μr " + number(b.end_low.mu_r) + ") to (μs " +
                  number(b.end_high.mu_s) + ", μr " + number(b.end_high.mu_r) + ")";
  if (std::isfinite(b.slope))
    w += ", μr " + std::string(b.slope < 0 ? "falling" : "rising") + " by " +
         number(std::abs(0.1 * b.slope)) + " per 0.1 of μs";
  w += ". What the angle fixes is their combination: at a given μr the consistent μs span " +
       number(b.mu_s.at_fixed_other) + ", at a given μs the consistent μr span " +
       number(b.mu_r.at_fixed_other) +
       ". A second observable (a lab contour, another lift speed or base) picks a point along "
       "the band.";
  return w;
}

}  // namespace repose
