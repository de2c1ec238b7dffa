// The protocol of the lifting-cylinder test on top of the engine, in its named steps: the
// world's settings from the scenario, the base, the sample inserted in the container, the
// phases (settle, lift, final), and the measurement of the final pile.
#include "pile/protocol.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "dem/errors.hpp"
#include "pile/container.hpp"
#include "pile/particle_base.hpp"
#include "pile/phase_runner.hpp"
#include "pile/sample_generation.hpp"

namespace repose {
namespace {

using Clock = std::chrono::steady_clock;

MaterialTable build_table(const Scenario& s) {
  MaterialTable t;
  for (const auto& m : s.materials) t.add(m);
  for (const auto& p : s.pairs) t.set_pair(p.a, p.b, p.coefficients);
  return t;
}

// The sample's diameters as drawn, with what the set-up is sized by.
struct DrawnSample {
  std::vector<double> diameters;
  double mean_diameter = 0, max_diameter = 0, volume = 0;  // m, m, m^3
};

DrawnSample draw_sample(const Scenario& s, std::mt19937_64& rng) {
  DrawnSample d;
  d.diameters = draw_sample_diameters(s.sample, s.find_material(s.sample.material)->density, rng);
  if (d.diameters.empty()) throw InputError("key 'sample' describes no particles");
  for (double x : d.diameters) {
    d.mean_diameter += x / d.diameters.size();
    d.max_diameter = std::max(d.max_diameter, x);
    d.volume += M_PI / 6 * x * x * x;
  }
  return d;
}

// The engine's settings for this scenario: time step, threads, contact model, and a domain
// wide enough for the base, the pile's footprint and the container (a particle leaving it
// stops the run as a blow-up).
WorldSettings world_settings_for(const Scenario& s, int threads, double reach) {
  WorldSettings ws;
  ws.time_step = s.time_step;
  ws.time_step_fraction = s.time_step_fraction;
  ws.threads = threads;
  ws.sort_interval = 10;  // keeps partners near in memory as the pile mixes (measured)
  ws.contact = contact_options(s.contact);
  ws.domain_min = {-reach, -reach, -0.5};
  ws.domain_max = {reach, reach, 10.0};
  return ws;
}

// The sample at random inside the container standing on the base (or a gap above it).
// Returns the first particle id of the sample.
int insert_sample(const Scenario& s, const DrawnSample& d, World& w, double lower_edge,
                  std::mt19937_64& rng) {
  const ContainerSpec& box = s.container;
  std::vector<double> radii(d.diameters.size());
  for (std::size_t k = 0; k < radii.size(); ++k) radii[k] = 0.5 * d.diameters[k];
  const auto centres =
      insert_without_overlap(radii, container_insertion_reach(box, 0.01 * d.max_diameter),
                             0.5 * box.widest_diameter(), lower_edge, 0.3, rng);
  const int mat = w.materials().id(s.sample.material);
  const double density = w.materials().material(mat).density;
  const int first = w.particles().size();
  for (std::size_t k = 0; k < radii.size(); ++k)
    w.particles().add(centres[k], radii[k], density, mat);
  return first;
}

// Settle in the container, lift it (a fixed distance, or until its lower edge is a margin
// above the pile's apex), let the pile come to rest.
void run_phases(const Scenario& s, const std::vector<int>& container, double lower_edge0,
                double base_top, double mean_diameter, World& w, PhaseRunner& run, PileResult& r) {
  const ProtocolSpec& p = s.protocol;
  const PhaseReport settle = run.phase("settle", p.settle_time, p.rest_detection);
  run.warn_if_not_at_rest(settle, "protocol.settle_time");

  auto apex = [&] {
    double top = 0;
    const Particles& q = w.particles();
    for (int i = 0; i < q.size(); ++i)
      if (!q.frozen[i]) top = std::max(top, q.position[i].z + q.radius[i]);
    return top;
  };
  r.settled_height = apex() - base_top;
  for (int c : container) w.wall(c).velocity = {0, 0, p.lift_speed};
  const bool auto_lift = p.lift_distance <= 0;
  const double lift_limit = auto_lift ? p.lift_max_time : p.lift_distance / p.lift_speed;
  const PhaseReport lift = run.phase("lift", lift_limit, false, [&] {
    if (!auto_lift) return false;
    return lower_edge0 + w.wall(container[0]).displacement.z >
           apex() + p.lift_margin * mean_diameter;
  });
  for (int c : container) w.wall(c).velocity = {};
  if (auto_lift && lift.simulated_seconds >= p.lift_max_time - w.dt())
    r.warnings.push_back(
        "phase 'lift' reached protocol.lift_max_time before the container cleared "
        "the apex");

  const PhaseReport fin = run.phase("final", p.final_time, p.rest_detection);
  run.warn_if_not_at_rest(fin, "protocol.final_time");
}

// A final pile the profile method cannot measure, e.g. a small sample that sank into the gaps
// of a particle base, so that no particle top stands above the base. The simulation still
// counts (its files are kept): the angles are NaN (null in result.json) and the reason is a
// warning, as for a pile spread into one layer.
PileMeasurement unmeasurable_pile(const std::string& why) {
  PileMeasurement m;
  m.angle_mean = m.angle_std = m.cone_angle_deg = m.base_radius = m.height = std::nan("");
  m.warnings.push_back("profile measurement: " + why);
  return m;
}

// The final pile (sample particles only, above the base) by its profiles and its
// silhouettes; a pile neither can measure is a warning, not an error.
void measure_final_pile(const Scenario& s, const World& w, int first_sample, double base_top,
                        PileResult& r) {
  PileSample sample;
  const Particles& fp = w.particles();  // rows may be reordered; ids are stable
  for (int i = 0; i < fp.size(); ++i) {
    if (fp.id[i] < first_sample) continue;
    sample.centre.push_back(fp.position[i]);
    sample.radius.push_back(fp.radius[i]);
  }
  ProfileOptions& mo = r.measurement_options;
  mo.base_z = base_top;
  mo.slab_half_width = s.measure.slab_half_width;
  mo.bin_width = s.measure.bin_width;
  parse_flank_method(s.measure.flank, mo.method);  // the scenario checks allow only these
  mo.toe_height = s.measure.toe_height;
  mo.top_margin = s.measure.top_margin;
  mo.window_residual = s.measure.window_residual;
  mo.band_low = s.measure.band_low;
  mo.band_high = s.measure.band_high;
  mo.diagonals = s.measure.diagonals;
  try {
    r.measurement = measure_pile(sample, r.measurement_options);
  } catch (const InputError& e) {  // the options were checked with the scenario: the pile is
    r.measurement = unmeasurable_pile(e.what());
  }
  for (const auto& warn : r.measurement.warnings) r.warnings.push_back(warn);
  try {
    r.silhouettes = measure_silhouettes(sample, silhouette_options_for(mo));
  } catch (const InputError& e) {  // e.g. a pile spread into one layer: the run still counts
    r.silhouette_error = std::string("image measurement: ") + e.what();
    r.warnings.push_back(r.silhouette_error);
  }

  // Nothing lost: every sample particle is still on or above the base.
  int below = 0;
  for (int i = 0; i < fp.size(); ++i)
    if (fp.id[i] >= first_sample && fp.position[i].z < -fp.radius[i]) ++below;
  if (below > 0)
    r.warnings.push_back(std::to_string(below) + " particles ended below the base plate");
}

}  // namespace

ContactOptions contact_options(const ContactSpec& c) {
  ContactOptions o;
  o.normal = parse_normal_model(c.normal);
  o.damping = parse_damping_model(c.damping);
  o.tangential_model = parse_tangential_model(c.tangential);
  o.rolling = parse_rolling_model(c.rolling);
  o.limit_normal_force = c.limit_normal_force;
  o.rolling_options.epsd_viscosity = c.rolling_viscosity;
  return o;
}

PileResult simulate_pile(const Scenario& s, const RunOptions& o) {
  validate_scenario(s);
  const auto wall0 = Clock::now();
  PileResult r;
  r.scenario = s;
  for (const auto& m : s.materials) r.material_names.push_back(m.name);
  std::mt19937_64 rng(s.seed);

  // The sample's diameters decide the footprint and the domain.
  const DrawnSample drawn = draw_sample(s, rng);
  const double footprint = pile_footprint_radius(drawn.volume);
  const double base_radius =
      s.base.radius > 0 ? s.base.radius : base_auto_radius(drawn.volume, drawn.max_diameter);
  const double reach = std::max({base_radius, footprint, s.container.widest_diameter()}) * 3 + 0.5;
  World w(build_table(s), world_settings_for(s, o.threads, reach));
  const int steel =
      w.materials().id(s.base.kind == "steel" ? s.base.material : s.container.material);
  w.add_wall(make_plane_wall("base plate", steel, {0, 0, 0}, {0, 0, 1}));

  PhaseRunner run(s, o, w, r);
  double base_top = 0.0;
  if (s.base.kind == "particles") base_top = build_particle_base(s, w, run, base_radius, rng, r);
  run.base_z = base_top;

  const std::vector<int> container = add_container_walls(w, s.container, base_top);
  const double lower_edge0 = base_top + s.container.lower_gap();
  const int first_sample = insert_sample(s, drawn, w, lower_edge0, rng);
  r.particles = static_cast<int>(drawn.diameters.size());
  w.prepare();
  for (const auto& warn : w.warnings()) r.warnings.push_back(warn);

  run_phases(s, container, lower_edge0, base_top, drawn.mean_diameter, w, run, r);
  if (o.frame && s.output.vtk) o.frame(w, "final");
  measure_final_pile(s, w, first_sample, base_top, r);

  r.steps = w.step_count();
  r.time_step = w.dt();
  r.simulated_seconds = w.time();
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  double pstep = 0, pwall = 0;
  for (const auto& ph : r.phases) {
    pstep += static_cast<double>(ph.steps) * ph.particles;
    pwall += ph.wall_seconds;
  }
  r.particle_steps_per_second = pwall > 0 ? pstep / pwall : 0;
  r.final_state = w.particles();
  r.neighbour_builds = w.neighbours().builds();
  return r;
}

}  // namespace repose
