// Force computation: particle-particle contacts over the half neighbour list into
// per-thread buffers (summed in thread order, so results are identical for a given thread
// count), then particle-wall contacts, then gravity.
#include <algorithm>
#include <cmath>

#include "dem/walls/mesh_contacts.hpp"
#include "dem/world.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace repose {
namespace {

int thread_id() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

}  // namespace

// Runs inside the parallel region of compute_forces, on every thread: thread t takes the
// rows pair_row_split_[t] .. [t+1] and writes into its own force and torque buffers.
template <class Rolling>
void World::compute_pair_forces(int t, ThreadTotals& acc) {
  const Particles& p = particles_;
  const int n = p.size();
  const ContactOptions opt = settings_.contact;
  const double dt = dt_;
  // Local restrict pointers: the force stores below cannot alias the inputs, which lets the
  // compiler keep the particle arrays' addresses in registers.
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
  std::fill(F, F + n, Vec3{});
  std::fill(T, T + n, Vec3{});
  long contacts = 0;
  double max_ratio = 0.0;
  // Rows split so that each thread gets the same number of listed pairs (a settled pile
  // has its contacts at the bottom, where the low indices often are).
  const int row_lo = pair_row_split_[t], row_hi = pair_row_split_[t + 1];
  for (int i = row_lo; i < row_hi; ++i) {
    const Vec3 xi = x[i], vi = v[i], wi = w[i];
    const double Ri = radius[i];
    const PairParams* pair_row = pair + material[i] * nmat;
    Vec3 Fi, Ti;  // accumulated here, stored once per row
    for (int k = offset[i]; k < offset[i + 1]; ++k) {
      const int j = partner[k];
      const Vec3 d = x[j] - xi;
      const double Rj = radius[j];
      const double rsum = Ri + Rj;
      const double dist2 = norm2(d);
      if (dist2 >= rsum * rsum) {
        if (touching[k]) {  // the contact has just opened: it forgets its history
          history[k] = ContactHistory{};
          touching[k] = 0;
        }
        continue;
      }
      touching[k] = 1;
      const double dist = std::sqrt(dist2);
      // One division gives the four quotients of the contact: 1/dist, R* (E3), m* (E4) and
      // the rolling inertia, from 1/(dist rsum sm si) (divisions dominate the scalar cost).
      const double sm = inv_mass[i] + inv_mass[j], si = inv_roll[i] + inv_roll[j];
      const double rs_sm = rsum * sm, rs_si = rsum * si;
      ContactFrame c;
      if (dist > 0.0) {
        const double q = 1.0 / (dist * rs_sm * si);
        c.n = d * (rs_sm * si * q);
        const double dq = dist * q;
        c.R_eff = Ri * Rj * sm * si * dq;
        c.m_eff = rs_si * dq;
        c.I_roll = rs_sm * dq;
      } else {  // coincident centres: any normal; the quotients the slow way
        c.n = Vec3{0.0, 0.0, 1.0};
        c.R_eff = Ri * Rj / rsum;
        c.m_eff = 1.0 / sm;
        c.I_roll = 1.0 / si;
      }
      c.overlap = rsum - dist;
      const double arm_i = Ri - 0.5 * c.overlap, arm_j = Rj - 0.5 * c.overlap;
      const Vec3 wj = w[j];
      // (E0) with r_i = arm_i n, r_j = -arm_j n.
      c.v_rel = vi - v[j] + cross(wi * arm_i + wj * arm_j, c.n);
      c.omega_rel = wi - wj;
      const ContactResult r = ContactLaw<Rolling>::evaluate(c, arm_i, arm_j, pair_row[material[j]],
                                                            opt, dt, history[k]);
      Fi += r.force_i;
      F[j] -= r.force_i;
      Ti += r.torque_i;
      T[j] += r.torque_j;
      ++contacts;
      // The largest overlap ratio, divided only when it grows (rare after the first steps).
      const double Rmin = std::min(Ri, Rj);
      if (c.overlap > max_ratio * Rmin) max_ratio = c.overlap / Rmin;
    }
    F[i] += Fi;
    T[i] += Ti;
  }
  acc.contacts += contacts;
  acc.max_overlap_ratio = std::max(acc.max_overlap_ratio, max_ratio);
}

