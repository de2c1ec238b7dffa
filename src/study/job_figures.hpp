// The figures of one finished run of a sweep, a calibration or a speed study, read from its
// job folder's result.json: the one reader of a job's result, so that the sweep's tables, the
// calibration's data and the speed study's rows take the same numbers from the same fields.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace repose {

struct JobFigures {
  bool finished = false;  // the folder holds a result.json
  // NaN where the result has no such figure.
  double angle = NAN, angle_std = NAN;          // degrees, angle.mean and angle.std
  double directions[4] = {NAN, NAN, NAN, NAN};  // degrees, +x, -x, +y, -y
  double image_angle = NAN;                     // degrees, the silhouettes' image.angle.mean
  // mm, image.gaussian's a and c averaged over the views that have them.
  double bell_a = NAN, bell_c = NAN;
  double height = NAN, base_radius = NAN;  // m, pile.height and pile.base_radius
  double wall_seconds = NAN;
  std::vector<std::string> warnings;
};

// The names of JobFigures::directions, in order.
inline constexpr const char* kJobDirections[4] = {"+x", "-x", "+y", "-y"};

// A job folder's figures; finished false (and all NaN) without a result.json. Throws
// InputError naming the file when it is not JSON.
JobFigures read_job_figures(const std::string& folder);

// The finished jobs (folders holding a result.json) anywhere under dir; 0 when it is absent.
int finished_jobs_under(const std::string& dir);

}  // namespace repose
