// One run's folder, written file by file, each atomically.
#include "io/run_folder.hpp"

#include "io/atomic_file.hpp"
#include "io/result_files.hpp"
#include "io/run_image_files.hpp"
#include "measure/measurement_json.hpp"

namespace repose {

nlohmann::json run_result_json(const PileResult& r, int threads,
                               std::vector<std::string>& image_warnings) {
  nlohmann::json result = result_to_json(r, threads);
  result["image"] = run_images_json(r, image_warnings);  // the silhouettes
  for (const auto& w : image_warnings) result["warnings"].push_back(w);
  return result;
}

nlohmann::json write_run_folder(const PileResult& r, int threads, const std::string& dir,
                                std::vector<std::string>& image_warnings) {
  const nlohmann::json result = run_result_json(r, threads, image_warnings);
  write_run_images(r, dir);
  write_file_atomically(dir + "/result.json", result.dump(2) + "\n");
  write_file_atomically(dir + "/profile.csv", profile_csv(r.measurement));
  write_file_atomically(dir + "/final.csv", final_csv(r));
  return result;
}

}  // namespace repose
