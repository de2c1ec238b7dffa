// Cell-order sorting of particles (see spatial_sort.hpp).
#include "dem/spatial_sort.hpp"

#include <algorithm>
#include <cmath>

namespace repose {

std::vector<int> spatial_order(const Particles& p, double cell_width) {
  const int n = p.size();
  std::vector<int> order(n);
  if (n == 0) return order;
  Vec3 lo = p.position[0], hi = p.position[0];
  for (const Vec3& x : p.position) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  const Vec3 ext = hi - lo;
  // Cap the grid near n cells, as the neighbour grid does, for sparse clouds.
  auto cells_for = [&](double c) {
    return (std::floor(ext.x / c) + 1) * (std::floor(ext.y / c) + 1) * (std::floor(ext.z / c) + 1);
  };
  double c = cell_width;
  while (cells_for(c) > 4.0 * n + 64) c *= 1.5;
  const double low[3] = {lo.x, lo.y, lo.z}, extent[3] = {ext.x, ext.y, ext.z};
  long cells[3];
  for (int a = 0; a < 3; ++a) cells[a] = static_cast<long>(extent[a] / c) + 1;
  // axis[0] is the fastest key, axis[2] the slowest.
  int axis[3] = {0, 1, 2};
  std::stable_sort(axis, axis + 3, [&](int a, int b) { return cells[a] < cells[b]; });
  std::vector<long> key(n);
  for (int i = 0; i < n; ++i) {
    const double x[3] = {p.position[i].x, p.position[i].y, p.position[i].z};
    long k = 0;
    for (int r = 2; r >= 0; --r) {
      const int a = axis[r];
      k = k * cells[a] + std::min(cells[a] - 1, static_cast<long>((x[a] - low[a]) / c));
    }
    key[i] = k;
  }
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  return order;
}

namespace {
template <class T>
void permute_array(std::vector<T>& a, const std::vector<int>& order) {
  std::vector<T> out(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
  a = std::move(out);
}
}  // namespace

void permute_particles(Particles& p, const std::vector<int>& order) {
  permute_array(p.position, order);
  permute_array(p.velocity, order);
  permute_array(p.omega, order);
  permute_array(p.force, order);
  permute_array(p.torque, order);
  permute_array(p.radius, order);
  permute_array(p.mass, order);
  permute_array(p.inv_mass, order);
  permute_array(p.inv_inertia, order);
  permute_array(p.inv_roll_inertia, order);
  permute_array(p.material, order);
  permute_array(p.frozen, order);
  permute_array(p.id, order);
}

std::vector<int> inverse_order(const std::vector<int>& order) {
  std::vector<int> inv(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) inv[order[k]] = static_cast<int>(k);
  return inv;
}

}  // namespace repose