// Runs inside the parallel region of compute_forces, on every thread: thread t takes its
// static share of the wall's candidates and adds into its own buffers (no barrier needed
// between walls, and the sum of the buffers stays in thread order).
template <class Rolling>
void World::compute_wall_forces(int w, int t, ThreadTotals& acc) {
  const Particles& p = particles_;
  Vec3* __restrict F = force_buffers_[t].data();
  Vec3* __restrict T = torque_buffers_[t].data();
  Wall& wall = walls_[w];
  WallCandidates& wl = wall_lists_[w];
  const ContactOptions& opt = settings_.contact;
  const int ncand = static_cast<int>(wl.particle.size());
  const Vec3 disp = wall.displacement, vw = wall.velocity;
  const TriangleMesh* mesh = nullptr;
  if (auto* m = std::get_if<std::shared_ptr<const TriangleMesh>>(&wall.geometry)) mesh = m->get();

  double max_ratio = 0.0;
  Vec3 wall_force;
  long contacts = 0;
  std::vector<MeshHit> hits;
  // One contact of particle i with the wall: unit normal n towards the wall, overlap.
  auto apply = [&](int i, const Vec3& n, double overlap, ContactHistory& hist) {
    const int mi = p.material[i];
    ContactFrame c;
    c.n = n;
    c.overlap = overlap;
    c.R_eff = p.radius[i];
    c.m_eff = p.mass[i];
    c.I_roll = 1.0 / p.inv_roll_inertia[i];
    const double arm = p.radius[i] - overlap;  // contact point on the wall surface
    c.v_rel = p.velocity[i] + cross(p.omega[i], n * arm) - vw;
    c.omega_rel = p.omega[i];
    const ContactResult r =
        ContactLaw<Rolling>::evaluate(c, arm, 0.0, params(mi, wall.material), opt, dt_, hist);
    F[i] += r.force_i;
    T[i] += r.torque_i;
    wall_force -= r.force_i;
    ++contacts;
    max_ratio = std::max(max_ratio, overlap / p.radius[i]);
  };
  const int k_lo = static_cast<int>(static_cast<long>(ncand) * t / threads_);
  const int k_hi = static_cast<int>(static_cast<long>(ncand) * (t + 1) / threads_);
  for (int k = k_lo; k < k_hi; ++k) {
    const int i = wl.particle[k];
    const double R = p.radius[i];
    const Vec3 x = p.position[i] - disp;  // in the wall's own frame
    const int f0 = wl.offset[k], f1 = wl.offset[k + 1];
    if (const auto* plane = std::get_if<PlaneGeometry>(&wall.geometry)) {
      const double d = plane->signed_distance(x);
      if (d < R)
        apply(i, -plane->normal, R - d, wl.history[f0]);
      else
        wl.history[f0] = ContactHistory{};
    } else if (const auto* shell = std::get_if<ShellGeometry>(&wall.geometry)) {
      const ShellGeometry::Closest cp = shell->closest(x);
      if (cp.distance < R)
        apply(i, cp.normal, R - cp.distance, wl.history[f0]);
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
          if (dot(p.velocity[i] - vw, n) < 0.0) n = -n;
        }
        apply(i, n, R - h.distance, wl.history[f]);
      }
    }
  }
  acc.wall_force[w] += wall_force;
  acc.wall_contacts += contacts;
  acc.max_overlap_ratio = std::max(acc.max_overlap_ratio, max_ratio);
}

// One parallel region per step for all contact work: pair and wall contacts into per-thread
// buffers, one barrier, then the ordered sum of the buffers plus gravity, fused with the
// closing half kick of the step when kick_h > 0 (two synchronisations per force pass).
template <class Rolling>
void World::compute_forces_with(double kick_h) {
  Particles& p = particles_;
  const int n = p.size();
  const Vec3 g = settings_.gravity;
  for (auto& acc : thread_totals_) acc.reset(wall_count());
#pragma omp parallel num_threads(threads_)
  {
    const int t = thread_id();
    ThreadTotals& acc = thread_totals_[t];
    compute_pair_forces<Rolling>(t, acc);
    for (int w = 0; w < wall_count(); ++w) compute_wall_forces<Rolling>(w, t, acc);
#pragma omp barrier
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      Vec3 f = p.frozen[i] ? Vec3{} : g * p.mass[i];
      Vec3 tq;
      for (int b = 0; b < threads_; ++b) {
        f += force_buffers_[b][i];
        tq += torque_buffers_[b][i];
      }
      p.force[i] = f;
      p.torque[i] = tq;
      if (kick_h > 0.0) {  // (E24) second half kick; frozen rows have zero inverse mass
        p.velocity[i] += f * (kick_h * p.inv_mass[i]);
        p.omega[i] += tq * (kick_h * p.inv_inertia[i]);
      }
    }
  }
  stats_ = StepStats{};
  for (auto& w : walls_) w.contact_force = {};
  for (const auto& acc : thread_totals_) {  // thread order: deterministic
    stats_.contacts += acc.contacts;
    stats_.wall_contacts += acc.wall_contacts;
    stats_.max_overlap_ratio = std::max(stats_.max_overlap_ratio, acc.max_overlap_ratio);
    for (int w = 0; w < wall_count(); ++w) walls_[w].contact_force += acc.wall_force[w];
  }
}

void World::compute_forces(double kick_h) {
  if (static_cast<int>(thread_totals_.size()) != threads_) thread_totals_.resize(threads_);
  dispatch_rolling(settings_.contact.rolling,
                   [&]<class Rolling>() { compute_forces_with<Rolling>(kick_h); });
}

}  // namespace repose
