// Cell-grid construction of the Verlet neighbour list, with history carried across builds.
#include "dem/neighbours.hpp"

#include <algorithm>
#include <cmath>

#include "dem/thread_id.hpp"

namespace repose {

double NeighbourList::max_displacement2(const Particles& p) const {
  const int n = p.size();
  if (static_cast<int>(reference_.size()) != n) return INFINITY;
  double m = 0.0;
  for (int i = 0; i < n; ++i) m = std::max(m, norm2(p.position[i] - reference_[i]));
  return m;
}

bool NeighbourList::needs_rebuild(const Particles& p) const {
  return exceeds_half_skin(max_displacement2(p));
}

void NeighbourList::build(const Particles& p, int threads) {
  const int n = p.size();
  ++builds_;
  reference_ = p.position;
  if (n == 0) {
    offset_.assign(1, 0);
    partner_.clear();
    history_.clear();
    touching_.clear();
    return;
  }

  // Grid over the particles' bounding box; cells at least one interaction range wide.
  Vec3 lo = p.position[0], hi = p.position[0];
  double rmax = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
    rmax = std::max(rmax, p.radius[i]);
  }
  double cell = 2.0 * rmax + skin_;
  // A sparse cloud (particles far apart) must not allocate a huge grid: cap cells at ~4n.
  const Vec3 ext = hi - lo;
  auto cells_for = [&](double c) {
    return (std::floor(ext.x / c) + 1) * (std::floor(ext.y / c) + 1) * (std::floor(ext.z / c) + 1);
  };
  while (cells_for(cell) > 4.0 * n + 64) cell *= 1.5;
  const int nx = static_cast<int>(ext.x / cell) + 1;
  const int ny = static_cast<int>(ext.y / cell) + 1;
  const int nz = static_cast<int>(ext.z / cell) + 1;
  const double inv_cell = 1.0 / cell;
  const long ncell = static_cast<long>(nx) * ny * nz;

  // Counting sort of particles into cells.
  particle_cell_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  auto coord = [&](double v, double l, int m) {
    return std::min(m - 1, static_cast<int>((v - l) * inv_cell));
  };
  for (int i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    const long c = (static_cast<long>(coord(x.z, lo.z, nz)) * ny + coord(x.y, lo.y, ny)) * nx +
                   coord(x.x, lo.x, nx);
    particle_cell_[i] = static_cast<int>(c);
    ++cell_start_[c + 1];
  }
  for (long c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) cell_items_[fill[particle_cell_[i]]++] = i;
  }

  // Each thread lists the rows of a contiguous block of particles; blocks are then
  // concatenated in order, so the list does not depend on the thread count.
  std::vector<int> old_offset = std::move(offset_);
  std::vector<int> old_partner = std::move(partner_);
  std::vector<ContactHistory> old_history = std::move(history_);
  std::vector<std::uint8_t> old_touching = std::move(touching_);
  // Particles appended since the last build have no old rows; the others keep their index.
  const int old_rows = std::min(n, static_cast<int>(old_offset.size()) - 1);

  int nthreads = 1;
#ifdef _OPENMP
  nthreads = std::max(1, threads);
#else
  (void)threads;
#endif
  std::vector<std::vector<int>> block_partner(nthreads);
  std::vector<std::vector<int>> block_count(nthreads);
  std::vector<int> block_begin(nthreads + 1);
  for (int t = 0; t <= nthreads; ++t) block_begin[t] = static_cast<int>((long)n * t / nthreads);

