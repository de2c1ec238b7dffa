// Hashed cell-grid construction of the Verlet neighbour list, with history carried across
// builds. Cells are one interaction range wide and only occupied cells exist: they are hashed
// into a table of 2-4 slots per particle, so the grid's cost and memory follow the particle
// count, not the volume the particles span (a grain thrown far away changes nothing).
#include "dem/neighbours.hpp"

#include <algorithm>
#include <cmath>

#include "dem/thread_id.hpp"

namespace repose {

namespace {
// Cell coordinates are clamped to 21 bits per axis so that three fit one 64-bit key. The
// clamp keeps cells within one range one cell apart, so beyond 2^21 cells (about 30 km of
// pellets) far cells merge and only test more candidates.
constexpr std::uint64_t kMaxCoord = (std::uint64_t{1} << 21) - 1;

std::uint64_t cell_key(std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  return x | (y << 21) | (z << 42);
}

// Cells four along x form a brick whose cells take four neighbouring slots, so that the
// three cells a particle scans along x mostly lie in one run of slots, and so of items.
// Bricks are spread over the table by Fibonacci hashing (the product's top bits).
constexpr int kBrickBits = 2;
int slot_of(std::uint64_t key, int brick_shift) {
  const std::uint64_t x = key & kMaxCoord;
  const std::uint64_t brick = (key & ~kMaxCoord) | (x >> kBrickBits);
  return static_cast<int>(((brick * 0x9E3779B97F4A7C15ull) >> brick_shift) << kBrickBits |
                          (x & ((1u << kBrickBits) - 1)));
}
}  // namespace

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

  // Cells one interaction range wide (the largest Ri + Rj + skin), from the lowest corner of
  // the particles. The tiny widening keeps a pair within range in neighbouring cells whatever
  // the rounding of the cell coordinates.
  Vec3 lo = p.position[0];
  double rmax = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    rmax = std::max(rmax, p.radius[i]);
  }
  const double inv_cell = 1.0 / ((2.0 * rmax + skin_) * (1.0 + 1e-9));
  auto coord = [&](double v, double l) {
    const double c = std::floor((v - l) * inv_cell);  // >= 0; NaN fails the test
    return c < static_cast<double>(kMaxCoord) ? static_cast<std::uint64_t>(c) : kMaxCoord;
  };
  // A power-of-two table of at least two slots per particle.
  int bits = kBrickBits + 1;
  while ((1L << bits) < 2L * n) ++bits;
  const int slots = 1 << bits, shift = 64 - (bits - kBrickBits);

  // Counting sort of the particles into slots; each item keeps its cell's key, so that a
  // slot shared by two cells (a hash collision) yields each particle for its own cell only.
  particle_cell_.resize(n);
  cell_key_.resize(n);
  cell_start_.assign(slots + 1, 0);
  for (int i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    const std::uint64_t key = cell_key(coord(x.x, lo.x), coord(x.y, lo.y), coord(x.z, lo.z));
    cell_key_[i] = key;
    const int s = slot_of(key, shift);
    particle_cell_[i] = s;
    ++cell_start_[s + 1];
  }
  for (int s = 0; s < slots; ++s) cell_start_[s + 1] += cell_start_[s];
  cell_items_.resize(n);
  item_key_.resize(n);
  {
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) {
      const int k = fill[particle_cell_[i]]++;
      cell_items_[k] = i;
      item_key_[k] = cell_key_[i];
    }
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
      const std::uint64_t ki = cell_key_[i];
      const std::uint64_t cx = ki & kMaxCoord, cy = (ki >> 21) & kMaxCoord, cz = ki >> 42;
      const std::size_t row_start = out.size();
      const std::uint64_t x_lo = cx == 0 ? 0 : cx - 1, x_hi = std::min(cx + 1, kMaxCoord);
      // The items of slots [s, s + cells) whose key is one of this row's cells (the others
      // are cells of other bricks in the same slots).
      std::uint64_t row_key = 0;
      auto scan = [&](int s, int cells) {
        for (int k = cell_start_[s]; k < cell_start_[s + cells]; ++k) {
          if (item_key_[k] - row_key > x_hi - x_lo) continue;
          const int j = cell_items_[k];
          if (j <= i) continue;
          if (p.frozen[i] && p.frozen[j]) continue;  // glued base: never interacts
          const double range = p.radius[i] + p.radius[j] + skin_;
          if (norm2(p.position[j] - xi) < range * range) out.push_back(j);
        }
      };
      const std::uint64_t brick_end = x_lo | ((1u << kBrickBits) - 1);
      for (std::uint64_t z = cz == 0 ? 0 : cz - 1; z <= std::min(cz + 1, kMaxCoord); ++z)
        for (std::uint64_t y = cy == 0 ? 0 : cy - 1; y <= std::min(cy + 1, kMaxCoord); ++y) {
          row_key = cell_key(x_lo, y, z);
          if (x_hi <= brick_end) {
            scan(slot_of(row_key, shift), static_cast<int>(x_hi - x_lo + 1));
          } else {  // the row's cells straddle two bricks
            scan(slot_of(row_key, shift), static_cast<int>(brick_end - x_lo + 1));
            scan(slot_of(cell_key(brick_end + 1, y, z), shift), static_cast<int>(x_hi - brick_end));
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
         bytes(cell_start_) + bytes(cell_items_) + bytes(particle_cell_) + bytes(cell_key_) +
         bytes(item_key_);
}

}  // namespace repose
