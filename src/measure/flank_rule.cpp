// The straight part of a flank, found by the rule in flank_rule.hpp.
#include "measure/flank_rule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "numerics/line_fit.hpp"
#include "numerics/theil_sen.hpp"

namespace repose {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kWindowPasses = 2;
constexpr int kMostPoints = 64;  // more are reduced to medians in bins first

struct Points {
  std::vector<double> r, h;
};

RobustLine fit(const Points& p) {
  return fit_theil_sen(p.r, p.h);
}

Points slice(const Points& p, std::size_t first, std::size_t last) {
  Points out;
  out.r.assign(p.r.begin() + static_cast<std::ptrdiff_t>(first),
               p.r.begin() + static_cast<std::ptrdiff_t>(last));
  out.h.assign(p.h.begin() + static_cast<std::ptrdiff_t>(first),
               p.h.begin() + static_cast<std::ptrdiff_t>(last));
  return out;
}

// Dense outlines (an image's columns, a surface's cells) become one point per bin of r: the
// median r and h of the bin. The plateau search below fits one line per split, each over
// every pair of points.
Points medians_in_bins(const Points& p, double width) {
  Points out;
  for (std::size_t first = 0; first < p.r.size();) {
    const double index = std::floor(p.r[first] / width);
    std::size_t last = first + 1;
    while (last < p.r.size() && std::floor(p.r[last] / width) == index) ++last;
    const Points bin = slice(p, first, last);
    out.r.push_back(median(bin.r));
    out.h.push_back(median(bin.h));
    first = last;
  }
  return out;
}

// The flank without the pile's flat top: the split of p (sorted by r) into an inner plateau
// at its median height and an outer straight flank whose summed absolute deviation is least.
// A top that is not flat gives no plateau, or a short one.
Points without_plateau(const Points& p, int min_points) {
  double best_cost = std::numeric_limits<double>::infinity();
  std::size_t best = 0;
  for (std::size_t k = 0; k + static_cast<std::size_t>(min_points) <= p.r.size(); ++k) {
    double cost = 0;
    if (k > 0) {
      const double level = median(std::vector<double>(p.h.begin(), p.h.begin() + k));
      for (std::size_t i = 0; i < k; ++i) cost += std::fabs(p.h[i] - level);
    }
    const Points rest = slice(p, k, p.r.size());
    const RobustLine line = fit(rest);
    if (!line.valid) continue;
    for (std::size_t i = 0; i < rest.r.size(); ++i)
      cost += std::fabs(rest.h[i] - line.intercept - line.slope * rest.r[i]);
    if (cost < best_cost) {
      best_cost = cost;
      best = k;
    }
  }
  return slice(p, best, p.r.size());
}

// The contiguous run of p (sorted by r) left after dropping, from the inner end, the points
// more than `drop` below the line (the top's rounding and plateau), and from the outer end
// the points more than `drop` off it either way: below where the foot thins, above where the
// flank bends out into the run-out (a draped or heaped foot is concave).
Points window(const Points& p, const RobustLine& line, double drop) {
  auto off = [&](std::size_t k) { return p.h[k] - line.intercept - line.slope * p.r[k]; };
  std::size_t first = 0, last = p.r.size();
  while (first < last && off(first) < -drop) ++first;
  while (last > first && std::fabs(off(last - 1)) > drop) --last;
  return slice(p, first, last);
}

FlankFit invalid(int points, std::string why) {
  FlankFit f;
  f.points = points;
  f.angle_deg = f.slope = f.intercept = kNaN;
  f.why_invalid = std::move(why);
  return f;
}

double degrees_of(double slope) {
  return std::atan(std::fabs(slope)) * 180.0 / M_PI;
}

FlankFit band_fit(std::span<const double> r, std::span<const double> h, double H,
                  const FlankSettings& s) {
  std::vector<double> br, bh;
  for (std::size_t k = 0; k < r.size(); ++k)
    if (h[k] >= s.band_low * H && h[k] <= s.band_high * H) {
      br.push_back(r[k]);
      bh.push_back(h[k]);
    }
  const LineFit line = fit_line(br, bh);
  if (!line.valid || line.count < s.rule.min_points) {
    char band[64];
    std::snprintf(band, sizeof band, "%gH..%gH", s.band_low, s.band_high);
    return invalid(line.count, std::to_string(line.count) + " point(s) in the height band " + band);
  }
  FlankFit f;
  f.slope = line.slope;
  f.intercept = line.intercept;
  f.angle_deg = degrees_of(line.slope);
  f.r_min = *std::min_element(br.begin(), br.end());
  f.r_max = *std::max_element(br.begin(), br.end());
  f.points = line.count;
  f.valid = true;
  return f;
}

}  // namespace

