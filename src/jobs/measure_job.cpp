// The measurement of a final pile as a job (see measure_job.hpp).
#include "jobs/measure_job.hpp"

#include <filesystem>

#include "dem/errors.hpp"
#include "dem/value_range.hpp"
#include "io/atomic_file.hpp"
#include "io/staged_folder.hpp"
#include "measure/image/run_silhouettes.hpp"
#include "measure/measurement_json.hpp"
#include "measure/pile_selection.hpp"
#include "pile/scenario_keys.hpp"

namespace repose {
namespace {

// An option against the range of the scenario key it stands for, so that a message names the
// option (the profile method's own checks name its fields).
void check_option(const char* option, double value, const char* scenario_key) {
  const ScenarioKey* k = find_scenario_key(scenario_key);
  if (k->range.contains(value)) return;
  throw InputError(std::string(option) + " " + ValueRange::number_text(value) +
                   " is out of range; allowed " + k->allowed() + " (as the scenario key '" +
                   scenario_key + "')");
}

void check_spec(const MeasureJobSpec& a) {
  check_option("--slab", a.slab, "measure.slab_half_width");
  check_option("--bin", a.bin, "measure.bin_width");
  check_option("--toe", a.toe, "measure.toe_height");
  check_option("--window", a.window, "measure.window_residual");
  const auto [low, high] = a.band;
  if (!(low >= 0 && low < high && high <= 1))
    throw InputError("--band " + ValueRange::number_text(low) + "," +
                     ValueRange::number_text(high) +
                     ": allowed LOW,HIGH with 0 <= LOW < HIGH <= 1");
  if (a.azimuths < 8 || a.azimuths > 720 || a.azimuths % 8 != 0)
    throw InputError("--azimuths " + std::to_string(a.azimuths) +
                     ": allowed multiples of 8 in [8, 720]");
  if (a.bin_phases < 1 || a.bin_phases > 16)
    throw InputError("--bin-phases " + std::to_string(a.bin_phases) + ": allowed [1, 16]");
}

}  // namespace

MeasureJobResult measure_job(const MeasureJobSpec& a) {
  std::optional<std::string> out = a.out;
  if (!out && a.default_folder)
    out = (std::filesystem::path(a.file).parent_path() / "measure").string();
  if (out) checked_output_folder(*out, "--out");  // refuse at once, before reading the file
  check_spec(a);
  const ParticleTable table = a.table ? *a.table : read_particle_table(a.file);
  MeasureJobResult r;
  r.format = table.format;
  r.particles = table.centre.size();
  for (int f : table.frozen) r.frozen += f != 0;
  const PileSample pile = pile_particles(table, a.exclude_frozen);
  r.measured = pile.centre.size();

  ProfileOptions& o = r.options;
  o.slab_half_width = a.slab;
  o.bin_width = a.bin;
  o.diagonals = !a.four_directions;
  o.azimuths = a.azimuths;
  o.bin_phases = a.bin_phases;
  if (!parse_flank_method(a.flank, o.method))
    throw InputError("--flank '" + a.flank + "': expected ruler or band");
  o.toe_height = a.toe;
  o.window_residual = a.window;
  std::tie(o.band_low, o.band_high) = a.band;
  r.base_origin = "given";
  if (a.base_z) {
    o.base_z = *a.base_z;
  } else {
    o.base_z = auto_base_z(table);
    r.base_origin = r.frozen > 0 ? "top of the frozen base" : "lowest particle bottom";
  }
  r.axis_origin = "given";
  if (a.axis) {
    std::tie(o.axis_x, o.axis_y) = *a.axis;
  } else {
    // The centroid of the pile itself: a particle that rolled away does not pull it.
    const AxisXY all = centroid_xy(pile);
    const AxisXY c = centroid_xy(without_strays(pile, all.x, all.y));
    o.axis_x = c.x;
    o.axis_y = c.y;
    r.axis_origin = "centroid of the pile";
  }
  r.measurement = measure_pile(pile, o);
  // The image measurement of the same pile: its four silhouettes (docs/image.md).
  try {
    r.image = silhouettes_to_json(measure_silhouettes(pile, silhouette_options_for(o)));
  } catch (const InputError& e) {
    r.image = {{"error", e.what()}};
  }
  r.json = measurement_to_json(r.measurement, o);
  r.json["source"] = a.table ? "memory" : a.file;
  r.json["image"] = r.image;
  if (!out) return r;
  StagedFolder folder(*out, "--out");
  write_file_atomically(folder.file("measure.json"), r.json.dump(2) + "\n");
  write_file_atomically(folder.file("profile.csv"), profile_csv(r.measurement));
  folder.commit();
  r.folder = folder.final_path();
  return r;
}

}  // namespace repose
