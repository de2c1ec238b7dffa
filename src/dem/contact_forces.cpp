// Force computation: particle-particle contacts over the half neighbour list into
// per-thread buffers (summed in thread order, so results are identical for a given thread
// count), then particle-wall contacts, then gravity.
#include <algorithm>
#include <cmath>

#include "dem/contact/contact_batch.hpp"
#include "dem/thread_id.hpp"
#include "dem/walls/mesh_contacts.hpp"
#include "dem/world.hpp"

namespace repose {

// Runs inside the parallel region of compute_forces, on every thread: thread t takes the
// rows particle_split_[t] .. [t+1] and writes into its own force and torque buffers.
// Three stages per batch of contacts: a branch-free filter collects the touching pairs of
// the list, their data is gathered into a ContactBatch and evaluated in one vectorised
// loop, then forces, torques and history are scattered back in list order.
void World::compute_pair_forces(int t, ThreadTotals& acc) {
  const Particles& p = particles_;
  // Local restrict pointers: the stores below cannot alias the inputs, which lets the
  // compiler keep the arrays' addresses in registers.
  const Vec3* __restrict x = p.position.data();
  const Vec3* __restrict v = p.velocity.data();
  const Vec3* __restrict w = p.omega.data();
  const double* __restrict radius = p.radius.data();
  const double* __restrict inv_mass = p.inv_mass.data();
  const double* __restrict inv_roll = p.inv_roll_inertia.data();
  const int* __restrict material = p.material.data();
  const int* __restrict offset = neighbours_.offsets();
  const int* __restrict partner = neighbours_.partners();
  ContactHistory* __restrict history = neighbours_.histories();
  std::uint8_t* __restrict touching = neighbours_.touching();
  const PairParams* __restrict pair = pair_params_.data();
  const int nmat = materials_.size();
  Vec3* __restrict F = force_buffers_[t].data();
  Vec3* __restrict T = torque_buffers_[t].data();
  long contacts = 0;
  double max_ratio = 0.0;

  constexpr int kBatch = ContactBatch::kSize;
  ContactBatch b;
  int lane_pair[kBatch], lane_row[kBatch];
  // Forces on the current row's particle are summed here and stored once per row.
  int row_open = -1;
  Vec3 Fi, Ti;
  auto flush_row = [&] {
    if (row_open >= 0) {
      F[row_open] += Fi;
      T[row_open] += Ti;
    }
    Fi = Ti = Vec3{};
  };

  // Rows split so that each thread gets the same work (split_particles; a settled pile has
  // its contacts at the bottom, where the low indices often are).
  const int row_hi = particle_split_[t + 1];
  int i = particle_split_[t];
  int last_partner = row_hi - 1;
  int k = i < row_hi ? offset[i] : 0;
  while (i < row_hi) {
    // Filter: the next touching pairs, up to a batch (no unpredictable branch: every pair
    // takes the next free lane, which only a touching pair keeps). A pair that has just
    // opened forgets its history (once, not every step while it stays open).
    int lanes = 0;
    for (; i < row_hi && lanes < kBatch; ++i, k = offset[i]) {
      const Vec3 xi = x[i];
      const double Ri = radius[i];
      const int k_end = offset[i + 1];
      for (; k < k_end && lanes < kBatch; ++k) {
        const int j = partner[k];
        const double rsum = Ri + radius[j];
        const std::uint8_t now = norm2(x[j] - xi) < rsum * rsum;
        if (touching[k] > now) history[k] = ContactHistory{};
        touching[k] = now;
        lane_pair[lanes] = k;
        lane_row[lanes] = i;
        lanes += now;
      }
      if (k < k_end) break;  // the batch is full inside this row: resume here
    }
    if (lanes == 0) continue;

    // Gather.
    for (int m = 0; m < lanes; ++m) {
      const int kk = lane_pair[m], ii = lane_row[m], j = partner[kk];
      b.set_pair(m, x[j] - x[ii], v[ii] - v[j], w[ii], w[j], radius[ii], radius[j],
                 inv_mass[ii] + inv_mass[j], inv_roll[ii] + inv_roll[j]);
      b.set_params(m, pair[material[ii] * nmat + material[j]]);
      b.set_history(m, history[kk]);
    }

    evaluate_contact_batch(settings_.contact.rolling, b, lanes, settings_.contact, dt_);

    // Scatter, in list order: the same sums in the same order as one contact at a time.
    for (int m = 0; m < lanes; ++m) {
      const int kk = lane_pair[m], ii = lane_row[m], j = partner[kk];
      if (ii != row_open) {
        flush_row();
        row_open = ii;
      }
      history[kk] = b.history(m);
      const Vec3 f = b.force_i(m);
      Fi += f;
      F[j] -= f;
      Ti += b.torque_i(m);
      T[j] += b.torque_j(m);
      last_partner = std::max(last_partner, j);
      // The largest overlap ratio, divided only when it grows (rare after the first steps).
      const double Rmin = std::min(b.Ri[m], b.Rj[m]);
      if (b.overlap[m] > max_ratio * Rmin) max_ratio = b.overlap[m] / Rmin;
    }
    contacts += lanes;
  }
  flush_row();
  buffer_end_[t] = last_partner + 1;
  acc.contacts += contacts;
  acc.max_overlap_ratio = std::max(acc.max_overlap_ratio, max_ratio);
}

// Runs inside the parallel region of compute_forces, on every thread: thread t takes the
// wall's candidates among its own particle rows and adds into its own buffers (no barrier
// needed between walls, and the sum of the buffers stays in thread order). The geometry gives each
// touching contact its normal and overlap; the contacts are then evaluated in batches.
void World::compute_wall_forces(int w, int t, ThreadTotals& acc) {
  const Particles& p = particles_;
  Vec3* __restrict F = force_buffers_[t].data();
  Vec3* __restrict T = torque_buffers_[t].data();
  Wall& wall = walls_[w];
  WallCandidates& wl = wall_lists_[w];
  const Vec3 disp = wall.displacement;
  const TriangleMesh* mesh = nullptr;
  if (auto* m = std::get_if<std::shared_ptr<const TriangleMesh>>(&wall.geometry)) mesh = m->get();

  double max_ratio = 0.0;
  Vec3 wall_force;
  long contacts = 0;
  std::vector<MeshHit> hits;
  WallContactBatch b;
  b.wall_velocity = wall.velocity;
  int lane_particle[WallContactBatch::kSize];
  ContactHistory* lane_history[WallContactBatch::kSize];
  int lanes = 0;
  // Evaluates the batch and adds its forces in contact order.
  auto flush = [&] {
    evaluate_contact_batch(settings_.contact.rolling, b, lanes, settings_.contact, dt_);
    for (int m = 0; m < lanes; ++m) {
      const int i = lane_particle[m];
      const Vec3 f = b.force_i(m);
      F[i] += f;
      T[i] += b.torque_i(m);
      wall_force -= f;
      *lane_history[m] = b.history(m);
    }
    contacts += lanes;
    lanes = 0;
  };
  // One contact of particle i with the wall: unit normal n towards the wall, overlap.
  auto add = [&](int i, const Vec3& n, double overlap, ContactHistory& hist) {
    const int m = lanes++;
    lane_particle[m] = i;
    lane_history[m] = &hist;
    b.set_contact(m, n, overlap, p.velocity[i], p.omega[i], p.radius[i], p.mass[i],
                  p.inv_roll_inertia[i]);
    b.set_params(m, params(p.material[i], wall.material));
    b.set_history(m, hist);
    max_ratio = std::max(max_ratio, overlap / p.radius[i]);
    if (lanes == WallContactBatch::kSize) flush();
  };
  // Candidates are in ascending particle order.
  const auto first = wl.particle.begin();
  const int k_lo = std::lower_bound(first, wl.particle.end(), particle_split_[t]) - first;
  const int k_hi = std::lower_bound(first, wl.particle.end(), particle_split_[t + 1]) - first;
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
  if (lanes > 0) flush();
  acc.wall_force[w] += wall_force;
  acc.wall_contacts += contacts;
  acc.max_overlap_ratio = std::max(acc.max_overlap_ratio, max_ratio);
}

// One parallel region per step for all contact work: pair and wall contacts into per-thread
// buffers, one barrier, then the ordered sum of the buffers plus gravity, fused with the
// closing half kick of the step when kick_h > 0 (two synchronisations per force pass).
// Each thread sums its own rows; buffer b can only hold forces on rows in
// [particle_split_[b], buffer_end_[b]), and only those are read (adding a buffer's zeros
// would change no bit: the running sum starts at +0 or a non-zero value). With drift_next,
// each block of rows is then drifted for the next step while it is still in the cache.
void World::compute_forces(double kick_h, bool drift_next) {
  if (static_cast<int>(thread_totals_.size()) != threads_) thread_totals_.resize(threads_);
  if (drift_next) thread_drift_.assign(threads_, DriftTally{});
  Particles& p = particles_;
  const Vec3 g = settings_.gravity;
  for (auto& acc : thread_totals_) acc.reset(wall_count());
#pragma omp parallel num_threads(threads_)
  {
    const int t = thread_id();
    ThreadTotals& acc = thread_totals_[t];
    compute_pair_forces(t, acc);
    for (int w = 0; w < wall_count(); ++w) compute_wall_forces(w, t, acc);
#pragma omp barrier
    constexpr int kBlock = 256;  // rows summed, then drifted, while in the first-level cache
    for (int i0 = particle_split_[t]; i0 < particle_split_[t + 1]; i0 += kBlock) {
      const int i1 = std::min(i0 + kBlock, particle_split_[t + 1]);
      for (int i = i0; i < i1; ++i) {
        Vec3 f = p.frozen[i] ? Vec3{} : g * p.mass[i];
        Vec3 tq;
        for (int b = 0; b <= t; ++b) {
          if (i >= buffer_end_[b]) continue;
          f += force_buffers_[b][i];
          tq += torque_buffers_[b][i];
          // Zeroed here, where the row is in the cache anyway: the buffers are zero at the
          // start of every force pass without a pass of their own.
          force_buffers_[b][i] = Vec3{};
          torque_buffers_[b][i] = Vec3{};
        }
        p.force[i] = f;
        p.torque[i] = tq;
        if (kick_h > 0.0) {  // (E24) second half kick; frozen rows have zero inverse mass
          p.velocity[i] += f * (kick_h * p.inv_mass[i]);
          p.omega[i] += tq * (kick_h * p.inv_inertia[i]);
        }
      }
      if (drift_next) drift_rows(i0, i1, thread_drift_[t]);
    }
  }
  if (drift_next) {
    collect_drift();
    drifted_ = true;
  }
  stats_ = StepStats{};
  for (auto& w : walls_) w.contact_force = {};
  for (const auto& acc : thread_totals_) {  // thread order: deterministic
    contact_evaluations_ += acc.contacts + acc.wall_contacts;
    stats_.contacts += acc.contacts;
    stats_.wall_contacts += acc.wall_contacts;
    stats_.max_overlap_ratio = std::max(stats_.max_overlap_ratio, acc.max_overlap_ratio);
    for (int w = 0; w < wall_count(); ++w) walls_[w].contact_force += acc.wall_force[w];
  }
}

}  // namespace repose
