// A job's result.json as figures (see job_figures.hpp).
#include "study/job_figures.hpp"

#include <filesystem>

#include "io/json_file.hpp"

namespace repose {
namespace {

// The mean over the views of one bell parameter ("a" or "c"), over the views that have it.
double bell_mean(const nlohmann::json& result, const char* parameter) {
  if (!result.contains("image") || !result["image"].is_object() ||
      !result["image"].contains("gaussian") || !result["image"]["gaussian"].is_object())
    return NAN;
  double sum = 0;
  int n = 0;
  for (const auto& [view, bell] : result["image"]["gaussian"].items()) {
    const double v = json_number_at(bell, {parameter});
    if (std::isfinite(v)) sum += v, ++n;
  }
  return n > 0 ? sum / n : NAN;
}

}  // namespace

int finished_jobs_under(const std::string& dir) {
  if (!std::filesystem::exists(dir)) return 0;
  int n = 0;
  for (const auto& f : std::filesystem::recursive_directory_iterator(dir))
    if (f.path().filename() == "result.json") ++n;
  return n;
}

JobFigures read_job_figures(const std::string& folder) {
  JobFigures f;
  const std::filesystem::path file = std::filesystem::path(folder) / "result.json";
  if (!std::filesystem::exists(file)) return f;
  const nlohmann::json r = read_json(file.string());
  f.finished = true;
  f.angle = json_number_at(r, {"angle", "mean"});
  f.angle_std = json_number_at(r, {"angle", "std"});
  for (int k = 0; k < 4; ++k)
    f.directions[k] = json_number_at(r, {"angle", "directions", kJobDirections[k]});
  f.image_angle = json_number_at(r, {"image", "angle", "mean"});
  f.bell_a = bell_mean(r, "a");
  f.bell_c = bell_mean(r, "c");
  f.height = json_number_at(r, {"pile", "height"});
  f.base_radius = json_number_at(r, {"pile", "base_radius"});
  f.wall_seconds = json_number_at(r, {"wall_seconds"});
  if (r.contains("warnings") && r["warnings"].is_array())
    for (const auto& w : r["warnings"])
      if (w.is_string()) f.warnings.push_back(w.get<std::string>());
  return f;
}

}  // namespace repose
