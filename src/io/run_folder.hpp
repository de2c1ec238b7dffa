// The files of one finished run in its folder: result.json (with the silhouettes' `image`
// object), profile.csv, final.csv and the silhouette pictures. `repose run` writes them for a
// single run and for each replicate.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pile/protocol.hpp"

namespace repose {

// The result.json of the run, as write_run_folder writes it; the image pipeline's warnings
// are added to `image_warnings` (and to result.json's warnings).
nlohmann::json run_result_json(const PileResult& r, int threads,
                               std::vector<std::string>& image_warnings);

// Writes the files into `dir` (which exists) and returns the result.json it wrote (see
// run_result_json).
nlohmann::json write_run_folder(const PileResult& r, int threads, const std::string& dir,
                                std::vector<std::string>& image_warnings);

}  // namespace repose
