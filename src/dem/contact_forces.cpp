// Force computation: particle-particle contacts over the half neighbour list, then
// particle-wall contacts, then gravity, summed per particle in one order for any number of
// threads (see RowPartition), so results do not depend on the thread count.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "dem/contact/contact_batch.hpp"
#include "dem/thread_id.hpp"
#include "dem/walls/mesh_contacts.hpp"
#include "dem/world.hpp"

namespace repose {

namespace {
// What the gather reads, as restrict pointers: the stores into the batch cannot alias
// them, which lets the compiler keep the arrays' addresses in registers.
struct PairInputs {
  const Vec3* __restrict x;
  const Vec3* __restrict v;
  const Vec3* __restrict w;
  const double* __restrict radius;
  const double* __restrict inv_mass;
  const double* __restrict inv_roll;
  const int* __restrict material;
  const PairParams* __restrict pair;
  int nmat;
  PairInputs(const Particles& p, const std::vector<PairParams>& params, int materials)
      : x(p.position.data()),
        v(p.velocity.data()),
        w(p.omega.data()),
        radius(p.radius.data()),
        inv_mass(p.inv_mass.data()),
        inv_roll(p.inv_roll_inertia.data()),
        material(p.material.data()),
        pair(params.data()),
        nmat(materials) {}
};
// Whether the sphere at xi with radius Ri touches partner j: one expression for the
// owner's filter and the ghost pass, so that both see the same contacts.
[[gnu::always_inline]] inline bool touches(const PairInputs& in, const Vec3& xi, double Ri, int j) {
  const double rsum = Ri + in.radius[j];
  return norm2(in.x[j] - xi) < rsum * rsum;
}
// The data of pair (i, j) into lane m: one expression for a pair evaluated by its row's owner
// and as a ghost, so that both get the same bits.
[[gnu::always_inline]] inline void gather_pair(ContactBatch& b, int m, const PairInputs& in, int i,
                                               int j, const ContactHistory& h) {
  b.set_pair(m, in.x[j] - in.x[i], in.v[i] - in.v[j], in.w[i], in.w[j], in.radius[i], in.radius[j],
             in.inv_mass[i] + in.inv_mass[j], in.inv_roll[i] + in.inv_roll[j]);
  b.set_params(m, in.pair[in.material[i] * in.nmat + in.material[j]]);
  b.set_history(m, h);
}

// Software prefetch for the pair pass of beds larger than the last-level cache, where every
// array is read from memory once per step. Two access patterns there escape the hardware's
// stream detection:
// - a row's partners reach a whole layer of cells ahead, so the first row to reach a
//   partner row misses on every array the pair reads. Rows in cell order reach ahead almost
//   monotonically: a cursor kept kRowsBeyond rows past the farthest partner so far fetches
//   each partner row once, before its first use;
// - the history is read in list order but only where pairs touch: a second cursor fetches
//   the history lines of the rows kHistoryRows ahead.
// Smaller beds sit in the caches, where the prefetches only cost instructions (9 % measured
// on a bed of 2e4 particles), hence EngineTuning::prefetch_from_rows. No value changes: a
// prefetch only moves data.
// The force and torque sums are fetched for writing only in the thread's own rows: the
// others' owners write them (a ghost pair's force on them is added by their owner).
// Blocks of kBlock rows lie wholly inside or outside, as boundaries are multiples of
// RowPartition::kAlign.
class PairPrefetch {
 public:
  static constexpr int kRowsBeyond = 16, kHistoryRows = 4;

  PairPrefetch(const PairInputs& in, const Vec3* force, const Vec3* torque, const int* offset,
               const int* partner, const ContactHistory* history, int rows, int first_row,
               int row_end)
      : in_(in),
        force_(force),
        torque_(torque),
        offset_(offset),
        partner_(partner),
        history_(history),
        rows_(rows),
        row_end_(row_end),
        partner_cursor_(first_row & ~(kBlock - 1)),
        history_cursor_(address(history + offset[first_row])) {}

