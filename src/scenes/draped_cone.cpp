// The draped rough cone (draped_cone.hpp): the cone's glued rings, the poured shell, the
// pour run to rest by the pile test's phase loop, and the five estimators.
#include "scenes/draped_cone.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "dem/errors.hpp"
#include "measure/image/run_silhouettes.hpp"
#include "numerics/line_fit.hpp"
#include "numerics/theil_sen.hpp"
#include "pile/phase_runner.hpp"
#include "pile/sample_generation.hpp"

namespace repose {
namespace {

constexpr double kDeg = M_PI / 180.0;
// The solid fraction of a poured layer at rest (random packing of spheres on a slope) and
// the fraction the grains are inserted at before they fall (random insertion jams near 0.38).
constexpr double kRestFraction = 0.58, kInsertFraction = 0.3;
// s: the longest a layer of the pour settles before the next one is poured over it.
constexpr double kLayerTime = 0.4;

struct ConeGeometry {
  double tan_t = 0, sin_t = 0, cos_t = 0;
  double foot = 0;  // m, radius of the lowest ring of grain centres
  double apex = 0;  // m, height of the apex grain's centre
  // The point of the cone of grain centres at distance rho from the axis, azimuth phi,
  // moved n along its outward normal.
  Vec3 at(double rho, double phi, double n) const {
    const double radial = rho + n * sin_t, z = apex - rho * tan_t + n * cos_t;
    return {radial * std::cos(phi), radial * std::sin(phi), z};
  }
};

// Rings of glued grains from the apex down the slant, one diameter apart along it and at
// most one diameter apart around it, each ring turned by a random phase. The rings go on
// below the nominal foot while a grain still stands above the plate: the cone's face then
// runs into the plate, and the poured layer over it meets the plate at the slope of the face.
int add_cone_grains(World& w, const ConeGeometry& g, double d, double density, int material,
                    std::mt19937_64& rng) {
  const double slant = g.foot / g.cos_t;
  const int rings = std::max(1, static_cast<int>(std::lround(slant / d)));
  const double step = g.foot / rings;  // in rho
  std::uniform_real_distribution<double> phase(0.0, 2 * M_PI);
  int added = 0;
  for (int k = 0;; ++k) {
    const double rho = step * k;
    if (g.apex - rho * g.tan_t < -0.4 * d) break;
    const int around = k == 0 ? 1 : static_cast<int>(std::ceil(2 * M_PI * rho / d));
    const double phi0 = phase(rng);
    for (int m = 0; m < around; ++m) {
      w.particles().add(g.at(rho, phi0 + 2 * M_PI * m / around, 0.0), 0.5 * d, density, material,
                        true);
      ++added;
    }
  }
  return added;
}

// One layer of the pour: the grains at random without overlap in a shell over the cone
// between the normal offsets n0 and n0 + shell (of the grain centres from the cone of glued
// centres), out to rho_end; the shell thickens when it is too crowded.
int pour_layer(World& w, const ConeGeometry& g, const std::vector<double>& diameters, double dmax,
               double density, int material, double n0, double shell, double rho_end,
               std::mt19937_64& rng) {
  OverlapGrid grid(dmax);
  const Particles& p = w.particles();
  for (int i = 0; i < p.size(); ++i) grid.add(p.position[i], p.radius[i]);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int added = 0;
  long tries = 0;
  for (double diameter : diameters) {
    const double r = 0.5 * diameter;
    for (;;) {
      if (++tries % (200L * static_cast<long>(diameters.size())) == 0) shell *= 1.1;
      // Area-uniform over the cone's face: rho with density proportional to rho.
      const double rho = rho_end * std::sqrt(unit(rng));
      const Vec3 x = g.at(rho, 2 * M_PI * unit(rng), n0 + r + shell * unit(rng));
      if (x.z < r + 0.01 * diameter || !grid.clear(x, r)) continue;
      w.particles().add(x, r, density, material);
      grid.add(x, r);
      ++added;
      break;
    }
  }
  return added;
}

// The slope of the poured layer's top as it came to rest, from the cone's own frame: over
// the face between a fifth of the foot radius and the foot, the layer's thickness t (the
// normal offset of the highest grain top above the cone of glued centres, per sector of one
// diameter of arc, the median over the sectors of each ring one diameter wide) fitted by a
// least-squares line in rho. A layer of even depth has the cone's slope; one that crept
// downhill and thickened there is flatter: atan(tan(theta) - (dt/drho) / cos(theta)).
DrapeFit fit_drape(const Particles& p, const ConeGeometry& g, double d) {
  const double first = 0.2 * g.foot;
  const int rings = std::max(0, static_cast<int>(std::floor((g.foot - first) / d)));
  std::vector<std::vector<double>> top(rings);
  for (int k = 0; k < rings; ++k) {
    const double rho = first + (k + 0.5) * d;
    top[k].assign(std::max(1, static_cast<int>(2 * M_PI * rho / d)), 0.0);
  }
  for (int i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const double rho = std::hypot(x.x, x.y);
    const int k = static_cast<int>(std::floor((rho - first) / d));
    if (rho < first || k >= rings) continue;
    const double n = (x.z - g.apex + rho * g.tan_t) * g.cos_t + p.radius[i];
    const double phi = std::atan2(x.y, x.x) + M_PI;
    auto& ring = top[k];
    const auto sector =
        std::min(ring.size() - 1, static_cast<std::size_t>(phi / (2 * M_PI) * ring.size()));
    ring[sector] = std::max(ring[sector], n);
  }
  std::vector<double> rho, t;
  for (int k = 0; k < rings; ++k) {
    rho.push_back(first + (k + 0.5) * d);
    t.push_back(median(top[k]));
  }
  DrapeFit f;
  const LineFit line = fit_line(rho, t);
  if (!line.valid) return f;
  f.angle_deg = std::atan(g.tan_t - line.slope / g.cos_t) / kDeg;
  f.depth_top = line.intercept + line.slope * rho.front();
  f.depth_foot = line.intercept + line.slope * rho.back();
  return f;
}

}  // namespace

std::string draped_cone_problem(const DrapedConeOptions& o) {
  auto out = [](const char* key, double v, const char* range) {
    char text[160];
    std::snprintf(text, sizeof text, "%s = %g is out of range; allowed %s", key, v, range);
    return std::string(text);
  };
  if (!(o.angle_deg > 0 && o.angle_deg < 60)) return out("angle", o.angle_deg, "(0, 60) deg");
  if (!(o.cone_height >= 1.5 && o.cone_height <= 40))
    return out("cone height", o.cone_height, "[1.5, 40] d");
  if (!(o.drape_depth >= 0 && o.drape_depth <= 10))
    return out("drape depth", o.drape_depth, "[0, 10] d");
  if (!(o.max_time > 0 && o.max_time <= 100)) return out("max time", o.max_time, "(0, 100] s");
  if (o.threads < 1) return out("threads", o.threads, "[1, inf)");
  return "";
}

PileSample draped_cone_sample(const Particles& p) {
  PileSample s;
  s.centre = p.position;
  s.radius = p.radius;
  return s;
}

EstimatorAngles estimators_of(const PileMeasurement& m, const std::vector<SilhouetteView>& views) {
  EstimatorAngles a;
  a.profile = m.angle_mean;
  a.four = m.four_mean;
  a.surface = m.cone_angle_deg;
  a.silhouettes = a.bell = std::nan("");
  if (!views.empty()) {
    const ImageSummary s = summarize_silhouettes(views);
    a.silhouettes = s.headline.mean;
    a.bell = s.gaussian.mean;
  }
  return a;
}

EstimatorAngles measure_estimators(const PileSample& pile, const ProfileOptions& options) {
  std::vector<SilhouetteView> views;
  try {
    views = measure_silhouettes(pile, silhouette_options_for(options));
  } catch (const InputError&) {  // a pile the image pipeline cannot measure: NaN
  }
  return estimators_of(measure_pile(pile, options), views);
}

DrapedConeResult simulate_draped_cone(const Scenario& s, const DrapedConeOptions& o) {
  if (const std::string problem = draped_cone_problem(o); !problem.empty())
    throw InputError("draped cone: " + problem);
  validate_scenario(s);
  DrapedConeResult out;
  PileResult& r = out.pile;
  r.scenario = s;
  for (const auto& m : s.materials) r.material_names.push_back(m.name);

  std::mt19937_64 rng(o.seed);
  const Material& grain = *s.find_material(s.sample.material);
  // The sample's size distribution as drawn for the pile test, for the mean diameter d.
  std::vector<double> drawn = draw_sample_diameters(s.sample, grain.density, rng);
  double d = 0, dmax = 0;
  for (double x : drawn) {
    d += x / static_cast<double>(drawn.size());
    dmax = std::max(dmax, x);
  }

  ConeGeometry g;
  g.tan_t = std::tan(o.angle_deg * kDeg);
  g.sin_t = std::sin(o.angle_deg * kDeg);
  g.cos_t = std::cos(o.angle_deg * kDeg);
  g.apex = (o.cone_height - 0.5) * d;
  g.foot = (g.apex - 0.5 * d) / g.tan_t;
  out.true_angle_deg = o.angle_deg;
  out.foot_radius = g.foot;

  const double reach = 3 * g.foot + 0.5;
  WorldSettings ws;
  ws.time_step = s.time_step;
  ws.time_step_fraction = s.time_step_fraction;
  ws.threads = o.threads;
  ws.sort_interval = 10;
  ws.contact = contact_options(s.contact);
  ws.domain_min = {-reach, -reach, -0.5};
  ws.domain_max = {reach, reach, g.apex + 1.0};
  World w(s.material_table(), ws);
  const int plate =
      w.materials().id(s.base.plate() ? s.base.material : s.container.material);
  w.add_wall(make_plane_wall("base plate", plate, {0, 0, 0}, {0, 0, 1}));
  const int mat = w.materials().id(s.sample.material);

  out.cone_particles = add_cone_grains(w, g, d, grain.density, mat, rng);
  r.base_particles = out.cone_particles;
  // As many grains as fill the cone's face drape_depth deep at rest, out to where that
  // layer's top meets the plate. They are poured in layers about one diameter deep, each
  // inserted looser in a shell just over the last, so that no grain falls more than about
  // two diameters: a thin layer on a rough slope flows on once it is set moving.
  const double depth = o.drape_depth * d;
  const double rho_end = (g.apex + (0.5 * d + depth) / g.cos_t) / g.tan_t;
  const double face = M_PI * rho_end * (rho_end / g.cos_t);
  const double grain_volume = M_PI / 6 * d * d * d;
  const int count = static_cast<int>(std::lround(kRestFraction * face * depth / grain_volume));
  const int layers = std::max(1, static_cast<int>(std::ceil(o.drape_depth - 1e-9)));
  const double layer_depth = depth / layers;
  const auto wall0 = std::chrono::steady_clock::now();
  RunOptions run_options;
  run_options.threads = o.threads;
  PhaseRunner runner(s, run_options, w, r);
  bool at_rest = true;
  for (int k = 0; k < layers && count > 0; ++k) {
    SampleSpec spec = s.sample;
    spec.count = (count * (k + 1)) / layers - (count * k) / layers;
    spec.mass = 0;
    const std::vector<double> diameters = draw_sample_diameters(spec, grain.density, rng);
    const double n0 = 0.5 * d + 0.05 * d + k * layer_depth;
    out.drape_particles += pour_layer(w, g, diameters, std::max(d, dmax), grain.density, mat, n0,
                                      layer_depth * kRestFraction / kInsertFraction, rho_end, rng);
    w.prepare();  // the lists again, with the new grains (as the pile test after its base)
    if (k == 0)
      for (const auto& warn : w.warnings()) r.warnings.push_back(warn);
    const bool last = k + 1 == layers;
    const PhaseReport rep = runner.phase("pour " + std::to_string(k + 1),
                                         last ? o.max_time : kLayerTime, s.protocol.rest_detection);
    if (last) at_rest = rep.at_rest;
  }
  if (out.drape_particles == 0) w.prepare();
  r.particles = out.drape_particles;
  if (!at_rest) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the pour reached its maximum time (%g s) before coming to rest (fastest "
                  "grain %.3g m/s)",
                  o.max_time, w.max_speed());
    r.warnings.push_back(text);
  }

  r.steps = w.step_count();
  r.time_step = w.dt();
  r.simulated_seconds = w.time();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.final_state = w.particles();
  r.neighbour_builds = w.neighbours().builds();
  r.max_overlap_ratio = std::max(r.max_overlap_ratio, w.last_stats().max_overlap_ratio);

  const PileSample sample = draped_cone_sample(w.particles());
  ProfileOptions& mo = r.measurement_options;
  mo.base_z = 0.0;
  r.measurement = measure_pile(sample, mo);
  for (const auto& warn : r.measurement.warnings) r.warnings.push_back(warn);
  try {
    r.silhouettes = measure_silhouettes(sample, silhouette_options_for(mo));
  } catch (const InputError& e) {
    r.silhouette_error = std::string("image measurement: ") + e.what();
    r.warnings.push_back(r.silhouette_error);
  }
  out.angles = estimators_of(r.measurement, r.silhouettes);
  out.drape = fit_drape(w.particles(), g, d);
  return out;
}

}  // namespace repose
