// The protocol of the lifting-cylinder test on top of the engine.
#include "pile/pile_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <random>
#include <sstream>

#include "dem/errors.hpp"
#include "pile/container.hpp"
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

// Translational motion of the moving particles: what the rest criterion looks at (a sphere
// spinning in place about the vertical is at rest for this purpose).
struct Motion {
  double max_speed = 0, kinetic = 0, potential = 0;
  int moving = 0;
};

Motion motion(const World& w, double base_z, double rest_speed) {
  const Particles& p = w.particles();
  Motion m;
  const double g = norm(w.settings().gravity);
  for (int i = 0; i < p.size(); ++i) {
    if (p.frozen[i]) continue;
    const double v2 = norm2(p.velocity[i]);
    m.max_speed = std::max(m.max_speed, v2);
    m.kinetic += 0.5 * p.mass[i] * v2;
    m.potential += p.mass[i] * g * std::max(0.0, p.position[i].z - base_z);
    if (v2 > rest_speed * rest_speed) ++m.moving;
  }
  m.max_speed = std::sqrt(m.max_speed);
  return m;
}

// The phase loop's test of a target time: reached half a step early, so that rounding in
// t += dt cannot push an event one step late.
bool reached(double time, double target, double dt) {
  return time >= target - 0.5 * dt;
}

// Steps from `time` until the first one after which the phase limit or one of the event
// times is reached (as the phase loop judges them). Time advances as World's does
// (t += dt), so the count is exact.
long steps_to_next_event(double time, double dt, double t0, double limit,
                         std::initializer_list<double> events) {
  // Before the world is prepared its step is not known (0): the first step prepares it.
  if (!(dt > 0.0)) return 1;
  constexpr long kMaxSteps = 1L << 20;
  long k = 0;
  bool any = false;
  while (!any && k < kMaxSteps) {
    time += dt;
    ++k;
    any = reached(time - t0, limit, dt);
    for (double e : events) any = any || reached(time, e, dt);
  }
  return k;
}

class ProtocolRunner {
 public:
  ProtocolRunner(const Scenario& s, const RunOptions& o, World& w, PileResult& r)
      : s_(s), o_(o), w_(w), r_(r) {}

  double base_z = 0.0;  // heights for the potential energy are measured from here

  // Runs until `done` (checked every check interval) or the limit; on the rest criterion
  // when `use_rest` is set. Returns the report of the phase.
  template <class Done>
  PhaseReport phase(const std::string& name, double limit, bool use_rest, Done&& done) {
    PhaseReport rep;
    rep.name = name;
    const auto wall0 = Clock::now();
    const double t0 = w_.time();
    const long steps0 = w_.step_count();
    const double check_every = std::max(w_.dt(), 0.005);
    double next_check = t0 + check_every, next_progress = t0 + o_.progress_interval;
    double next_frame = s_.output.vtk_interval > 0 ? next_frame_ : INFINITY;
    double rest_since = -1.0;
    bool finished = false;
    while (!finished) {
      if (reached(w_.time() - t0, limit, w_.dt())) break;
      // The steps up to the next event in one call, which lets the engine fuse them.
      w_.run(steps_to_next_event(w_.time(), w_.dt(), t0, limit,
                                 {next_frame, next_check, o_.progress ? next_progress : INFINITY}));
      if (reached(w_.time(), next_frame, w_.dt())) {
        if (o_.frame) o_.frame(w_, name);
        next_frame_ = next_frame = next_frame + s_.output.vtk_interval;
      }
      const bool check = reached(w_.time(), next_check, w_.dt());
      const bool report = o_.progress && reached(w_.time(), next_progress, w_.dt());
      if (!check && !report) continue;
      const Motion m = motion(w_, base_z, s_.protocol.rest_speed);
      if (check) {
        next_check += check_every;
        if (done()) {
          finished = true;
        } else if (use_rest) {
          const bool rest = m.max_speed < s_.protocol.rest_speed ||
                            m.kinetic < s_.protocol.rest_energy_ratio * m.potential;
          if (!rest) {
            rest_since = -1.0;
          } else {
            if (rest_since < 0) rest_since = w_.time();
            if (reached(w_.time() - rest_since, s_.protocol.rest_hold, w_.dt())) {
              finished = true;
              rep.at_rest = true;
            }
          }
        }
      }
      if (report) {
        next_progress += o_.progress_interval;
        ProgressInfo info;
        info.phase = name;
        info.time = w_.time();
        info.phase_time = w_.time() - t0;
        info.phase_limit = limit;
        info.moving = m.moving;
        info.max_speed = m.max_speed;
        const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
        const long steps = w_.step_count() - steps0;
        info.steps_per_second = wall > 0 ? steps / wall : 0.0;
        info.eta_seconds = info.steps_per_second > 0
                               ? (limit - info.phase_time) / w_.dt() / info.steps_per_second
                               : 0.0;
        o_.progress(info);
      }
    }
    rep.simulated_seconds = w_.time() - t0;
    rep.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
    rep.steps = w_.step_count() - steps0;
    rep.particles = w_.particles().size();
    r_.max_overlap_ratio = std::max(r_.max_overlap_ratio, w_.last_stats().max_overlap_ratio);
    r_.phases.push_back(rep);
    return rep;
  }

