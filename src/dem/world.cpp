// World set-up, the velocity Verlet step, blow-up guards and diagnostics.
#include "dem/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include "dem/contact/rolling_limiter.hpp"
#include "dem/errors.hpp"
#include "dem/finish_pass.hpp"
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
  std::vector<double> shares;
  if (static_cast<int>(settings_.tuning.thread_shares.size()) == threads_) {
    shares = settings_.tuning.thread_shares;
    double sum = 0.0;
    for (double s : shares) {
      if (!(s > 0.0) || !std::isfinite(s))
        throw InputError("key 'tuning.thread_shares' has " + std::to_string(s) +
                         "; allowed: one share in (0, inf) per thread");
      sum += s;
    }
    for (double& s : shares) s /= sum;
  }
  partition_.set_shares(std::move(shares));
  thread_busy_.assign(threads_, ThreadBusy{});
  passes_since_balance_ = 0;
  if (prepared_) split_particles();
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
  wall_block_force_.clear();  // resized for the new wall count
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
  const ContactOptions& c = settings_.contact;
  if (c.rolling_limiter != RollingLimiter::none && c.rolling != RollingModel::none &&
      !is_constant_torque(c.rolling))
    throw InputError(std::string("the moment limiter (contact.rolling_limiter) is for the "
                                 "constant-torque rolling models cdt, edem_rvd and edem_standard, "
                                 "not ") +
                     rolling_model_name(c.rolling));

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
  force_sum_.assign(n, Vec3{});
  torque_sum_.assign(n, Vec3{});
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
  // timers. The thread shares then correct for what the weights miss (balance_threads).
  constexpr long kTouchingWeight = 3, kWallFeatureWeight = 4, kParticleWeight = 2;
  const int n = particles_.size();
  const std::uint8_t* touching = std::as_const(neighbours_).touching();
  std::vector<long> work(n, kParticleWeight);
  for (int i = 0; i < n; ++i)
    for (int k = neighbours_.row_begin(i); k < neighbours_.row_end(i); ++k)
      work[i] += 1 + kTouchingWeight * touching[k];
  for (const WallCandidates& wl : wall_lists_)
    for (std::size_t c = 0; c < wl.particle.size(); ++c)
      work[wl.particle[c]] += kWallFeatureWeight * (wl.offset[c + 1] - wl.offset[c]);
  partition_.assign(std::move(work), threads_, neighbours_);
  fill_ghost_history();
}

void World::fill_ghost_history() {
  ghost_history_.resize(2 * threads_);
  const ContactHistory* history = std::as_const(neighbours_).histories();
  for (int t = 0; t < threads_; ++t) {
    const std::vector<GhostPair>& ghosts = partition_.ghosts(t);
    for (int c = 0; c < 2; ++c) ghost_history_[2 * t + c].resize(ghosts.size());
    std::vector<ContactHistory>& next = ghost_history_[2 * t + ghost_parity_];
    for (std::size_t g = 0; g < ghosts.size(); ++g) next[g] = history[ghosts[g].pair];
  }
}

void World::copy_ghost_history(int t) {
  const ContactHistory* history = std::as_const(neighbours_).histories();
  const int write = 1 - ghost_parity_;
  for (int u = t + 1; u < threads_; ++u) {
    const std::vector<GhostPair>& ghosts = partition_.ghosts(u);
    auto by_row = [](const GhostPair& g, int row) { return g.row < row; };
    const auto first = std::lower_bound(ghosts.begin(), ghosts.end(), partition_.begin(t), by_row);
    const auto last = std::lower_bound(first, ghosts.end(), partition_.end(t), by_row);
    std::vector<ContactHistory>& copy = ghost_history_[2 * u + write];
    for (auto g = first; g != last; ++g) copy[g - ghosts.begin()] = history[g->pair];
  }
}

