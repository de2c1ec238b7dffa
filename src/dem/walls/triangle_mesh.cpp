// Triangle-mesh walls: STL reading (ASCII and binary), vertex welding with a hash grid,
// closest point on a triangle with the feature it lies on, the tangent-plane rule that picks a
// sphere's contacts,
// and generated tube and rectangle meshes. The contract is in triangle_mesh.hpp.
#include "dem/walls/triangle_mesh.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <compare>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string_view>
#include <system_error>
#include <unordered_map>

#include "dem/errors.hpp"

namespace repose {
namespace {

using TriangleList = std::vector<std::array<Vec3, 3>>;

// A triangle whose area is this small relative to its longest edge squared has a height of
// less than 1e-12 of its length: rounding noise, not geometry. Dropping it keeps the
// barycentric denominators in closest_point well away from zero.
constexpr double kCollinearTolerance = 1e-12;

// Barycentric weights below this are treated as zero, so a point on (or within rounding of)
// an edge or vertex is reported as that edge or vertex by every triangle sharing it. Without
// it, a sphere exactly above a shared edge could be a "face" hit of both triangles and be
// pushed twice. 1e-9 is far above rounding error and far below any physical length scale.
constexpr double kFeatureSnap = 1e-9;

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

// STL stores float32 coordinates, so vertices meant to coincide but written from separate
// computations can differ at the 1e-7 relative level; weld at that fraction of the model size.
constexpr double kStlRelativeWeld = 1e-7;

constexpr std::size_t kBinaryHeaderBytes = 84;    // 80-byte header + uint32 triangle count
constexpr std::size_t kBinaryTriangleBytes = 50;  // normal, 3 vertices (12 float32), uint16

[[noreturn]] void throw_stl_error(const std::string& path, const std::string& what) {
  throw InputError("STL file '" + path + "': " + what);
}

std::string read_whole_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw_stl_error(path, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_stl_error(path, "cannot open file for reading");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw_stl_error(path, "cannot determine file size");
  in.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), size);
  if (in.gcount() != size) throw_stl_error(path, "read error");
  return bytes;
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    const auto lower = [](char ch) { return (ch >= 'A' && ch <= 'Z') ? char(ch - 'A' + 'a') : ch; };
    return lower(x) == lower(y);
  });
}

bool is_space(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f' || ch == '\v';
}

bool starts_with_solid_keyword(const std::string& bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && is_space(bytes[i])) ++i;
  return bytes.size() - i >= 5 &&
         equals_ignoring_case(std::string_view(bytes).substr(i, 5), "solid");
}

// Text STL never holds control characters other than whitespace; a binary STL almost always
// holds zero bytes. Used to give a "binary, wrong size" message instead of a confusing ASCII
// parse error for a binary file whose header happens to begin with "solid".
bool contains_binary_bytes(const std::string& bytes) {
  return std::any_of(bytes.begin(), bytes.end(), [](char ch) {
    const auto byte = static_cast<unsigned char>(ch);
    return (byte < 0x20 && !is_space(ch)) || byte == 0x7f;
  });
}

std::uint32_t read_u32_le(const unsigned char* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}

// Assembled byte by byte so the reader does not depend on the host's endianness.
float read_f32_le(const unsigned char* p) {
  return std::bit_cast<float>(read_u32_le(p));
}

std::uint64_t declared_binary_size(const std::string& bytes) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  return kBinaryHeaderBytes + std::uint64_t(kBinaryTriangleBytes) * read_u32_le(data + 80);
}

TriangleList parse_binary_stl(const std::string& bytes, const std::string& path, double scale) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint32_t count = read_u32_le(data + 80);
  TriangleList triangles(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    // Skip the stored normal (first 12 bytes): it is often wrong or zero, and the geometry
    // is defined by the vertices alone.
    const unsigned char* record = data + kBinaryHeaderBytes + std::size_t(t) * kBinaryTriangleBytes;
    for (int v = 0; v < 3; ++v) {
      const unsigned char* xyz = record + 12 + 12 * v;
      const Vec3 vertex{double(read_f32_le(xyz)) * scale, double(read_f32_le(xyz + 4)) * scale,
                        double(read_f32_le(xyz + 8)) * scale};
      if (!is_finite(vertex)) {
        throw_stl_error(path, "non-finite vertex coordinate in triangle " + std::to_string(t + 1));
      }
      triangles[t][v] = vertex;
    }
  }
  return triangles;
}