#pragma omp parallel num_threads(nthreads)
  {
    const int t = thread_id();
    std::vector<int>& out = block_partner[t];
    std::vector<int>& counts = block_count[t];
    out.clear();
    counts.assign(block_begin[t + 1] - block_begin[t], 0);
    for (int i = block_begin[t]; i < block_begin[t + 1]; ++i) {
      const Vec3& xi = p.position[i];
      const int ci = particle_cell_[i];
      const int cx = ci % nx, cy = (ci / nx) % ny, cz = ci / (nx * ny);
      const std::size_t row_start = out.size();
      for (int dz = -1; dz <= 1; ++dz) {
        const int z = cz + dz;
        if (z < 0 || z >= nz) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          const int y = cy + dy;
          if (y < 0 || y >= ny) continue;
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = cx + dx;
            if (x < 0 || x >= nx) continue;
            const long c = (static_cast<long>(z) * ny + y) * nx + x;
            for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
              const int j = cell_items_[k];
              if (j <= i) continue;
              if (p.frozen[i] && p.frozen[j]) continue;  // glued base: never interacts
              const double range = p.radius[i] + p.radius[j] + skin_;
              if (norm2(p.position[j] - xi) < range * range) out.push_back(j);
            }
          }
        }
      }
      std::sort(out.begin() + row_start, out.end());
      counts[i - block_begin[t]] = static_cast<int>(out.size() - row_start);
    }
  }

  offset_.assign(n + 1, 0);
  for (int t = 0; t < nthreads; ++t)
    for (int i = block_begin[t]; i < block_begin[t + 1]; ++i)
      offset_[i + 1] = offset_[i] + block_count[t][i - block_begin[t]];
  partner_.resize(offset_[n]);
  for (int t = 0; t < nthreads; ++t)
    std::copy(block_partner[t].begin(), block_partner[t].end(),
              partner_.begin() + offset_[block_begin[t]]);

  // Carry history: rows of the old and new lists are both sorted, so merge them.
  history_.assign(partner_.size(), ContactHistory{});
  touching_.assign(partner_.size(), 0);
  if (old_rows > 0) {
#pragma omp parallel for schedule(static) num_threads(nthreads)
    for (int i = 0; i < old_rows; ++i) {
      int k_old = old_offset[i];
      const int end_old = old_offset[i + 1];
      for (int k = offset_[i]; k < offset_[i + 1] && k_old < end_old; ++k) {
        while (k_old < end_old && old_partner[k_old] < partner_[k]) ++k_old;
        if (k_old < end_old && old_partner[k_old] == partner_[k]) {
          history_[k] = old_history[k_old];
          touching_[k] = old_touching[k_old];
        }
      }
    }
  }
}

void NeighbourList::renumber(const std::vector<int>& new_index) {
  const int n = static_cast<int>(new_index.size());
  const int rows = static_cast<int>(offset_.size()) - 1;
  struct Entry {
    int a, b;
    ContactHistory h;
    std::uint8_t touching;
  };
  std::vector<Entry> e;
  e.reserve(partner_.size());
  for (int i = 0; i < rows; ++i)
    for (int k = offset_[i]; k < offset_[i + 1]; ++k) {
      const int a = new_index[i], b = new_index[partner_[k]];
      // A pair's history belongs to i -> j; the list keeps i < j, so a swap flips its sign.
      const bool swap = b < a;
      ContactHistory h = history_[k];
      if (swap) h = ContactHistory{h.tangential * -1.0, h.rolling * -1.0};
      e.push_back({swap ? b : a, swap ? a : b, h, touching_[k]});
    }
  std::sort(e.begin(), e.end(),
            [](const Entry& x, const Entry& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  offset_.assign(n + 1, 0);
  for (const Entry& x : e) ++offset_[x.a + 1];
  for (int i = 0; i < n; ++i) offset_[i + 1] += offset_[i];
  partner_.resize(e.size());
  history_.resize(e.size());
  touching_.resize(e.size());
  for (std::size_t k = 0; k < e.size(); ++k) {
    partner_[k] = e[k].b;
    history_[k] = e[k].h;
    touching_[k] = e[k].touching;
  }
  if (static_cast<int>(reference_.size()) == n) {
    std::vector<Vec3> ref(n);
    for (int i = 0; i < n; ++i) ref[new_index[i]] = reference_[i];
    reference_ = std::move(ref);
  }
}

std::size_t NeighbourList::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(offset_) + bytes(partner_) + bytes(history_) + bytes(touching_) + bytes(reference_) +
         bytes(cell_start_) + bytes(cell_items_) + bytes(particle_cell_);
}

}  // namespace repose
