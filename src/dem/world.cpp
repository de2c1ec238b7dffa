// World set-up, the velocity Verlet step, blow-up guards and diagnostics.
#include "dem/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include "dem/errors.hpp"
#include "dem/spatial_sort.hpp"
#include "dem/thread_id.hpp"

namespace repose {

World::World(MaterialTable materials, WorldSettings settings)
    : materials_(std::move(materials)), settings_(std::move(settings)) {
  set_threads(settings_.threads);
}

void World::set_threads(int threads) {
  if (threads < 1 || threads > 1024)
    throw InputError("key 'threads' = " + std::to_string(threads) +
                     " is out of range; allowed [1, 1024]");
  threads_ = settings_.threads = threads;
  if (prepared_) {
    split_particles();
    force_buffers_.assign(threads_, std::vector<Vec3>(particles_.size()));
    torque_buffers_.assign(threads_, std::vector<Vec3>(particles_.size()));
  }
}

int World::add_wall(Wall w) {
  if (w.material < 0 || w.material >= materials_.size())
    throw InputError("wall '" + w.name + "' has no valid material");
  walls_.push_back(std::move(w));
  wall_lists_.emplace_back();
  prepared_ = false;
  return wall_count() - 1;
}

void World::remove_wall(int i) {
  walls_.erase(walls_.begin() + i);
  wall_lists_.erase(wall_lists_.begin() + i);
  for (auto& acc : thread_totals_) acc.reset(wall_count());
}

void World::freeze_particle(int i) {
  Particles& p = particles_;
  p.frozen[i] = 1;
  p.velocity[i] = p.omega[i] = p.force[i] = p.torque[i] = {};
  p.inv_mass[i] = p.inv_inertia[i] = p.inv_roll_inertia[i] = 0.0;
  prepared_ = false;  // frozen pairs leave the neighbour list at the next build
}

void World::build_pair_params() {
  const int nm = materials_.size();
  pair_params_.assign(nm * nm, PairParams{});
  // Only the pairs that can meet must be defined: particle-particle and particle-wall.
  std::set<int> particle_mats(particles_.material.begin(), particles_.material.end());
  std::set<int> needed_walls;
  for (const auto& w : walls_) needed_walls.insert(w.material);
  auto fill = [&](int a, int b) {
    const PairParams p =
        make_pair_params(materials_.material(a), materials_.material(b), materials_.pair(a, b));
    pair_params_[a * nm + b] = pair_params_[b * nm + a] = p;
  };
  for (int a : particle_mats) {
    for (int b : particle_mats) fill(a, b);
    for (int w : needed_walls) fill(a, w);
  }
}

void World::prepare() {
  const int n = particles_.size();
  for (int i = 0; i < n; ++i)
    if (!(particles_.radius[i] > 0.0) || !std::isfinite(particles_.radius[i]))
      throw InputError("particle " + std::to_string(i) + ": radius " +
                       std::to_string(particles_.radius[i]) +
                       " is out of range; allowed (0, inf) m");
  build_pair_params();

  // Time step: the smallest particle of each material sets its bounds.
  TimeStepInputs in;
  in.impact_speed = settings_.impact_speed;
  in.max_rayleigh_fraction = settings_.max_rayleigh_fraction;
  in.rayleigh_fraction = settings_.time_step_fraction;
  for (int m = 0; m < materials_.size(); ++m) {
    double rmin = INFINITY, mass = 0;
    for (int i = 0; i < n; ++i)
      if (particles_.material[i] == m && particles_.radius[i] < rmin)
        rmin = particles_.radius[i], mass = particles_.mass[i];
    if (std::isfinite(rmin)) in.particles.push_back({m, rmin, mass});
  }
  for (const auto& w : walls_) in.wall_materials.push_back(w.material);
  warnings_.clear();
  if (!in.particles.empty()) {
    limits_ = repose::time_step_limits(materials_, in);
    dt_ = settings_.time_step > 0.0 ? settings_.time_step : limits_.recommended;
    warnings_ = check_time_step(dt_, limits_);
  } else {
    dt_ = settings_.time_step > 0.0 ? settings_.time_step : 1e-5;
  }

  double rmax = 0;
  for (double r : particles_.radius) rmax = std::max(rmax, r);
  neighbours_.set_skin(settings_.skin > 0.0 ? settings_.skin : 0.4 * rmax);
  force_buffers_.assign(threads_, std::vector<Vec3>(n));
  torque_buffers_.assign(threads_, std::vector<Vec3>(n));
  // Lists are rebuilt, not reset: contacts of particles that were already there (appended
  // particles keep the indices of the old ones) keep their history.
  prepared_ = true;
  drifted_ = false;
  update_lists(true);
  compute_forces();
}

void World::update_lists(bool force_rebuild, double max_displacement2) {
  const double half_skin2 = 0.25 * neighbours_.skin() * neighbours_.skin();
  if (max_displacement2 < 0.0) max_displacement2 = neighbours_.max_displacement2(particles_);
  const bool particles_moved = force_rebuild || neighbours_.exceeds_half_skin(max_displacement2);
  if (particles_moved) {
    // Sort at the first build (insertion order is often random) and then periodically.
    if (settings_.sort_interval > 0 &&
        (neighbours_.builds() == 0 ||
         neighbours_.builds() - builds_at_last_sort_ >= settings_.sort_interval))
      sort_particles();
    neighbours_.build(particles_, threads_);
  }
  for (int w = 0; w < wall_count(); ++w) {
    const WallCandidates& wl = wall_lists_[w];
    if (particles_moved || !wl.built ||
        norm2(walls_[w].displacement - wl.displacement_at_build) > half_skin2)
      rebuild_wall_candidates(w);
  }
  if (particles_moved) split_particles();
}

void World::sort_particles() {
  builds_at_last_sort_ = neighbours_.builds();
  double rmax = 0;
  for (double r : particles_.radius) rmax = std::max(rmax, r);
  const std::vector<int> order = spatial_order(particles_, 2.0 * rmax + neighbours_.skin());
  const std::vector<int> new_index = inverse_order(order);
  permute_particles(particles_, order);
  neighbours_.renumber(new_index);
  for (int w = 0; w < wall_count(); ++w) renumber_wall_candidates(w, new_index);
}

void World::split_particles() {
  // Work of a row, in units of one listed pair's distance test: a touching pair is also
  // gathered, evaluated and scattered, a wall candidate feature is located and evaluated
  // when it touches, and each particle is drifted and summed. The touching weight was
  // measured on a resting pile; the wall and particle weights are estimates from per-stage
  // timers (5 / 5 / 3 instead of 3 / 4 / 2 measured no better).
  constexpr long kTouchingWeight = 3, kWallFeatureWeight = 4, kParticleWeight = 2;
  const int n = particles_.size();
  const std::uint8_t* touching = std::as_const(neighbours_).touching();
  std::vector<long> work(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    long w = kParticleWeight;
    for (int k = neighbours_.row_begin(i); k < neighbours_.row_end(i); ++k)
      w += 1 + kTouchingWeight * touching[k];
    work[i + 1] = w;
  }
  for (const WallCandidates& wl : wall_lists_)
    for (std::size_t c = 0; c < wl.particle.size(); ++c)
      work[wl.particle[c] + 1] += kWallFeatureWeight * (wl.offset[c + 1] - wl.offset[c]);
  for (int i = 0; i < n; ++i) work[i + 1] += work[i];
  particle_split_.assign(threads_ + 1, n);
  particle_split_[0] = 0;
  int i = 0;
  for (int t = 1; t < threads_; ++t) {
    const long target = work[n] * t / threads_;
    while (i < n && work[i] < target) ++i;
    particle_split_[t] = i;
  }
  buffer_end_.assign(threads_, n);
}

void World::report_bad_particle(int bad) const {
  const Vec3 lo = settings_.domain_min, hi = settings_.domain_max;
  const Vec3& x = particles_.position[bad];
  const Vec3& v = particles_.velocity[bad];
  std::ostringstream m;
  m << "particle " << bad << " at step " << steps_ << " (t = " << time_ << " s): ";
  if (!is_finite(x) || !is_finite(v) || !is_finite(particles_.omega[bad]))
    m << "position or velocity is no longer finite";
  else
    m << "left the domain [" << lo.x << ", " << hi.x << "] x [" << lo.y << ", " << hi.y << "] x ["
      << lo.z << ", " << hi.z << "] m";
  m << "; position (" << x.x << ", " << x.y << ", " << x.z << ") m, velocity (" << v.x << ", "
    << v.y << ", " << v.z
    << ") m/s. Largest overlap in the last step: " << stats_.max_overlap_ratio * 100
    << " % of a radius. Likely cause: ";
  const bool finite = is_finite(x) && is_finite(v) && is_finite(particles_.omega[bad]);
  if (finite && steps_ >= 100 && stats_.max_overlap_ratio <= 0.05 && norm(v) < 50.0)
    m << "not a blow-up (small overlaps, a speed of " << norm(v)
      << " m/s): a particle thrown or rolled out of the domain, e.g. after a fall from a "
         "height; a larger domain or a gentler protocol keeps it";
  else if (steps_ < 100 || stats_.max_overlap_ratio > 0.05)
    m << "particles overlapping at insertion (insert them without overlap) or a time step too "
         "large for the contact stiffness";
  else
    m << "the time step " << dt_ << " s is too large for the contact stiffness (Rayleigh time "
      << limits_.rayleigh << " s, recommended " << limits_.recommended
      << " s), or a wall moving through the particles";
  throw SimulationError(m.str());
}

void World::drift_rows(int begin, int end, DriftTally& d) {
  Particles& p = particles_;
  const double h = 0.5 * dt_;
  const Vec3 lo = settings_.domain_min, hi = settings_.domain_max;
  const std::vector<Vec3>& ref = neighbours_.reference_positions();
  const bool have_ref = static_cast<int>(ref.size()) == p.size();
  // Tallied in locals: d sits beside the other threads' tallies, and a store to it per
  // particle would bounce that cache line between the cores.
  int bad = d.bad;
  double max_d2 = d.max_d2;
  for (int i = begin; i < end; ++i) {
    p.velocity[i] += p.force[i] * (h * p.inv_mass[i]);
    p.omega[i] += p.torque[i] * (h * p.inv_inertia[i]);
    p.position[i] += p.velocity[i] * dt_;
    const Vec3& x = p.position[i];
    const bool inside = x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z &&
                        x.z <= hi.z;  // false for NaN too
    if (!inside || !is_finite(p.velocity[i]) || !is_finite(p.omega[i])) bad = std::min(bad, i);
    if (have_ref) max_d2 = std::max(max_d2, norm2(x - ref[i]));
  }
  d.bad = bad;
  d.max_d2 = have_ref ? max_d2 : INFINITY;  // no list yet: build one
}

void World::collect_drift() {
  drift_tally_ = DriftTally{};
  for (const DriftTally& d : thread_drift_) {
    drift_tally_.bad = std::min(drift_tally_.bad, d.bad);
    drift_tally_.max_d2 = std::max(drift_tally_.max_d2, d.max_d2);
  }
}

void World::advance(bool drift_next) {
  if (!prepared_ ||
      static_cast<int>(force_buffers_.empty() ? 0 : force_buffers_[0].size()) != particles_.size())
    prepare();
  if (!drifted_) {
    // Each thread drifts the rows it owns (split_particles), the same rows it sums.
    thread_drift_.assign(threads_, DriftTally{});
#pragma omp parallel num_threads(threads_)
    {
      const int t = thread_id();
      drift_rows(particle_split_[t], particle_split_[t + 1], thread_drift_[t]);
    }
    collect_drift();
  }
  drifted_ = false;
  for (auto& w : walls_) w.displacement += w.velocity * dt_;
  time_ += dt_;
  ++steps_;
  if (drift_tally_.bad != std::numeric_limits<int>::max()) report_bad_particle(drift_tally_.bad);
  update_lists(false, drift_tally_.max_d2);
  compute_forces(0.5 * dt_, drift_next);  // the closing half kick, and maybe the next drift
}

std::size_t World::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  const Particles& p = particles_;
  std::size_t b = bytes(p.position) + bytes(p.velocity) + bytes(p.omega) + bytes(p.force) +
                  bytes(p.torque) + bytes(p.radius) + bytes(p.mass) + bytes(p.inv_mass) +
                  bytes(p.inv_inertia) + bytes(p.inv_roll_inertia) + bytes(p.material) +
                  bytes(p.frozen) + bytes(p.id);
  b += neighbours_.memory_bytes() + bytes(pair_params_) + bytes(particle_split_) +
       bytes(buffer_end_);
  for (const auto& wl : wall_lists_)
    b += bytes(wl.particle) + bytes(wl.offset) + bytes(wl.feature) + bytes(wl.history);
  for (const auto& f : force_buffers_) b += bytes(f);
  for (const auto& t : torque_buffers_) b += bytes(t);
  return b;
}

double World::kinetic_energy() const {
  double e = 0;
  for (int i = 0; i < particles_.size(); ++i) {
    if (particles_.frozen[i]) continue;
    e += 0.5 * particles_.mass[i] * norm2(particles_.velocity[i]) +
         0.5 / particles_.inv_inertia[i] * norm2(particles_.omega[i]);
  }
  return e;
}

double World::max_speed() const {
  double v2 = 0;
  for (int i = 0; i < particles_.size(); ++i)
    if (!particles_.frozen[i]) v2 = std::max(v2, norm2(particles_.velocity[i]));
  return std::sqrt(v2);
}

}  // namespace repose
