// Triangle-mesh geometry: vertex welding with a hash grid, building a mesh from triangles or
// an STL file, closest point on a triangle with the feature it lies on, and the triangle
// bounding-box distance. The contract is in triangle_mesh.hpp.
#include "dem/walls/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "dem/errors.hpp"
#include "dem/walls/stl_reader.hpp"

namespace repose {
namespace {

// A triangle whose area is this small relative to its longest edge squared has a height of
// less than 1e-12 of its length: rounding noise, not geometry. Dropping it keeps the
// barycentric denominators in closest_point well away from zero.
constexpr double kCollinearTolerance = 1e-12;

// Barycentric weights below this are treated as zero, so a point on (or within rounding of)
// an edge or vertex is reported as that edge or vertex by every triangle sharing it. Without
// it, a sphere exactly above a shared edge could be a "face" hit of both triangles and be
// pushed twice. 1e-9 is far above rounding error and far below any physical length scale.
constexpr double kFeatureSnap = 1e-9;

// STL stores float32 coordinates, so vertices meant to coincide but written from separate
// computations can differ at the 1e-7 relative level; weld at that fraction of the model size.
constexpr double kStlRelativeWeld = 1e-7;

// Merges vertices closer than a tolerance. Points are bucketed in cubic cells of side
// `tolerance`, so any point within tolerance of a vertex lies in that vertex's cell or one of
// its 26 neighbours: each lookup is O(1) instead of a scan of all vertices.
class VertexWelder {
 public:
  VertexWelder(double tolerance, std::size_t expected_vertices)
      // A zero tolerance still welds bit-identical points; any positive cell size works then.
      : tolerance2_(tolerance * tolerance), cell_size_(tolerance > 0 ? tolerance : 1.0) {
    positions_.reserve(expected_vertices);
    next_in_cell_.reserve(expected_vertices);
    first_in_cell_.reserve(expected_vertices);
  }

  int id_of(const Vec3& p) {
    const Cell home = cell_of(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto found = first_in_cell_.find({home.x + dx, home.y + dy, home.z + dz});
          if (found == first_in_cell_.end()) continue;
          for (int v = found->second; v >= 0; v = next_in_cell_[v]) {
            if (norm2(positions_[v] - p) <= tolerance2_) return v;
          }
        }
      }
    }
    const int id = static_cast<int>(positions_.size());
    positions_.push_back(p);
    auto [slot, inserted] = first_in_cell_.try_emplace(home, id);
    next_in_cell_.push_back(inserted ? -1 : slot->second);
    slot->second = id;
    return id;
  }

  const Vec3& position(int id) const { return positions_[id]; }
  int count() const { return static_cast<int>(positions_.size()); }

 private:
  struct Cell {
    std::int64_t x, y, z;
    bool operator==(const Cell&) const = default;
  };
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      // Large odd multipliers spread neighbouring cells over the table.
      const auto h = std::uint64_t(c.x) * 0x9E3779B97F4A7C15ULL ^
                     std::uint64_t(c.y) * 0xC2B2AE3D27D4EB4FULL ^
                     std::uint64_t(c.z) * 0x165667B19E3779F9ULL;
      return std::size_t(h ^ (h >> 29));
    }
  };

  std::int64_t quantize(double coordinate) const {
    // Clamped so a huge coordinate cannot overflow the integer; clamped points share a cell,
    // which only costs speed, since welding still compares true distances.
    constexpr double kLimit = 4.0e18;
    return static_cast<std::int64_t>(
        std::clamp(std::floor(coordinate / cell_size_), -kLimit, kLimit));
  }
  Cell cell_of(const Vec3& p) const { return {quantize(p.x), quantize(p.y), quantize(p.z)}; }

  double tolerance2_;
  double cell_size_;
  std::vector<Vec3> positions_;
  std::vector<int> next_in_cell_;  // singly linked list of the vertices in each cell
  std::unordered_map<Cell, int, CellHash> first_in_cell_;
};

bool is_degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double longest2 = std::max({norm2(b - a), norm2(c - a), norm2(c - b)});
  return norm(cross(b - a, c - a)) <= kCollinearTolerance * longest2;
}

double gap_to_interval(double x, double lo, double hi) {
  return x < lo ? lo - x : (x > hi ? x - hi : 0.0);
}

}  // namespace

TriangleMesh TriangleMesh::from_stl(const std::string& path, double scale) {
  const auto triangles = read_stl_triangles(path, scale);  // never empty

  Vec3 lo = triangles[0][0], hi = triangles[0][0];
  for (const auto& triangle : triangles) {
    for (const Vec3& v : triangle) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
  }
  TriangleMesh mesh = from_triangles(triangles, kStlRelativeWeld * norm(hi - lo));
  if (mesh.triangle_count() == 0) {
    throw InputError("STL file '" + path + "': contains no non-degenerate triangles (" +
                     std::to_string(triangles.size()) + " read, all of zero area)");
  }
  return mesh;
}