// Recursive-descent reader for "solid name / facet normal nx ny nz / outer loop /
// vertex x y z (x3) / endloop / endfacet / ... / endsolid name". Keywords are matched without
// regard to case because some exporters write them in capitals; several solids may follow
// one another in one file.
class AsciiStlParser {
 public:
  AsciiStlParser(const std::string& text, const std::string& path, double scale)
      : text_(text), path_(path), scale_(scale) {}

  TriangleList parse() {
    TriangleList triangles;
    expect("solid");
    skip_rest_of_line();  // the solid's name, which may contain spaces
    for (;;) {
      const Token token = next();
      if (equals_ignoring_case(token.text, "facet")) {
        triangles.push_back(parse_facet_body());
      } else if (equals_ignoring_case(token.text, "endsolid")) {
        skip_rest_of_line();
        const Token after = next();
        if (after.text.empty()) break;
        if (!equals_ignoring_case(after.text, "solid")) {
          fail(after, "expected 'solid' or end of file after 'endsolid'");
        }
        skip_rest_of_line();
      } else {
        fail(token, "expected 'facet' or 'endsolid'");
      }
    }
    return triangles;
  }

 private:
  struct Token {
    std::string_view text;  // empty at end of file
    int line = 0;
  };

  std::array<Vec3, 3> parse_facet_body() {
    expect("normal");
    for (int i = 0; i < 3; ++i) read_number(/*must_be_finite=*/false);  // stored normal: ignored
    expect("outer");
    expect("loop");
    std::array<Vec3, 3> triangle;
    for (Vec3& vertex : triangle) {
      const Token keyword = expect("vertex");
      vertex.x = read_number(true) * scale_;
      vertex.y = read_number(true) * scale_;
      vertex.z = read_number(true) * scale_;
      // The scaled value can overflow even when the text was finite.
      if (!is_finite(vertex)) fail(keyword, "non-finite vertex coordinate");
    }
    expect("endloop");
    expect("endfacet");
    return triangle;
  }

