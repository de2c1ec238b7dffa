// Contact selection on a triangle mesh: the tangent-plane rule that picks which of a
// sphere's hits count. The contract is in mesh_contacts.hpp.
#include "dem/walls/mesh_contacts.hpp"

#include <array>
#include <compare>
#include <cstddef>

namespace repose {
namespace {

// A hit counts only if its closest point is in front of the tangent plane of every nearer
// kept hit by more than this fraction of the radius. A concave crease of angle theta puts the
// second face's point d (1 - cos theta) ~ d theta^2 / 2 in front, so creases below about
// 4.5 mrad (0.26 degrees) count as flat: harmless, since the nearest face then carries the
// whole overlap. It is large enough to absorb the float32 rounding of the vertices of a
// tilted flat STL surface (half a float32 ulp, up to 6e-8 |x|: 3e-8 m at 0.5 m from the
// origin, against 5e-8 m for R = 5 mm), which would otherwise let a neighbour's shared
// edge count as a second, nearly equal push.
constexpr double kTangentPlaneTolerance = 1e-5;

// A closest point nearer the centre than this fraction of the radius is rounding away from
// the centre itself: its direction means nothing, and the facet normal is used instead.
constexpr double kOnSurfaceFraction = 1e-9;

}  // namespace

void resolve_mesh_contacts(const TriangleMesh& mesh, std::vector<MeshHit>& hits, const Vec3& centre,
                           double radius) {
  const double front_tolerance = kTangentPlaneTolerance * radius;
  for (MeshHit& hit : hits) hit.active = false;

  // Hits are visited in the order of OrderKey without sorting (the caller's order must be
  // kept and a scratch index would allocate): each round picks the smallest key above the
  // previous one. The key is unique because it ends with the position, and the rounds are
  // O(contacts x candidates), a few dozen operations in practice.
  struct OrderKey {
    double distance;
    int feature_rank;  // face 0, edge 1, vertex 2
    int triangle;
    std::size_t index;
    auto operator<=>(const OrderKey&) const = default;
  };
  const auto key_of = [&](std::size_t k) {
    const MeshHit& hit = hits[k];
    return OrderKey{hit.distance, static_cast<int>(hit.closest.feature), hit.triangle, k};
  };
  const auto same_feature = [](const MeshHit& u, const MeshHit& v) {
    return u.closest.feature == v.closest.feature && u.closest.a == v.closest.a &&
           u.closest.b == v.closest.b;
  };
  // Unit normal of the tangent plane of a kept hit, towards the sphere centre.
  const auto plane_normal = [&](const MeshHit& hit) {
    const Vec3 outward = centre - hit.closest.point;
    const double length = norm(outward);
    if (length > kOnSurfaceFraction * radius) return outward * (1.0 / length);
    // Centre on the surface, where the direction is rounding noise: the facet normal, which
    // points to the particle side.
    const std::array<int, 3>& ids = mesh.triangle(hit.triangle);
    const Vec3 n =
        cross(mesh.vertex(ids[1]) - mesh.vertex(ids[0]), mesh.vertex(ids[2]) - mesh.vertex(ids[0]));
    return n * (1.0 / norm(n));
  };

  bool first_round = true;
  OrderKey previous{};
  for (;;) {
    std::size_t next = hits.size();
    OrderKey next_key{};
    for (std::size_t k = 0; k < hits.size(); ++k) {
      if (!(hits[k].distance < radius)) continue;  // also skips a NaN distance
      const OrderKey key = key_of(k);
      if (!first_round && !(previous < key)) continue;
      if (next == hits.size() || key < next_key) {
        next = k;
        next_key = key;
      }
    }
    if (next == hits.size()) break;
    first_round = false;
    previous = next_key;

    MeshHit& candidate = hits[next];
    bool keep = true;
    for (std::size_t j = 0; j < hits.size() && keep; ++j) {
      const MeshHit& kept = hits[j];
      if (!kept.active) continue;
      keep = !same_feature(kept, candidate) && dot(candidate.closest.point - kept.closest.point,
                                                   plane_normal(kept)) > front_tolerance;
    }
    candidate.active = keep;
  }
}

}  // namespace repose