  void warn_if_not_at_rest(const PhaseReport& rep, const char* key) {
    if (!s_.protocol.rest_detection || rep.at_rest) return;
    const Motion m = motion(w_, base_z, s_.protocol.rest_speed);
    std::ostringstream msg;
    msg << "phase '" << rep.name << "' reached its maximum time (" << rep.simulated_seconds
        << " s, set by " << key << ") before coming to rest: " << m.moving
        << " particles still faster than " << s_.protocol.rest_speed << " m/s (fastest "
        << m.max_speed << " m/s)";
    r_.warnings.push_back(msg.str());
  }

 private:
  const Scenario& s_;
  const RunOptions& o_;
  World& w_;
  PileResult& r_;
  double next_frame_ = 0.0;
};

// The glued rough base: particles dropped into a temporary ring over the plate, spread
// without friction, settled with friction, then frozen. Returns the layer's top height.
double build_particle_base(const Scenario& s, World& w, ProtocolRunner& run, double radius,
                           std::mt19937_64& rng, PileResult& r) {
  const BaseSpec& b = s.base;
  const int mat = w.materials().id(b.material);
  const double density = w.materials().material(mat).density;
  // The scenario checks estimate the automatic radius; the drawn sample may need a little
  // more, so the count is checked again here.
  const int count = base_particle_count(b, radius);
  std::vector<double> radii(count, 0.5 * b.diameter);
  const auto centres = insert_without_overlap(radii, radius, 0.0, 0.25, rng);
  const int first = w.particles().size();
  for (int k = 0; k < count; ++k) w.particles().add(centres[k], radii[k], density, mat);
  const int ring = w.add_wall(
      make_shell_wall("base ring", w.materials().id(s.container.material),
                      ShellGeometry::cylinder(0, 0, 2 * radius, 0.0,
                                              2 * b.diameter * base_layers(b) + 0.05, 0.002)));
  // Without friction the particles spread into full layers instead of heaping; but nothing
  // then stops frictionless spheres gliding on the plate, so friction comes back for the rest.
  const ContactOptions with_friction = w.settings().contact;
  ContactOptions frictionless = with_friction;
  frictionless.tangential_model = TangentialModel::none;
  frictionless.rolling = RollingModel::none;
  w.set_contact_options(frictionless);
  const double spread_time = 0.6 * s.protocol.base_settle_time;
  run.phase("base spread", spread_time, false, [] { return false; });
  w.set_contact_options(with_friction);
  const PhaseReport rep = run.phase("base", s.protocol.base_settle_time - spread_time,
                                    s.protocol.rest_detection, [] { return false; });
  run.warn_if_not_at_rest(rep, "protocol.base_settle_time");
  double top = 0.0;
  for (int i = 0; i < w.particles().size(); ++i) {
    if (w.particles().id[i] < first) continue;  // rows may be reordered; ids are stable
    top = std::max(top, w.particles().position[i].z + w.particles().radius[i]);
    w.freeze_particle(i);
  }
  w.remove_wall(ring);
  r.base_particles = count;
  return top;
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

}  // namespace