  Token next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return {std::string_view(text_).substr(start, pos_ - start), line_};
  }

  void skip_rest_of_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }

  Token expect(std::string_view keyword) {
    const Token token = next();
    if (!equals_ignoring_case(token.text, keyword)) {
      fail(token, "expected '" + std::string(keyword) + "'");
    }
    return token;
  }

  double read_number(bool must_be_finite) {
    const Token token = next();
    std::string_view digits = token.text;
    // from_chars rejects a leading '+', which some exporters write.
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || end != digits.data() + digits.size() ||
        (ec != std::errc() && ec != std::errc::result_out_of_range)) {
      fail(token, "expected a number");
    }
    if (must_be_finite && (ec == std::errc::result_out_of_range || !std::isfinite(value))) {
      fail(token, "non-finite vertex coordinate");
    }
    return value;
  }

  [[noreturn]] void fail(const Token& token, const std::string& what) const {
    const std::string found =
        token.text.empty() ? "end of file" : "'" + std::string(token.text.substr(0, 40)) + "'";
    throw_stl_error(path_, "malformed ASCII STL at line " + std::to_string(token.line) + ": " +
                               what + ", found " + found);
  }

  const std::string& text_;
  const std::string& path_;
  double scale_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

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
  if (!(scale > 0) || !std::isfinite(scale)) {
    throw_stl_error(path, "scale must be positive and finite, got " + std::to_string(scale));
  }
  const std::string bytes = read_whole_file(path);
  if (bytes.empty()) throw_stl_error(path, "file is empty");

  // The size test comes first because binary headers are free text and many exporters start
  // them with "solid" too; a text file matching the size exactly by chance is not plausible.
  TriangleList triangles;
  const bool binary_size_matches =
      bytes.size() >= kBinaryHeaderBytes && declared_binary_size(bytes) == bytes.size();
  if (binary_size_matches) {
    triangles = parse_binary_stl(bytes, path, scale);
  } else if (starts_with_solid_keyword(bytes) && !contains_binary_bytes(bytes)) {
    triangles = AsciiStlParser(bytes, path, scale).parse();
  } else if (bytes.size() < kBinaryHeaderBytes) {
    throw_stl_error(path,
                    "not an STL file: no 'solid' keyword for ASCII, and truncated as "
                    "binary STL (" +
                        std::to_string(bytes.size()) + " bytes, the binary header alone is " +
                        std::to_string(kBinaryHeaderBytes) + ")");
  } else {
    // Either a damaged binary file or not an STL file at all; the size arithmetic says which
    // is likelier to the reader.
    const std::uint64_t expected = declared_binary_size(bytes);
    throw_stl_error(path,
                    std::string(expected > bytes.size() ? "truncated" : "oversized") +
                        " binary STL (or not an STL file): header declares " +
                        std::to_string((expected - kBinaryHeaderBytes) / kBinaryTriangleBytes) +
                        " triangles, which needs " + std::to_string(expected) +
                        " bytes, but the file has " + std::to_string(bytes.size()));
  }
  if (triangles.empty()) throw_stl_error(path, "contains no triangles");

  Vec3 lo = triangles[0][0], hi = triangles[0][0];
  for (const auto& triangle : triangles) {
    for (const Vec3& v : triangle) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
  }
  TriangleMesh mesh = from_triangles(triangles, kStlRelativeWeld * norm(hi - lo));
  if (mesh.triangle_count() == 0) {
    throw_stl_error(path, "contains no non-degenerate triangles (" +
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

TriangleMesh make_tube_mesh(double r, double z0, double z1, int segments) {
  if (!(r > 0) || !std::isfinite(r)) {
    throw InputError("tube mesh: radius must be positive and finite, got " + std::to_string(r));
  }
  if (!(z1 > z0) || !std::isfinite(z0) || !std::isfinite(z1)) {
    throw InputError("tube mesh: need finite z0 < z1, got z0 = " + std::to_string(z0) +
                     ", z1 = " + std::to_string(z1));
  }
  if (segments < 3) {
    throw InputError("tube mesh: need at least 3 segments, got " + std::to_string(segments));
  }
  // Vertices lie on radius r, so the flat facets come in to r*cos(pi/segments) at their
  // middles: a particle can touch the wall slightly inside radius r. Each angle is computed
  // once per index so the two triangles sharing a vertex get bit-identical coordinates.
  std::vector<Vec3> ring(segments);
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / segments;
    ring[k] = {r * std::cos(angle), r * std::sin(angle), 0.0};
  }
  TriangleList triangles;
  triangles.reserve(2 * segments);
  for (int k = 0; k < segments; ++k) {
    const Vec3& p = ring[k];
    const Vec3& q = ring[(k + 1) % segments];
    const Vec3 bottom_k{p.x, p.y, z0}, bottom_next{q.x, q.y, z0};
    const Vec3 top_k{p.x, p.y, z1}, top_next{q.x, q.y, z1};
    // Counter-clockwise seen from the axis: normals point inwards, towards the particles.
    triangles.push_back({bottom_k, top_next, bottom_next});
    triangles.push_back({bottom_k, top_k, top_next});
  }
  return TriangleMesh::from_triangles(triangles, 0.0);
}

TriangleMesh make_rectangle_mesh(double x0, double x1, double y0, double y1, double z, int nx,
                                 int ny) {
  if (!(x1 > x0) || !(y1 > y0) || !std::isfinite(x0) || !std::isfinite(x1) || !std::isfinite(y0) ||
      !std::isfinite(y1) || !std::isfinite(z)) {
    throw InputError("rectangle mesh: need finite x0 < x1 and y0 < y1");
  }
  if (nx < 1 || ny < 1) {
    throw InputError("rectangle mesh: need nx, ny >= 1, got " + std::to_string(nx) + ", " +
                     std::to_string(ny));
  }
  // Grid coordinates are computed from the index alone, so shared vertices are bit-identical
  // and weld exactly.
  const auto grid = [&](int i, int j) {
    // The far ends are taken as given so the mesh spans exactly [x0,x1] x [y0,y1].
    const double x = i == nx ? x1 : x0 + (x1 - x0) * i / nx;
    const double y = j == ny ? y1 : y0 + (y1 - y0) * j / ny;
    return Vec3{x, y, z};
  };
  TriangleList triangles;
  triangles.reserve(2 * std::size_t(nx) * std::size_t(ny));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      // Counter-clockwise seen from above: normals point to +z.
      triangles.push_back({grid(i, j), grid(i + 1, j), grid(i + 1, j + 1)});
      triangles.push_back({grid(i, j), grid(i + 1, j + 1), grid(i, j + 1)});
    }
  }
  return TriangleMesh::from_triangles(triangles, 0.0);
}

}  // namespace repose