  // Called as the filter reaches `row`.
  void ahead_of(int row) {
    const std::uintptr_t history_until =
        address(history_ + offset_[std::min(row + kHistoryRows, row_end_)]);
    for (; history_cursor_ < history_until; history_cursor_ += kLine)
      __builtin_prefetch(reinterpret_cast<const void*>(history_cursor_), 1);
    const int k_end = offset_[row + 1];
    if (k_end == offset_[row]) return;
    const int until = std::min(rows_, partner_[k_end - 1] + kRowsBeyond);
    for (; partner_cursor_ < until; partner_cursor_ += kBlock) {
      const int r = partner_cursor_;
      block<false>(in_.x, r);
      block<false>(in_.v, r);
      block<false>(in_.w, r);
      if (r < row_end_) {  // the pair pass adds into them
        block<true>(force_, r);
        block<true>(torque_, r);
      }
      block<false>(in_.radius, r);
      block<false>(in_.inv_mass, r);
      block<false>(in_.inv_roll, r);
      block<false>(in_.material, r);
    }
  }

 private:
  static constexpr int kBlock = 8, kLine = 64;  // rows per cursor step; cache line bytes
  static_assert(RowPartition::kAlign % kBlock == 0);
  // Addresses as integers: the last block may reach past an array's end, where a pointer
  // may not point (a prefetch of any address is harmless).
  template <class T>
  static std::uintptr_t address(const T* p) {
    return reinterpret_cast<std::uintptr_t>(p);
  }
  // The lines of rows [r, r + kBlock) of array a, which need not start on a line.
  template <bool kWrite, class T>
  static void block(const T* a, int r) {
    const std::uintptr_t first = address(a) + r * sizeof(T), bytes = kBlock * sizeof(T);
    for (std::uintptr_t o = 0; o < bytes; o += kLine)
      __builtin_prefetch(reinterpret_cast<const void*>(first + o), kWrite);
    __builtin_prefetch(reinterpret_cast<const void*>(first + bytes - 1), kWrite);
  }
  const PairInputs& in_;
  const Vec3 *force_, *torque_;
  const int *offset_, *partner_;
  const ContactHistory* history_;
  int rows_, row_end_, partner_cursor_;
  std::uintptr_t history_cursor_;
};
}  // namespace

// Runs inside the parallel region of compute_forces. Three stages per batch of contacts: a
// branch-free filter collects the touching pairs of the list, their data is gathered into a
// ContactBatch and evaluated in one vectorised loop, then forces, torques and history are
// scattered back in list order.
void World::compute_pair_forces(int t, ThreadTotals& acc) {
  const PairInputs in(particles_, pair_params_, materials_.size());
  const Vec3* __restrict x = in.x;
  const double* __restrict radius = in.radius;
  const int* __restrict offset = neighbours_.offsets();
  const int* __restrict partner = neighbours_.partners();
  ContactHistory* __restrict history = neighbours_.histories();
  std::uint8_t* __restrict touching = neighbours_.touching();
  Vec3* __restrict F = force_sum_.data();
  Vec3* __restrict T = torque_sum_.data();
  RollingSum* __restrict Roll = rolling_sum_.data();
  const bool limit = limiting();
  long contacts = 0;
  double max_ratio = 0.0;

  constexpr int kBatch = ContactBatch::kSize;
  ContactBatch b;
  int lane_pair[kBatch], lane_row[kBatch];
  // Forces on the current row's particle are summed here and stored once per row.
  int row_open = -1;
  Vec3 Fi, Ti, Mi;  // force, torque, and the rolling part of the torque
  double Ci = 0.0;  // the rolling caps
  auto flush_row = [&] {
    if (row_open >= 0) {
      F[row_open] += Fi;
      T[row_open] += Ti;
      if (limit) {
        Roll[row_open].torque += Mi;
        Roll[row_open].cap += Ci;
      }
    }
    Fi = Ti = Mi = Vec3{};
    Ci = 0.0;
  };

  const int row_end = partition_.end(t);
  int i = partition_.begin(t);
  int k = i < row_end ? offset[i] : 0;
  const bool prefetch = particles_.size() >= settings_.tuning.prefetch_from_rows;
  PairPrefetch prefetcher(in, F, T, offset, partner, history, particles_.size(), i, row_end);
  while (i < row_end) {
    // Filter: the next touching pairs, up to a batch (no unpredictable branch: every pair
    // takes the next free lane, which only a touching pair keeps). A pair that has just
    // opened forgets its history (once, not every step while it stays open).
    int filled = 0;
    for (; i < row_end && filled < kBatch; ++i, k = offset[i]) {
      if (prefetch) prefetcher.ahead_of(i);
      const Vec3 xi = x[i];
      const double Ri = radius[i];
      const int k_end = offset[i + 1];
      for (; k < k_end && filled < kBatch; ++k) {
        const int j = partner[k];
        const std::uint8_t now = touches(in, xi, Ri, j);
        if (touching[k] > now) history[k] = ContactHistory{};
        touching[k] = now;
        lane_pair[filled] = k;
        lane_row[filled] = i;
        filled += now;
      }
      if (k < k_end) break;  // the batch is full inside this row: resume here
    }
    if (filled == 0) continue;

    for (int m = 0; m < filled; ++m) {
      const int kk = lane_pair[m];
      gather_pair(b, m, in, lane_row[m], partner[kk], history[kk]);
    }
    evaluate_contact_batch(settings_.contact.rolling, b, filled, settings_.contact, dt_,
                           settings_.tuning.simd_width);

    // Scatter, in list order: the same sums in the same order as one contact at a time.
    for (int m = 0; m < filled; ++m) {
      const int kk = lane_pair[m], ii = lane_row[m], j = partner[kk];
      if (ii != row_open) {
        flush_row();
        row_open = ii;
      }
      history[kk] = b.history(m);
      const Vec3 f = b.force_i(m);
      Fi += f;
      Ti += b.torque_i(m);
      if (limit) {
        Mi += b.rolling_i(m);
        Ci += b.cap_i[m];
      }
      if (j < row_end) {  // else a ghost pair of j's owner
        F[j] -= f;
        T[j] += b.torque_j(m);
        if (limit) {
          Roll[j].torque += b.rolling_j(m);
          Roll[j].cap += b.cap_j[m];
        }
      }
      // The largest overlap ratio, divided only when it grows (rare after the first steps).
      const double Rmin = std::min(b.Ri[m], b.Rj[m]);
      if (b.overlap[m] > max_ratio * Rmin) max_ratio = b.overlap[m] / Rmin;
    }
    contacts += filled;
  }
  flush_row();
  acc.contacts += contacts;
  acc.max_overlap_ratio = std::max(acc.max_overlap_ratio, max_ratio);
}

// Runs inside the parallel region of compute_forces, first: the pairs that lower threads list
// with thread t's particles, evaluated again for the force on those particles (in list
// order, which is ascending row order). The history comes from the copy the owner left in
// the last pass; for a touching pair it is the one the owner uses now, since a pair's
// history is cleared when it opens and only then.
void World::compute_ghost_pairs(int t) {
  const std::vector<GhostPair>& ghosts = partition_.ghosts(t);
  const PairInputs in(particles_, pair_params_, materials_.size());
  const Vec3* __restrict x = in.x;
  const double* __restrict radius = in.radius;
  const int* __restrict partner = neighbours_.partners();
  const ContactHistory* __restrict history = ghost_history_[2 * t + ghost_parity_].data();
  Vec3* __restrict F = force_sum_.data();
  Vec3* __restrict T = torque_sum_.data();
  RollingSum* __restrict Roll = rolling_sum_.data();
  const bool limit = limiting();
  constexpr int kBatch = ContactBatch::kSize;
  ContactBatch b;
  int lane_ghost[kBatch];
  const int count = static_cast<int>(ghosts.size());
  for (int g = 0; g < count;) {
    int filled = 0;
    for (; g < count && filled < kBatch; ++g) {
      const int i = ghosts[g].row, j = partner[ghosts[g].pair];
      lane_ghost[filled] = g;
      filled += touches(in, x[i], radius[i], j);
    }
    for (int m = 0; m < filled; ++m) {
      const GhostPair& gp = ghosts[lane_ghost[m]];
      gather_pair(b, m, in, gp.row, partner[gp.pair], history[lane_ghost[m]]);
    }
    evaluate_contact_batch(settings_.contact.rolling, b, filled, settings_.contact, dt_,
                           settings_.tuning.simd_width);
    for (int m = 0; m < filled; ++m) {
      const int j = partner[ghosts[lane_ghost[m]].pair];
      F[j] -= b.force_i(m);
      T[j] += b.torque_j(m);
      if (limit) {
        Roll[j].torque += b.rolling_j(m);
        Roll[j].cap += b.cap_j[m];
      }
    }
  }
}

// Runs inside the parallel region of compute_forces, on every thread: thread t takes the
// wall's candidates among its own particle rows, after all their pair forces (so each
// particle's sum keeps one order), and needs no barrier between walls. The geometry gives
// each touching contact its normal and overlap; the contacts are then evaluated in batches.
void World::compute_wall_forces(int w, int t, ThreadTotals& acc) {
  const Particles& p = particles_;
  Vec3* __restrict F = force_sum_.data();
  Vec3* __restrict T = torque_sum_.data();
  RollingSum* __restrict Roll = rolling_sum_.data();
  const bool limit = limiting();
  Vec3* __restrict block_force = wall_block_force_.data() + w * wall_blocks();
  Wall& wall = walls_[w];
  WallCandidates& wl = wall_lists_[w];
  const Vec3 disp = wall.displacement;
  const TriangleMesh* mesh = nullptr;
  if (auto* m = std::get_if<std::shared_ptr<const TriangleMesh>>(&wall.geometry)) mesh = m->get();

  double max_ratio = 0.0;
  long contacts = 0;
  std::vector<MeshHit> hits;
  WallContactBatch b;
  b.wall_velocity = wall.velocity;
  int lane_particle[WallContactBatch::kSize];
  ContactHistory* lane_history[WallContactBatch::kSize];
  int filled = 0;
  // Evaluates the batch and adds its forces in contact order.
  auto flush = [&] {
    evaluate_contact_batch(settings_.contact.rolling, b, filled, settings_.contact, dt_,
                           settings_.tuning.simd_width);
    for (int m = 0; m < filled; ++m) {
      const int i = lane_particle[m];
      const Vec3 f = b.force_i(m);
      F[i] += f;
      T[i] += b.torque_i(m);
      if (limit) {
        Roll[i].torque += b.rolling_i(m);
        Roll[i].cap += b.cap_i[m];
      }
      block_force[i / RowPartition::kAlign] -= f;
      *lane_history[m] = b.history(m);
    }
    contacts += filled;
    filled = 0;
  };
  // One contact of particle i with the wall: unit normal n towards the wall, overlap.
  auto add = [&](int i, const Vec3& n, double overlap, ContactHistory& hist) {
    const int m = filled++;
    lane_particle[m] = i;
    lane_history[m] = &hist;
    b.set_contact(m, n, overlap, p.velocity[i], p.omega[i], p.radius[i], p.mass[i],
                  p.inv_roll_inertia[i]);
    b.set_params(m, params(p.material[i], wall.material));
    b.set_history(m, hist);
    max_ratio = std::max(max_ratio, overlap / p.radius[i]);
    if (filled == WallContactBatch::kSize) flush();
  };
  // Candidates are in ascending particle order.
  const auto first = wl.particle.begin();
  const int k_lo = std::lower_bound(first, wl.particle.end(), partition_.begin(t)) - first;
  const int k_hi = std::lower_bound(first, wl.particle.end(), partition_.end(t)) - first;
  for (int k = k_lo; k < k_hi; ++k) {
    const int i = wl.particle[k];
    const double R = p.radius[i];
    const Vec3 x = p.position[i] - disp;  // in the wall's own frame
    const int f0 = wl.offset[k], f1 = wl.offset[k + 1];
    if (const auto* plane = std::get_if<PlaneGeometry>(&wall.geometry)) {
      const double d = plane->signed_distance(x);
      if (d < R)
        add(i, -plane->normal, R - d, wl.history[f0]);
      else
        wl.history[f0] = ContactHistory{};
    } else if (const auto* shell = std::get_if<ShellGeometry>(&wall.geometry)) {
      const ShellGeometry::Closest cp = shell->closest(x);
      if (cp.distance < R)
        add(i, cp.normal, R - cp.distance, wl.history[f0]);
      else
        wl.history[f0] = ContactHistory{};
    } else {
      hits.clear();
      for (int f = f0; f < f1; ++f) {
        MeshHit h;
        h.triangle = wl.feature[f];
        h.closest = mesh->closest_point(h.triangle, x);
        h.distance = norm(x - h.closest.point);
        hits.push_back(h);
      }
      resolve_mesh_contacts(*mesh, hits, x, R);
      for (int f = f0; f < f1; ++f) {
        const MeshHit& h = hits[f - f0];
        if (!h.active) {
          wl.history[f] = ContactHistory{};
          continue;
        }
        Vec3 n;
        if (h.distance > 1e-9 * R) {
          n = (h.closest.point - x) * (1.0 / h.distance);
        } else {
          // Centre (almost) on the surface: the direction is rounding noise. Push the
          // particle back to the side it came from, judged by its velocity relative to
          // the wall along the facet normal (a mesh is two-sided).
          const auto& tv = mesh->triangle(h.triangle);
          n = cross(mesh->vertex(tv[1]) - mesh->vertex(tv[0]),
                    mesh->vertex(tv[2]) - mesh->vertex(tv[0]));
          n *= 1.0 / norm(n);
          if (dot(p.velocity[i] - wall.velocity, n) < 0.0) n = -n;
        }
        add(i, n, R - h.distance, wl.history[f]);
      }
    }
  }
  if (filled > 0) flush();
  acc.wall_contacts += contacts;
  acc.max_overlap_ratio = std::max(acc.max_overlap_ratio, max_ratio);
}

// One parallel region per step for all contact work, with one barrier. Thread t:
//   1. adds its ghost pairs, then evaluates its own rows, then leaves the history of the
//      pairs that are ghosts of higher threads for their next pass, then its wall contacts;
//   2. sums the forces plus gravity, with the closing half kick (kick_h > 0) and with
//      drift_next the next step's opening half, for the rows no other thread reads;
//   3. barrier (every thread has read the others' rows); 2. for its shared rows.
// Each particle's force is thus summed in ascending row order, then its own row, then its
// walls: the same order for any number of threads and any split.
void World::compute_forces(double kick_h, bool drift_next) {
  if (static_cast<int>(thread_totals_.size()) != threads_) thread_totals_.resize(threads_);
  if (static_cast<int>(thread_busy_.size()) != threads_) thread_busy_.assign(threads_, {});
  if (drift_next || static_cast<int>(thread_drift_.size()) != threads_)
    thread_drift_.assign(threads_, DriftTally{});
  if (limiting() && static_cast<int>(rolling_sum_.size()) != particles_.size()) {
    rolling_sum_.assign(particles_.size(), RollingSum{});
  }
  const std::size_t blocks = wall_count() * static_cast<std::size_t>(wall_blocks());
  if (wall_block_force_.size() != blocks) wall_block_force_.assign(blocks, Vec3{});
  for (auto& acc : thread_totals_) acc.reset();
#pragma omp parallel num_threads(threads_)
  {
    using Clock = std::chrono::steady_clock;
    const int t = thread_id();
    ThreadTotals& acc = thread_totals_[t];
    const RowPartition& part = partition_;
    auto start = Clock::now();
    compute_ghost_pairs(t);
    compute_pair_forces(t, acc);
    copy_ghost_history(t);
    for (int w = 0; w < wall_count(); ++w) compute_wall_forces(w, t, acc);
    finish_rows(part.free_runs(t), t, kick_h, drift_next);
    double busy = std::chrono::duration<double>(Clock::now() - start).count();
    if (threads_ > 1) {
#pragma omp barrier
      start = Clock::now();
      finish_rows(part.shared_runs(t), t, kick_h, drift_next);
      busy += std::chrono::duration<double>(Clock::now() - start).count();
    }
    thread_busy_[t].seconds += busy;
  }
  ghost_parity_ = 1 - ghost_parity_;
  if (drift_next) {
    collect_drift();
    drifted_ = true;
  }
  stats_ = StepStats{};
  for (const auto& acc : thread_totals_) {  // integer sums and maxima: any order
    contact_evaluations_ += acc.contacts + acc.wall_contacts;
    stats_.contacts += acc.contacts;
    stats_.wall_contacts += acc.wall_contacts;
    stats_.max_overlap_ratio = std::max(stats_.max_overlap_ratio, acc.max_overlap_ratio);
  }
  for (int w = 0; w < wall_count(); ++w) {
    Vec3 total;
    Vec3* block = wall_block_force_.data() + w * static_cast<std::size_t>(wall_blocks());
    for (int k = 0; k < wall_blocks(); ++k) {
      total += block[k];
      block[k] = Vec3{};
    }
    walls_[w].contact_force = total;
  }
  rebalance_threads();
}

}  // namespace repose