const char* flank_method_name(FlankMethod m) {
  return m == FlankMethod::ruler ? "ruler" : "band";
}

bool parse_flank_method(const std::string& text, FlankMethod& out) {
  if (text == "ruler")
    out = FlankMethod::ruler;
  else if (text == "band")
    out = FlankMethod::band;
  else
    return false;
  return true;
}

FlankFit fit_flank(std::span<const double> r, std::span<const double> h, double H,
                   const FlankSettings& s) {
  if (s.method == FlankMethod::band) {
    if (r.size() != h.size()) throw std::invalid_argument("fit_flank: r and h differ in length");
    return band_fit(r, h, H, s);
  }
  return fit_flank_line(r, h, H, s.rule);
}

FlankRule flank_rule_for_diameter(double d) {
  return {kToeHeightD * d, kTopMarginD * d, kWindowResidualD * d, 3};
}

std::string flank_rule_problem(const FlankRule& rule) {
  if (!(rule.toe_height >= 0) || !std::isfinite(rule.toe_height))
    return "toe height must be in [0, inf)";
  if (!(rule.top_margin >= 0) || !std::isfinite(rule.top_margin))
    return "top margin must be in [0, inf)";
  if (!(rule.window_residual > 0) || !std::isfinite(rule.window_residual))
    return "window residual must be in (0, inf)";
  if (rule.min_points < 2) return "at least 2 points are needed for a line";
  return "";
}

FlankFit fit_flank_line(std::span<const double> r, std::span<const double> h, double H,
                        const FlankRule& rule) {
  if (r.size() != h.size())
    throw std::invalid_argument("fit_flank_line: " + std::to_string(r.size()) + " r values but " +
                                std::to_string(h.size()) + " h values");
  std::vector<std::size_t> order(r.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r[a] < r[b]; });
  Points all;
  for (std::size_t k : order)
    if (h[k] >= rule.toe_height && h[k] <= H - rule.top_margin) {
      all.r.push_back(r[k]);
      all.h.push_back(h[k]);
    }
  if (static_cast<int>(all.r.size()) > kMostPoints)
    all = medians_in_bins(all, rule.window_residual);
  const int between = static_cast<int>(all.r.size());
  if (between < rule.min_points)
    return invalid(between, std::to_string(between) + " point(s) between the toe and the top");

  Points flank = without_plateau(all, rule.min_points);
  RobustLine line = fit(flank);
  for (int pass = 0; pass < kWindowPasses && line.valid; ++pass) {
    const Points w = window(flank, line, rule.window_residual);
    if (static_cast<int>(w.r.size()) < rule.min_points) break;  // keep the wider fit
    const RobustLine refit = fit(w);
    if (!refit.valid) break;
    flank = w;
    line = refit;
  }
  if (!line.valid) return invalid(between, "the points between the toe and the top share one r");

  FlankFit f;
  f.slope = line.slope;
  f.intercept = line.intercept;
  f.angle_deg = degrees_of(line.slope);
  f.r_min = flank.r.front();
  f.r_max = flank.r.back();
  f.points = static_cast<int>(flank.r.size());
  f.valid = f.points >= rule.min_points;
  return f;
}

}  // namespace repose
