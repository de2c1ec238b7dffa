// The image files of a finished run: the four silhouettes of the final pile that
// simulate_pile measured like lab photos (moving particles only, above the base the profile
// method used, around its axis), written as silhouette-<dir>.png and
// silhouette-<dir>-overlay.png into the run folder; returns the `image` object of result.json.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "pile/protocol.hpp"

namespace repose {

// The `image` object of the run's result.json, with the names of the files that
// write_run_images writes. A pile the pipeline could not measure (e.g. spread into a single
// layer) did not fail the run: the object then holds {"error": message} (already among the
// run's warnings). The image pipeline's warnings are added to `warnings`.
nlohmann::json run_images_json(const PileResult& r, std::vector<std::string>& warnings);

// Writes the silhouette pictures into `dir`.
void write_run_images(const PileResult& r, const std::string& dir);

}  // namespace repose
