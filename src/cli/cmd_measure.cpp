// `repose measure`: the angle of repose of a final pile read from a particle file (ours, a
// LIGGGHTS dump or a CSV export); prints the angles and writes measure.json and profile.csv
// into a new folder, by default `measure/` beside the file: never over a run's own
// profile.csv, which must keep matching its result.json.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/arg_parsing.hpp"
#include "cli/commands.hpp"
#include "cli/staged_folder.hpp"
#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/particle_table_reader.hpp"
#include "measure/image/run_silhouettes.hpp"
#include "measure/measurement_json.hpp"
#include "measure/pile_selection.hpp"
#include "measure/profile_angle.hpp"
#include "pile/scenario_keys.hpp"

namespace repose::cli {
namespace {

struct MeasureArgs {
  std::string file;
  std::optional<std::string> out;  // unset: <the file's folder>/measure; "" is refused
  std::string axis = "auto";
  std::string base_z = "auto";
  std::string flank = "ruler";
  double toe = ProfileOptions{}.toe_height;
  double window = ProfileOptions{}.window_residual;
  std::string band = "0.2,0.8";
  double slab = ProfileOptions{}.slab_half_width;
  double bin = ProfileOptions{}.bin_width;
  bool four_directions = false;
  int azimuths = ProfileOptions{}.azimuths;
  int bin_phases = ProfileOptions{}.bin_phases;
  bool exclude_frozen = true;
};

std::string default_measure_folder(const std::string& file) {
  return (std::filesystem::path(file).parent_path() / "measure").string();
}

// The options as the user typed them, against the ranges of the scenario keys they stand
// for, so that a message names the flag (the profile method's own checks name its fields).
void check_flag(const char* flag, double value, const char* scenario_key) {
  const ScenarioKey* k = find_scenario_key(scenario_key);
  if (k->range.contains(value)) return;
  throw InputError(std::string(flag) + " " + ValueRange::number_text(value) +
                   " is out of range; allowed " + k->allowed() + " (as the scenario key '" +
                   scenario_key + "')");
}

void check_measure_flags(const MeasureArgs& a, double band_low, double band_high) {
  check_flag("--slab", a.slab, "measure.slab_half_width");
  check_flag("--bin", a.bin, "measure.bin_width");
  check_flag("--toe", a.toe, "measure.toe_height");
  check_flag("--window", a.window, "measure.window_residual");
  if (!(band_low >= 0 && band_low < band_high && band_high <= 1))
    throw InputError("--band " + a.band + ": allowed LOW,HIGH with 0 <= LOW < HIGH <= 1");
}

void run_measure(const MeasureArgs& a) {
  const std::string out = a.out.value_or(default_measure_folder(a.file));
  checked_output_folder(out, "--out");  // refuse at once, before reading the file
  const auto band = parse_flag_pair("--band", a.band, "LOW,HIGH fractions of H");
  check_measure_flags(a, band.first, band.second);
  const ParticleTable table = read_particle_table(a.file);
  long frozen = 0;
  for (int f : table.frozen) frozen += f != 0;
  const PileSample pile = pile_particles(table, a.exclude_frozen);

  ProfileOptions o;
  o.slab_half_width = a.slab;
  o.bin_width = a.bin;
  o.diagonals = !a.four_directions;
  o.azimuths = a.azimuths;
  o.bin_phases = a.bin_phases;
  if (!parse_flank_method(a.flank, o.method))
    throw InputError("--flank '" + a.flank + "': expected ruler or band");
  o.toe_height = a.toe;
  o.window_residual = a.window;
  std::tie(o.band_low, o.band_high) = band;
  const char* base_origin = "given";
  if (a.base_z == "auto") {
    o.base_z = auto_base_z(table);
    base_origin = frozen > 0 ? "top of the frozen base" : "lowest particle bottom";
  } else {
    o.base_z = parse_flag_number("--base-z", a.base_z, "a height in m or 'auto'");
  }
  const char* axis_origin = "given";
  if (a.axis == "auto") {
    const AxisXY c = centroid_xy(pile);
    o.axis_x = c.x;
    o.axis_y = c.y;
    axis_origin = "centroid of the pile";
  } else {
    std::tie(o.axis_x, o.axis_y) = parse_flag_pair("--axis", a.axis, "X,Y in m or 'auto'");
  }

  const PileMeasurement m = measure_pile(pile, o);

  std::printf("measure: %s (%s, %zu particles, %zu measured%s)\n", a.file.c_str(),
              table.format.c_str(), table.centre.size(), pile.centre.size(),
              a.exclude_frozen && frozen > 0 ? ", frozen base left out" : "");
  std::printf("axis (%.4f, %.4f) m (%s), base z %.4f m (%s)\n", o.axis_x, o.axis_y, axis_origin,
              o.base_z, base_origin);
  for (std::size_t k = 0; k < m.directions.size() && k < kNamedDirections; ++k) {
    const DirectionProfile& p = m.directions[k];
    if (p.valid)
      std::printf("  %-5s %6.2f deg  (%d bins fitted, r %.4f..%.4f m)\n", p.name.c_str(),
                  p.angle_deg, p.bins_used, p.r_min, p.r_max);
    else
      std::printf("  %-5s   invalid    (%d bins)\n", p.name.c_str(), p.bins_used);
  }
  std::printf(
      "angle of repose %.2f +- %.2f deg (mean over %zu directions +- standard error over the "
      "named ones, flank rule %s)\n",
      m.angle_mean, m.angle_sem, m.directions.size(), flank_method_name(o.method));
  std::printf("four directions %.2f deg (+x, -x, +y, -y)\n", m.four_mean);
  std::printf("cone fit        %.2f deg\n", m.cone_angle_deg);
  std::printf("pile height %.4f m, base radius %.4f m, mean diameter %.4f m\n", m.height,
              m.base_radius, m.mean_diameter);
  // The image measurement of the same pile: its four silhouettes (docs/image.md).
  nlohmann::json image;
  try {
    image = silhouettes_to_json(measure_silhouettes(pile, silhouette_options_for(o)));
    std::printf("image (silhouettes): line fit %.2f deg, bell inflection %.2f deg\n",
                image["angle"]["mean"].is_number() ? image["angle"]["mean"].get<double>() : NAN,
                image["angle"]["gaussian"]["mean"].is_number()
                    ? image["angle"]["gaussian"]["mean"].get<double>()
                    : NAN);
  } catch (const InputError& e) {
    image = {{"error", e.what()}};
    std::printf("warning: no image measurement: %s\n", e.what());
  }
  for (const auto& w : m.warnings) std::printf("warning: %s\n", w.c_str());

  StagedFolder folder(out, "--out");
  nlohmann::json j = measurement_to_json(m, o);
  j["source"] = a.file;
  j["image"] = image;
  write_file_atomically(folder.file("measure.json"), j.dump(2) + "\n");
  write_file_atomically(folder.file("profile.csv"), profile_csv(m));
  folder.commit();
  std::printf("wrote %s/measure.json and %s/profile.csv\n", folder.final_path().c_str(),
              folder.final_path().c_str());
}

}  // namespace

void register_measure(CLI::App& app) {
  auto a = std::make_shared<MeasureArgs>();
  CLI::App* c = app.add_subcommand(
      "measure", "Angle of repose of a final pile (our final.csv, a LIGGGHTS dump or a CSV)");
  c->add_option("file", a->file, "particle file")->required();
  c->add_option("--out", a->out,
                "new folder for measure.json and profile.csv (default: measure/ in the file's "
                "folder; an existing non-empty folder is refused)");
  c->add_option("--axis", a->axis, "pile axis X,Y in m, or auto (centroid)")->capture_default_str();
  c->add_option("--base-z", a->base_z, "top of the base in m, or auto")->capture_default_str();
  c->add_option("--flank", a->flank, "flank line: ruler (the straight part) or band")
      ->capture_default_str();
  c->add_option("--toe", a->toe, "ruler: toe height in mean diameters")->capture_default_str();
  c->add_option("--window", a->window, "ruler: window residual in mean diameters")
      ->capture_default_str();
  c->add_option("--band", a->band, "band: heights LOW,HIGH as fractions of the pile height")
      ->capture_default_str();
  c->add_option("--slab", a->slab, "slab half-width in mean diameters")->capture_default_str();
  c->add_option("--bin", a->bin, "bin width in mean diameters")->capture_default_str();
  c->add_option("--azimuths", a->azimuths,
                "directions around the axis whose mean is the angle (a multiple of 8)")
      ->check(CLI::Range(8, 720))
      ->capture_default_str();
  c->add_option("--bin-phases", a->bin_phases,
                "fits per direction, the bins shifted by a fraction of a bin each time")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  c->add_flag("--four-directions", a->four_directions,
              "only +x, -x, +y and -y (the study's four) instead of the --azimuths directions");
  c->add_flag("--exclude-frozen,!--keep-frozen", a->exclude_frozen,
              "leave out frozen (base) particles (default; --keep-frozen measures them too)");
  c->callback([a]() { run_measure(*a); });
}

}  // namespace repose::cli
