// The angle of repose as a person with a ruler takes it from a photo: the slope of the
// straight part of the flank, between the run-out toe and the top. One rule, shared by the
// profile method (points are bins, lengths in m) and the silhouettes (outline columns, mm):
//   1. leave out the toe (points lower than toe_height) and the top (higher than
//      H - top_margin);
//   2. split off a flat top: the inner points that sit better at one height than on the
//      line through the rest (least absolute deviation), then fit a Theil–Sen line to the
//      rest;
//   3. narrow the window along r: from the inner end, drop the points that lie more than
//      window_residual below that line (the top's rounding and plateau), from the outer end
//      those more than window_residual below or above it (the thinning foot, and the foot
//      bending out into the run-out), and refit; twice.
// Loose grains on the flank and missing surface particles inside the window are outliers
// the Theil–Sen fit ignores. The band rule, a least-squares line over the heights in
// [band_low H, band_high H], stays beside it for comparison: it is the common textbook rule
// and biased low on piles with a run-out toe or a flat top.
#pragma once

#include <span>
#include <string>

namespace repose {

struct FlankRule {
  double toe_height = 0;       // points below this height are the run-out toe
  double top_margin = 0;       // points above H - top_margin are the top
  double window_residual = 0;  // the window ends where points drop this far below the line
  int min_points = 3;          // fewer in the final window make the flank invalid
};

// The rule's lengths in grain diameters d: the toe 1.2 d (a grain lying on the base reaches
// d, one resting on another about 1.8 d), no top margin (the plateau split finds a flat
// top), the window d / 2. Every default (profile, silhouettes, scenario keys) takes these.
inline constexpr double kToeHeightD = 1.2, kTopMarginD = 0.0, kWindowResidualD = 0.5;

// The rule for particles of diameter d, with the lengths above.
FlankRule flank_rule_for_diameter(double d);

struct FlankFit {
  double slope = 0;             // dh/dr, negative on a pile (r grows away from the apex)
  double intercept = 0;         // h of the line at r = 0
  double angle_deg = 0;         // atan(|slope|); NaN when invalid
  double r_min = 0, r_max = 0;  // the window the final line was fitted over
  int points = 0;               // points in that window
  bool valid = false;
  std::string why_invalid;  // what left too few points, when invalid
  double h_at(double r) const { return intercept + slope * r; }
};

enum class FlankMethod { ruler, band };

// "ruler" / "band"; parse returns false for anything else.
const char* flank_method_name(FlankMethod m);
bool parse_flank_method(const std::string& text, FlankMethod& out);

struct FlankSettings {
  FlankMethod method = FlankMethod::ruler;
  FlankRule rule;                          // for ruler
  double band_low = 0.2, band_high = 0.8;  // for band, fractions of H
};

// r: distance from the apex along the flank (any order), h: height above the base, H: the
// pile height; r and h of the same length (std::invalid_argument if not).
FlankFit fit_flank_line(std::span<const double> r, std::span<const double> h, double H,
                        const FlankRule& rule);

// The line of either method; the band's invalid fits say which band was short.
FlankFit fit_flank(std::span<const double> r, std::span<const double> h, double H,
                   const FlankSettings& settings);

// The rule's parameters checked: finite, toe_height >= 0, top_margin >= 0, window_residual
// > 0, min_points >= 2. Returns an empty string or what is wrong.
std::string flank_rule_problem(const FlankRule& rule);

}  // namespace repose
