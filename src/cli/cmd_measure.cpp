// `repose measure`: the angle of repose of a final pile read from a particle file (ours, a
// LIGGGHTS dump or a CSV export), the measure job (jobs/measure_job.hpp); prints the angles.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "io/json_number.hpp"
#include "io/option_text.hpp"
#include "jobs/measure_job.hpp"

namespace repose::cli {
namespace {

// The options that are text here (auto, pairs of numbers); the rest bind to the spec's fields.
struct MeasureArgs {
  MeasureJobSpec spec;
  std::string axis = "auto";
  std::string base_z = "auto";
  std::string band = "0.2,0.8";
};

void run_measure(const MeasureArgs& a) {
  MeasureJobSpec spec = a.spec;
  spec.default_folder = true;
  spec.band = option_pair("--band", a.band, ',', "LOW,HIGH fractions of H");
  if (a.base_z != "auto")
    spec.base_z = option_number("--base-z", a.base_z, "a height in m or 'auto'");
  if (a.axis != "auto") spec.axis = option_pair("--axis", a.axis, ',', "X,Y in m or 'auto'");
  const MeasureJobResult r = measure_job(spec);
  const PileMeasurement& m = r.measurement;
  const ProfileOptions& o = r.options;

  std::printf("measure: %s (%s, %zu particles, %zu measured%s)\n", spec.file.c_str(),
              r.format.c_str(), r.particles, r.measured,
              spec.exclude_frozen && r.frozen > 0 ? ", frozen base left out" : "");
  std::printf("axis (%.4f, %.4f) m (%s), base z %.4f m (%s)\n", o.axis_x, o.axis_y,
              r.axis_origin.c_str(), o.base_z, r.base_origin.c_str());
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
  if (r.image.contains("error"))
    std::printf("warning: no image measurement: %s\n", r.image["error"].get<std::string>().c_str());
  else
    std::printf("image (silhouettes): line fit %.2f deg, bell inflection %.2f deg\n",
                json_or_nan(r.image["angle"]["mean"]),
                json_or_nan(r.image["angle"]["gaussian"]["mean"]));
  for (const auto& w : m.warnings) std::printf("warning: %s\n", w.c_str());
  std::printf("wrote %s/measure.json and %s/profile.csv\n", r.folder.c_str(), r.folder.c_str());
}

}  // namespace

void register_measure(CLI::App& app) {
  auto a = std::make_shared<MeasureArgs>();
  CLI::App* c = app.add_subcommand(
      "measure", "Angle of repose of a final pile (our final.csv, a LIGGGHTS dump or a CSV)");
  c->add_option("file", a->spec.file, "particle file")->required();
  c->add_option("--out", a->spec.out,
                "new folder for measure.json and profile.csv (default: measure/ in the file's "
                "folder; an existing non-empty folder is refused)");
  c->add_option("--axis", a->axis, "pile axis X,Y in m, or auto (centroid)")->capture_default_str();
  c->add_option("--base-z", a->base_z, "top of the base in m, or auto")->capture_default_str();
  c->add_option("--flank", a->spec.flank, "flank line: ruler (the straight part) or band")
      ->capture_default_str();
  c->add_option("--toe", a->spec.toe, "ruler: toe height in mean diameters")->capture_default_str();
  c->add_option("--window", a->spec.window, "ruler: window residual in mean diameters")
      ->capture_default_str();
  c->add_option("--band", a->band, "band: heights LOW,HIGH as fractions of the pile height")
      ->capture_default_str();
  c->add_option("--slab", a->spec.slab, "slab half-width in mean diameters")->capture_default_str();
  c->add_option("--bin", a->spec.bin, "bin width in mean diameters")->capture_default_str();
  c->add_option("--azimuths", a->spec.azimuths,
                "directions around the axis whose mean is the angle (a multiple of 8)")
      ->check(CLI::Range(8, 720))
      ->capture_default_str();
  c->add_option("--bin-phases", a->spec.bin_phases,
                "fits per direction, the bins shifted by a fraction of a bin each time")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  c->add_flag("--four-directions", a->spec.four_directions,
              "only +x, -x, +y and -y (the study's four) instead of the --azimuths directions");
  c->add_flag("--exclude-frozen,!--keep-frozen", a->spec.exclude_frozen,
              "leave out frozen (base) particles (default; --keep-frozen measures them too)");
  c->callback([a]() { run_measure(*a); });
}

}  // namespace repose::cli
