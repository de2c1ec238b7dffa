// Particle-wall candidate lists: every moving particle whose surface is within one skin of
// a wall (of a triangle's box, for meshes), rebuilt with the neighbour list or when the wall
// has moved half a skin, with contact history carried over.
#include <algorithm>
#include <cmath>

#include "dem/thread_id.hpp"
#include "dem/world.hpp"

namespace repose {

void World::rebuild_wall_candidates(int w) {
  const Particles& p = particles_;
  const Wall& wall = walls_[w];
  const int n = p.size();
  const double skin = neighbours_.skin();
  const Vec3 disp = wall.displacement;
  const TriangleMesh* mesh = nullptr;
  if (auto* m = std::get_if<std::shared_ptr<const TriangleMesh>>(&wall.geometry)) mesh = m->get();

  // Blocks of particles per thread, concatenated in order: independent of thread count.
  const int nt = threads_;
  std::vector<std::vector<int>> blk_particle(nt), blk_count(nt), blk_feature(nt);
#pragma omp parallel num_threads(nt)
  {
    const int t = thread_id();
    const int b0 = static_cast<int>(static_cast<long>(n) * t / nt);
    const int b1 = static_cast<int>(static_cast<long>(n) * (t + 1) / nt);
    for (int i = b0; i < b1; ++i) {
      if (p.frozen[i]) continue;
      const Vec3 x = p.position[i] - disp;
      const double reach = p.radius[i] + skin;
      if (const auto* plane = std::get_if<PlaneGeometry>(&wall.geometry)) {
        if (plane->signed_distance(x) >= reach) continue;
        blk_particle[t].push_back(i);
        blk_count[t].push_back(1);
        blk_feature[t].push_back(-1);
      } else if (const auto* shell = std::get_if<ShellGeometry>(&wall.geometry)) {
        if (shell->closest(x).distance >= reach) continue;
        blk_particle[t].push_back(i);
        blk_count[t].push_back(1);
        blk_feature[t].push_back(-1);
      } else {
        const Vec3 lo = mesh->bbox_min(), hi = mesh->bbox_max();
        const double dx = std::max({lo.x - x.x, 0.0, x.x - hi.x});
        const double dy = std::max({lo.y - x.y, 0.0, x.y - hi.y});
        const double dz = std::max({lo.z - x.z, 0.0, x.z - hi.z});
        if (dx * dx + dy * dy + dz * dz >= reach * reach) continue;
        int count = 0;
        for (int tri = 0; tri < mesh->triangle_count(); ++tri)
          if (mesh->box_distance2(tri, x) < reach * reach) {
            blk_feature[t].push_back(tri);
            ++count;
          }
        if (count == 0) continue;
        blk_particle[t].push_back(i);
        blk_count[t].push_back(count);
      }
    }
  }

  WallCandidates old = std::move(wall_lists_[w]);
  WallCandidates& wl = wall_lists_[w];
  wl = WallCandidates{};
  for (int t = 0; t < nt; ++t) {
    wl.particle.insert(wl.particle.end(), blk_particle[t].begin(), blk_particle[t].end());
    wl.feature.insert(wl.feature.end(), blk_feature[t].begin(), blk_feature[t].end());
    for (int c : blk_count[t]) wl.offset.push_back(wl.offset.back() + c);
  }
  wl.history.assign(wl.feature.size(), ContactHistory{});
  // Carry history: particles ascend in both lists, features ascend within a particle.
  std::size_t ko = 0;
  for (std::size_t k = 0; k < wl.particle.size(); ++k) {
    while (ko < old.particle.size() && old.particle[ko] < wl.particle[k]) ++ko;
    if (ko == old.particle.size()) break;
    if (old.particle[ko] != wl.particle[k]) continue;
    int fo = old.offset[ko];
    for (int f = wl.offset[k]; f < wl.offset[k + 1]; ++f) {
      while (fo < old.offset[ko + 1] && old.feature[fo] < wl.feature[f]) ++fo;
      if (fo < old.offset[ko + 1] && old.feature[fo] == wl.feature[f])
        wl.history[f] = old.history[fo];
    }
  }
  wl.displacement_at_build = wall.displacement;
  wl.built = true;
}

void World::renumber_wall_candidates(int w, const std::vector<int>& new_index) {
  WallCandidates& wl = wall_lists_[w];
  const int m = static_cast<int>(wl.particle.size());
  std::vector<int> by_new(m);
  for (int k = 0; k < m; ++k) by_new[k] = k;
  std::sort(by_new.begin(), by_new.end(),
            [&](int a, int b) { return new_index[wl.particle[a]] < new_index[wl.particle[b]]; });
  WallCandidates out;
  out.displacement_at_build = wl.displacement_at_build;
  out.built = wl.built;
  for (int k : by_new) {
    out.particle.push_back(new_index[wl.particle[k]]);
    for (int f = wl.offset[k]; f < wl.offset[k + 1]; ++f) {
      out.feature.push_back(wl.feature[f]);
      out.history.push_back(wl.history[f]);
    }
    out.offset.push_back(static_cast<int>(out.feature.size()));
  }
  wl = std::move(out);
}

}  // namespace repose