TriangleMesh TriangleMesh::from_triangles(const std::vector<std::array<Vec3, 3>>& triangles,
                                          double weld_tolerance) {
  if (!(weld_tolerance >= 0) || !std::isfinite(weld_tolerance)) {
    throw InputError("triangle mesh: weld tolerance must be finite and >= 0, got " +
                     std::to_string(weld_tolerance));
  }
  VertexWelder welder(weld_tolerance, 3 * triangles.size());
  std::vector<std::array<int, 3>> kept;
  kept.reserve(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    std::array<int, 3> ids{};
    for (int v = 0; v < 3; ++v) {
      if (!is_finite(triangles[t][v])) {
        throw InputError("triangle mesh: triangle " + std::to_string(t) +
                         " has a non-finite vertex");
      }
      ids[v] = welder.id_of(triangles[t][v]);
    }
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2]) continue;
    if (is_degenerate(welder.position(ids[0]), welder.position(ids[1]), welder.position(ids[2]))) {
      continue;
    }
    kept.push_back(ids);
  }

  // Renumber so that vertices only used by dropped triangles do not appear in the mesh.
  TriangleMesh mesh;
  std::vector<int> compact_id(welder.count(), -1);
  mesh.triangles_.reserve(kept.size());
  for (const auto& ids : kept) {
    std::array<int, 3> renumbered{};
    for (int v = 0; v < 3; ++v) {
      int& id = compact_id[ids[v]];
      if (id < 0) {
        id = static_cast<int>(mesh.vertices_.size());
        mesh.vertices_.push_back(welder.position(ids[v]));
      }
      renumbered[v] = id;
    }
    mesh.triangles_.push_back(renumbered);
  }

  mesh.tri_min_.reserve(mesh.triangles_.size());
  mesh.tri_max_.reserve(mesh.triangles_.size());
  for (const auto& ids : mesh.triangles_) {
    const Vec3& a = mesh.vertices_[ids[0]];
    const Vec3& b = mesh.vertices_[ids[1]];
    const Vec3& c = mesh.vertices_[ids[2]];
    mesh.tri_min_.push_back(
        {std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})});
    mesh.tri_max_.push_back(
        {std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})});
  }
  if (!mesh.vertices_.empty()) {
    mesh.bbox_min_ = mesh.bbox_max_ = mesh.vertices_[0];
    for (const Vec3& v : mesh.vertices_) {
      mesh.bbox_min_ = {std::min(mesh.bbox_min_.x, v.x), std::min(mesh.bbox_min_.y, v.y),
                        std::min(mesh.bbox_min_.z, v.z)};
      mesh.bbox_max_ = {std::max(mesh.bbox_max_.x, v.x), std::max(mesh.bbox_max_.y, v.y),
                        std::max(mesh.bbox_max_.z, v.z)};
    }
  }
  return mesh;
}

TriangleClosest TriangleMesh::closest_point(int t, const Vec3& p) const {
  const std::array<int, 3>& ids = triangles_[t];
  const std::array<Vec3, 3> corner{vertices_[ids[0]], vertices_[ids[1]], vertices_[ids[2]]};
  const Vec3& a = corner[0];
  const Vec3& b = corner[1];
  const Vec3& c = corner[2];

  // Find the Voronoi region of p (three vertex wedges, three edge slabs, the face prism) and
  // express the closest point by barycentric weights w[0..2] (summing to 1).
  std::array<double, 3> w{};
  const Vec3 ab = b - a, ac = c - a;
  const Vec3 ap = p - a, bp = p - b, cp = p - c;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  // Signed areas (times a common positive factor) of the sub-triangles opposite each vertex:
  // a negative one means p projects outside across that edge.
  const double area_c = d1 * d4 - d3 * d2;
  const double area_b = d5 * d2 - d1 * d6;
  const double area_a = d3 * d6 - d5 * d4;
  const auto ratio = [](double num, double den) { return den > 0 ? num / den : 0.0; };
  if (d1 <= 0 && d2 <= 0) {
    w = {1, 0, 0};
  } else if (d3 >= 0 && d4 <= d3) {
    w = {0, 1, 0};
  } else if (d6 >= 0 && d5 <= d6) {
    w = {0, 0, 1};
  } else if (area_c <= 0 && d1 >= 0 && d3 <= 0) {
    const double s = ratio(d1, d1 - d3);
    w = {1 - s, s, 0};
  } else if (area_b <= 0 && d2 >= 0 && d6 <= 0) {
    const double s = ratio(d2, d2 - d6);
    w = {1 - s, 0, s};
  } else if (area_a <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double s = ratio(d4 - d3, (d4 - d3) + (d5 - d6));
    w = {0, 1 - s, s};
  } else {
    const double total = area_a + area_b + area_c;
    w = {ratio(area_a, total), ratio(area_b, total), ratio(area_c, total)};
  }

  // Snap weights that are zero to rounding, then name the feature by how many remain.
  int nonzero = 0;
  for (double& weight : w) {
    if (weight < kFeatureSnap) weight = 0;
    if (weight > 0) ++nonzero;
  }
  TriangleClosest result;
  if (nonzero == 3) {
    result.feature = MeshFeature::face;
    result.a = t;
    const double total = w[0] + w[1] + w[2];
    result.point = a + ab * (w[1] / total) + ac * (w[2] / total);
  } else if (nonzero == 2) {
    const int i = w[0] > 0 ? 0 : 1;
    const int j = w[2] > 0 ? 2 : 1;
    const double s = w[j] / (w[i] + w[j]);
    result.feature = MeshFeature::edge;
    result.a = std::min(ids[i], ids[j]);
    result.b = std::max(ids[i], ids[j]);
    result.point = corner[i] + (corner[j] - corner[i]) * s;
  } else {
    // The weights sum to 1, so at least one is >= 1/3 and survives the snap.
    const int i = int(std::max_element(w.begin(), w.end()) - w.begin());
    result.feature = MeshFeature::vertex;
    result.a = ids[i];
    result.point = corner[i];
  }
  return result;
}

double TriangleMesh::box_distance2(int t, const Vec3& p) const {
  const Vec3& lo = tri_min_[t];
  const Vec3& hi = tri_max_[t];
  const double dx = gap_to_interval(p.x, lo.x, hi.x);
  const double dy = gap_to_interval(p.y, lo.y, hi.y);
  const double dz = gap_to_interval(p.z, lo.z, hi.z);
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace repose
