// Simulated and lab pile contours side by side: both fitted bells in one millimetre frame
// (each centred on its own b, heights from its own base), their RMS difference, the angle
// difference, and the +-1 degree band around the lab bell (bells of the lab's height a whose
// inflection-slope angle is theta_lab +- 1 deg, c = a / (tan(theta_lab -+ 1 deg) sqrt(e))).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace repose {

struct BellCurve {
  double a = 0, c = 0, d = 0;     // mm
  double angle_deg = 0;           // the headline (line-fit) angle
  double gaussian_angle_deg = 0;  // the bell's inflection-slope angle
  std::string source;             // a file name, for messages and the JSON
};

struct BellComparison {
  std::vector<double> x, sim, lab, band_low, band_high;  // mm, on one grid
  double rms_difference = 0;                             // mm, RMS of sim - lab over the grid
  double max_difference = 0;                             // mm, largest |sim - lab|
  double angle_difference = 0;                           // deg, sim - lab (headline angles)
  double gaussian_angle_difference = 0;                  // deg, sim - lab (bell inflection angles)
  double band_c_steep = 0, band_c_flat = 0;              // mm, the band's two widths
  double inside_band_fraction = 0;  // of the grid points where the sim bell is in the band
};

// The grid spans +-3.5 times the wider bell's c in `points` steps. Throws InputError for a
// bell without a positive a and c.
BellComparison compare_bells(const BellCurve& sim, const BellCurve& lab, int points = 401);

// The averaged bell of a run's result.json (its "image" object: a, c, d averaged over the
// directions), or of a photo.json. Throw InputError naming the file when the fields are missing.
BellCurve bell_from_result_json(const nlohmann::json& result, const std::string& file);
BellCurve bell_from_photo_json(const nlohmann::json& photo, const std::string& file);

nlohmann::json comparison_to_json(const BellComparison& c, const BellCurve& sim,
                                  const BellCurve& lab);
// "x_mm,sim_mm,lab_mm,band_low_mm,band_high_mm"
std::string comparison_csv(const BellComparison& c);

// The gnuplot script of the comparison's plot: the lab bell with its +-1 degree band and the
// simulated bell, from `csv` (comparison_csv's rows) in the plot's folder.
std::string comparison_plot_script(const BellComparison& c, const BellCurve& sim,
                                   const BellCurve& lab, const std::string& csv = "compare.csv");

}  // namespace repose
