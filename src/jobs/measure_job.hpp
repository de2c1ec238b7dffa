// The measurement of a final pile as a job: a particle table (read from our final.csv, a
// LIGGGHTS dump or a CSV export, or given in memory) measured by the profile method with its
// options checked, around the pile's axis (the centroid unless given) above its base (the top
// of the frozen base, else the lowest particle bottom, unless given), and by its silhouettes;
// measure.json and profile.csv into a new folder, by default `measure/` beside the file:
// never over a run's own profile.csv, which must keep matching its result.json. `repose
// measure` and the Python module's measure() are this call.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "io/particle_table_reader.hpp"
#include "measure/profile_angle.hpp"

namespace repose {

struct MeasureJobSpec {
  std::string file;                               // the particle file (unless `table` is given)
  std::optional<ParticleTable> table;             // the particles in memory
  std::optional<std::pair<double, double>> axis;  // X, Y in m; unset: the pile's centroid
  std::optional<double> base_z;                   // m; unset: found
  std::string flank = "ruler";                    // ruler or band
  double toe = ProfileOptions{}.toe_height;       // ruler: mean diameters
  double window = ProfileOptions{}.window_residual;
  std::pair<double, double> band{0.2, 0.8};  // band: fractions of the pile height
  double slab = ProfileOptions{}.slab_half_width;
  double bin = ProfileOptions{}.bin_width;
  bool four_directions = false;
  int azimuths = ProfileOptions{}.azimuths;
  int bin_phases = ProfileOptions{}.bin_phases;
  bool exclude_frozen = true;
  // The folder. Unset: with default_folder <the file's folder>/measure, else nothing is written.
  std::optional<std::string> out;
  bool default_folder = false;
};

struct MeasureJobResult {
  PileMeasurement measurement;
  ProfileOptions options;   // as measured (axis and base filled in)
  std::string axis_origin;  // "given" or "centroid of the pile"
  std::string base_origin;  // "given", "top of the frozen base" or "lowest particle bottom"
  std::string format;       // the table's
  std::size_t particles = 0, measured = 0, frozen = 0;
  nlohmann::json image;  // the silhouettes' measurement, or {"error": ...}
  nlohmann::json json;   // measure.json, whether written or not
  std::string folder;    // "" when nothing was written
};

// Throws InputError naming the option (as the command line spells it) for a bad value, and the
// file for a bad file; creates nothing then.
MeasureJobResult measure_job(const MeasureJobSpec& spec);

}  // namespace repose