PileResult run_pile_test(const Scenario& s, const RunOptions& o) {
  validate_scenario(s);
  const auto wall0 = Clock::now();
  PileResult r;
  r.scenario = s;
  for (const auto& m : s.materials) r.material_names.push_back(m.name);
  std::mt19937_64 rng(s.seed);

  WorldSettings ws;
  ws.time_step = s.time_step;
  ws.time_step_fraction = s.time_step_fraction;
  ws.threads = o.threads;
  ws.sort_interval = 10;  // keeps partners near in memory as the pile mixes (measured: issue 4)
  ws.contact.normal = parse_normal_model(s.contact.normal);
  ws.contact.damping = parse_damping_model(s.contact.damping);
  ws.contact.tangential_model = parse_tangential_model(s.contact.tangential);
  ws.contact.rolling = parse_rolling_model(s.contact.rolling);
  ws.contact.limit_normal_force = s.contact.limit_normal_force;
  ws.contact.rolling_options.epsd_viscosity = s.contact.rolling_viscosity;
  // The sample's diameters decide the footprint and the domain.
  const Material* sample_mat = s.find_material(s.sample.material);
  const std::vector<double> diameters = draw_sample_diameters(s.sample, sample_mat->density, rng);
  if (diameters.empty()) throw InputError("key 'sample' describes no particles");
  double d_mean = 0, d_max = 0, volume = 0;
  for (double d : diameters) {
    d_mean += d / diameters.size();
    d_max = std::max(d_max, d);
    volume += M_PI / 6 * d * d * d;
  }
  const double footprint = pile_footprint_radius(volume);
  const double base_radius = s.base.radius > 0 ? s.base.radius : base_auto_radius(volume, d_max);
  const double reach = std::max({base_radius, footprint, s.container.widest_diameter()}) * 3 + 0.5;
  ws.domain_min = {-reach, -reach, -0.5};
  ws.domain_max = {reach, reach, 10.0};
  World w(build_table(s), ws);
  const int steel =
      w.materials().id(s.base.kind == "steel" ? s.base.material : s.container.material);
  w.add_wall(make_plane_wall("base plate", steel, {0, 0, 0}, {0, 0, 1}));

  ProtocolRunner run(s, o, w, r);
  double base_top = 0.0;
  if (s.base.kind == "particles") base_top = build_particle_base(s, w, run, base_radius, rng, r);
  run.base_z = base_top;

  // The container stands on the base (or a gap above it); the sample is inserted inside it
  // at random.
  const ContainerSpec& box = s.container;
  const std::vector<int> container = add_container_walls(w, box, base_top);
  const double lower_edge0 = base_top + box.lower_gap();
  std::vector<double> radii(diameters.size());
  for (std::size_t k = 0; k < radii.size(); ++k) radii[k] = 0.5 * diameters[k];
  const auto centres = insert_without_overlap(radii, container_insertion_reach(box, 0.01 * d_max),
                                              0.5 * box.widest_diameter(), lower_edge0, 0.3, rng);
  const int mat = w.materials().id(s.sample.material);
  const int first_sample = w.particles().size();
  for (std::size_t k = 0; k < radii.size(); ++k)
    w.particles().add(centres[k], radii[k], sample_mat->density, mat);
  r.particles = static_cast<int>(radii.size());
  w.prepare();
  for (const auto& warn : w.warnings()) r.warnings.push_back(warn);

  const ProtocolSpec& p = s.protocol;
  const PhaseReport settle =
      run.phase("settle", p.settle_time, p.rest_detection, [] { return false; });
  run.warn_if_not_at_rest(settle, "protocol.settle_time");

  // Lift: a fixed distance, or until the lower edge is a margin above the pile's apex.
  for (int c : container) w.wall(c).velocity = {0, 0, p.lift_speed};
  auto apex = [&] {
    double top = 0;
    const Particles& q = w.particles();
    for (int i = 0; i < q.size(); ++i)
      if (!q.frozen[i]) top = std::max(top, q.position[i].z + q.radius[i]);
    return top;
  };
  const bool auto_lift = p.lift_distance <= 0;
  const double lift_limit = auto_lift ? p.lift_max_time : p.lift_distance / p.lift_speed;
  const PhaseReport lift = run.phase("lift", lift_limit, false, [&] {
    if (!auto_lift) return false;
    return lower_edge0 + w.wall(container[0]).displacement.z > apex() + p.lift_margin * d_mean;
  });
  for (int c : container) w.wall(c).velocity = {};
  if (auto_lift && lift.simulated_seconds >= p.lift_max_time - w.dt())
    r.warnings.push_back(
        "phase 'lift' reached protocol.lift_max_time before the container cleared "
        "the apex");

  const PhaseReport fin = run.phase("final", p.final_time, p.rest_detection, [] { return false; });
  run.warn_if_not_at_rest(fin, "protocol.final_time");
  if (o.frame && s.output.vtk) o.frame(w, "final");

  // Measure the pile (sample particles only) above the base.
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