void World::rebalance_threads() {
  // A window of 100 force passes: long enough for the clock to be accurate, short enough
  // to follow a virtual CPU that slows down for a few seconds.
  constexpr int kBalanceWindow = 100;
  if (threads_ < 2 || !settings_.tuning.balance_threads || ++passes_since_balance_ < kBalanceWindow)
    return;
  std::vector<double> busy(threads_);
  for (int t = 0; t < threads_; ++t) busy[t] = std::exchange(thread_busy_[t].seconds, 0.0);
  passes_since_balance_ = 0;
  partition_.rebalance(busy, neighbours_);
  fill_ghost_history();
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

template <bool kSum, bool kKick, bool kDrift>
void World::integrate_rows(const std::pair<int, int>* runs, int run_count, double kick_h,
                           DriftTally& d) {
  Particles& p = particles_;
  const double h = 0.5 * dt_, dt = dt_;
  const Vec3 g = settings_.gravity;
  const Vec3 lo = settings_.domain_min, hi = settings_.domain_max;
  const std::vector<Vec3>& ref = neighbours_.reference_positions();
  const bool have_ref = static_cast<int>(ref.size()) == p.size();
  // Tallied in locals: d sits beside the other threads' tallies, and a store to it per
  // particle would bounce that cache line between the cores.
  int bad = d.bad;
  double max_d2 = d.max_d2;
  // The summing passes take several rows at a time in blocks, with the same operations.
  const int width = kSum ? finish_block_width(settings_.tuning.simd_width) : 0;
  const bool in_blocks = width > 0;
  const FinishArrays arrays{
      p.position.data(), p.velocity.data(),    p.omega.data(),     p.force.data(),
      p.torque.data(),   force_sum_.data(),    torque_sum_.data(), p.mass.data(),
      p.inv_mass.data(), p.inv_inertia.data(), p.frozen.data(),    have_ref ? ref.data() : nullptr};
  const FinishParams params{g, kick_h, h, dt, lo, hi};
  // One pass, each value loaded and stored once; the operations and their order are those
  // of the separate passes (E24), so the bits are too.
  if (in_blocks) {
    FinishTally tally{bad, max_d2};
    finish_blocks(width, arrays, params, runs, run_count, kKick, kDrift, tally);
    bad = tally.bad;
    max_d2 = tally.max_d2;
  }
  // One row at a time: without AVX2, with SimdWidth::one, and for the drift-only pass.
  const int loop_runs = in_blocks ? 0 : run_count;
  for (int run = 0; run < loop_runs; ++run) {
    for (int i = runs[run].first; i < runs[run].second; ++i) {
      Vec3 f, tq;
      if constexpr (kSum) {
        f = p.frozen[i] ? Vec3{} : g * p.mass[i];
        f += force_sum_[i];
        tq += torque_sum_[i];  // +0 plus the sum: a sum of -0 gives +0
        // Zeroed here, where the row is in the cache anyway: the sums are zero at the start
        // of every force pass without a pass of their own.
        force_sum_[i] = torque_sum_[i] = Vec3{};
        // Stored for the caller only when the step ends here: inside run() the next
        // step's opening half uses them at once and nothing else reads them (about 100
        // bytes of memory traffic per particle-step saved on beds beyond the caches).
        if constexpr (!kDrift) {
          p.force[i] = f;
          p.torque[i] = tq;
        }
      } else {
        f = p.force[i];
        tq = p.torque[i];
      }
      if constexpr (!kKick && !kDrift) continue;
      Vec3 v = p.velocity[i], w = p.omega[i];
      const double inv_m = p.inv_mass[i], inv_i = p.inv_inertia[i];
      if constexpr (kKick) {  // the closing half kick; frozen rows have zero inverse mass
        v += f * (kick_h * inv_m);
        w += tq * (kick_h * inv_i);
      }
      if constexpr (kDrift) {  // the opening half kick and the drift
        v += f * (h * inv_m);
        w += tq * (h * inv_i);
        const Vec3 x = p.position[i] + v * dt;
        p.position[i] = x;
        const bool inside = x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y &&
                            x.z >= lo.z && x.z <= hi.z;  // false for NaN too
        if (!inside || !is_finite(v) || !is_finite(w)) bad = std::min(bad, i);
        if (have_ref) max_d2 = std::max(max_d2, norm2(x - ref[i]));
      }
      p.velocity[i] = v;
      p.omega[i] = w;
    }
  }
  if constexpr (kDrift) {
    d.bad = bad;
    d.max_d2 = have_ref ? max_d2 : INFINITY;  // no list yet: build one
  }
}

void World::limit_rolling_rows(const std::pair<int, int>* runs, int run_count) {
  Particles& p = particles_;
  for (int run = 0; run < run_count; ++run)
    for (int i = runs[run].first; i < runs[run].second; ++i) {
      torque_sum_[i] = limit_rolling_torque(torque_sum_[i], rolling_sum_[i].torque,
                                            rolling_sum_[i].cap, p.omega[i], p.inv_inertia[i], dt_);
      rolling_sum_[i] = RollingSum{};
    }
}

void World::finish_rows(const std::vector<std::pair<int, int>>& runs, int t, double kick_h,
                        bool drift_next) {
  DriftTally& d = thread_drift_[t];
  const auto* r = runs.data();
  const int count = static_cast<int>(runs.size());
  if (limiting()) limit_rolling_rows(r, count);
  if (drift_next && kick_h > 0.0)
    integrate_rows<true, true, true>(r, count, kick_h, d);
  else if (drift_next)
    integrate_rows<true, false, true>(r, count, kick_h, d);
  else if (kick_h > 0.0)
    integrate_rows<true, true, false>(r, count, kick_h, d);
  else
    integrate_rows<true, false, false>(r, count, kick_h, d);
}

void World::drift_rows(int begin, int end, DriftTally& d) {
  const std::pair<int, int> run{begin, end};
  integrate_rows<false, false, true>(&run, 1, 0.0, d);
}

void World::collect_drift() {
  drift_tally_ = DriftTally{};
  for (const DriftTally& d : thread_drift_) {
    drift_tally_.bad = std::min(drift_tally_.bad, d.bad);
    drift_tally_.max_d2 = std::max(drift_tally_.max_d2, d.max_d2);
  }
}

void World::advance(bool drift_next) {
  if (!prepared_ || static_cast<int>(force_sum_.size()) != particles_.size()) prepare();
  if (!drifted_) {
    // Each thread drifts the rows it owns (split_particles), the same rows it sums.
    thread_drift_.assign(threads_, DriftTally{});
#pragma omp parallel num_threads(threads_)
    {
      const int t = thread_id();
      drift_rows(partition_.begin(t), partition_.end(t), thread_drift_[t]);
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
  b += neighbours_.memory_bytes() + bytes(pair_params_) + bytes(force_sum_) + bytes(torque_sum_) +
       bytes(rolling_sum_) + bytes(wall_block_force_);
  for (int t = 0; t < partition_.threads(); ++t)
    b += bytes(partition_.ghosts(t)) + bytes(partition_.shared_runs(t)) +
         bytes(partition_.free_runs(t));
  for (const auto& h : ghost_history_) b += bytes(h);
  for (const auto& wl : wall_lists_)
    b += bytes(wl.particle) + bytes(wl.offset) + bytes(wl.feature) + bytes(wl.history);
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
