// Unit tests for triangle-mesh walls: STL reading and its error messages, welding, the
// closest point in each Voronoi region of a triangle, and the tangent-plane rule that picks a
// sphere's contacts (flat patches, concave corners and creases, convex ridges and corners).
#include "dem/walls/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dem/errors.hpp"
#include "dem/walls/mesh_contacts.hpp"
#include "dem/walls/mesh_shapes.hpp"

namespace repose {
namespace {

namespace fs = std::filesystem;
using TriangleList = std::vector<std::array<Vec3, 3>>;

void expect_near(const Vec3& actual, const Vec3& expected, double tolerance = 1e-12) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

bool same(const Vec3& a, const Vec3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

// Unit cube [0,1]^3 as 12 triangles; corner i has coordinates (i&1, i>>1&1, i>>2&1).
TriangleList unit_cube_triangles(double side = 1.0) {
  const auto corner = [side](int i) {
    return Vec3{side * (i & 1), side * ((i >> 1) & 1), side * ((i >> 2) & 1)};
  };
  const int quads[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  TriangleList triangles;
  for (const auto& q : quads) {
    triangles.push_back({corner(q[0]), corner(q[1]), corner(q[2])});
    triangles.push_back({corner(q[0]), corner(q[2]), corner(q[3])});
  }
  return triangles;
}

std::string ascii_stl(const TriangleList& triangles, const std::string& line_end = "\n") {
  std::ostringstream out;
  out.precision(17);
  out << "solid test object" << line_end;
  for (const auto& triangle : triangles) {
    out << "  facet normal 0 0 1" << line_end << "    outer loop" << line_end;
    for (const Vec3& v : triangle) {
      out << "      vertex " << v.x << ' ' << v.y << ' ' << v.z << line_end;
    }
    out << "    endloop" << line_end << "  endfacet" << line_end;
  }
  out << "endsolid test object" << line_end;
  return out.str();
}

void append_u32_le(std::string& bytes, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes.push_back(char((value >> (8 * i)) & 0xff));
}
void append_f32_le(std::string& bytes, float value) {
  append_u32_le(bytes, std::bit_cast<std::uint32_t>(value));
}

std::string binary_stl(const TriangleList& triangles, const std::string& header_text = "") {
  std::string bytes = header_text.substr(0, 80);
  bytes.resize(80, '\0');
  append_u32_le(bytes, std::uint32_t(triangles.size()));
  for (const auto& triangle : triangles) {
    for (int i = 0; i < 3; ++i) append_f32_le(bytes, 0.0f);  // normal: ignored by the reader
    for (const Vec3& v : triangle) {
      append_f32_le(bytes, float(v.x));
      append_f32_le(bytes, float(v.y));
      append_f32_le(bytes, float(v.z));
    }
    bytes.append(2, '\0');  // attribute byte count
  }
  return bytes;
}

// Each test gets its own directory so parallel test runs cannot collide.
class StlFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("repose_triangle_mesh_" + std::string(info->name()) + "_" +
                                        std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    return path;
  }

  // Expects from_stl to throw InputError whose message names the file and contains `detail`.
  void expect_stl_error(const std::string& path, const std::string& detail, double scale = 1.0) {
    try {
      TriangleMesh::from_stl(path, scale);
      ADD_FAILURE() << "no InputError for " << path;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find(detail), std::string::npos) << message;
    }
  }

  fs::path dir_;
};

void expect_unit_cube(const TriangleMesh& mesh, double side = 1.0) {
  EXPECT_EQ(mesh.triangle_count(), 12);
  EXPECT_EQ(mesh.vertex_count(), 8);
  expect_near(mesh.bbox_min(), {0, 0, 0});
  expect_near(mesh.bbox_max(), {side, side, side});
}

TEST_F(StlFileTest, AsciiCubeWeldsToEightVertices) {
  expect_unit_cube(TriangleMesh::from_stl(write("cube.stl", ascii_stl(unit_cube_triangles()))));
}

TEST_F(StlFileTest, AsciiWithCrlfCapitalKeywordsAndTwoSolids) {
  std::string text = ascii_stl(unit_cube_triangles(), "\r\n");
  std::transform(text.begin(), text.end(), text.begin(),
                 [](char ch) { return char(std::toupper(static_cast<unsigned char>(ch))); });
  const TriangleList extra = {{Vec3{5, 0, 0}, Vec3{6, 0, 0}, Vec3{5, 1, 0}}};
  text += ascii_stl(extra);
  const TriangleMesh mesh = TriangleMesh::from_stl(write("cube.stl", text));
  EXPECT_EQ(mesh.triangle_count(), 13);
  EXPECT_EQ(mesh.vertex_count(), 11);
}

TEST_F(StlFileTest, BinaryCubeWeldsToEightVertices) {
  expect_unit_cube(TriangleMesh::from_stl(write("cube.stl", binary_stl(unit_cube_triangles()))));
}

TEST_F(StlFileTest, BinaryWhoseHeaderStartsWithSolidIsReadAsBinary) {
  const std::string path =
      write("cube.stl", binary_stl(unit_cube_triangles(), "solid cube exported by some CAD"));
  expect_unit_cube(TriangleMesh::from_stl(path));
}

TEST_F(StlFileTest, ScaleMultipliesCoordinates) {
  const TriangleList cube_mm = unit_cube_triangles(10.0);
  expect_unit_cube(TriangleMesh::from_stl(write("a.stl", ascii_stl(cube_mm)), 0.001), 0.01);
  expect_unit_cube(TriangleMesh::from_stl(write("b.stl", binary_stl(cube_mm)), 0.001), 0.01);
}

TEST_F(StlFileTest, StoredNormalsAreIgnored) {
  std::string text = ascii_stl({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}});
  text.replace(text.find("normal 0 0 1"), 12, "normal nan 0 -1e999");
  EXPECT_EQ(TriangleMesh::from_stl(write("n.stl", text)).triangle_count(), 1);
}

TEST_F(StlFileTest, MissingFileNamesPath) {
  expect_stl_error((dir_ / "does_not_exist.stl").string(), "cannot open");
  expect_stl_error(dir_.string(), "directory");
}

TEST_F(StlFileTest, EmptyFileNamesPath) {
  expect_stl_error(write("e.stl", ""), "empty");
}

TEST_F(StlFileTest, TruncatedBinaryNamesPath) {
  std::string bytes = binary_stl(unit_cube_triangles());
  bytes.resize(bytes.size() - 7);
  expect_stl_error(write("t.stl", bytes), "truncated binary");
  // Still wrong when the header begins with "solid": must not be reported as bad ASCII.
  std::string solid = binary_stl(unit_cube_triangles(), "solid cube");
  solid.resize(solid.size() - 50);
  expect_stl_error(write("s.stl", solid), "truncated binary");
  expect_stl_error(write("h.stl", std::string(40, '\0')), "truncated");
}

TEST_F(StlFileTest, GarbageNamesPath) {
  expect_stl_error(write("g1.stl", "hello, this is not a mesh"), "not an STL file");
  expect_stl_error(write("g2.stl", std::string(300, 'x')), "binary STL");
}

TEST_F(StlFileTest, MalformedAsciiGivesLineNumber) {
  std::string text = ascii_stl(unit_cube_triangles());
  // Line 1 is "solid" and each facet takes 7 lines, so the 5th vertex (2nd of facet 2) is on
  // line 1 + 7 + 4.
  std::size_t at = 0;
  for (int n = 0; n < 5; ++n) at = text.find("vertex", n == 0 ? 0 : at + 1);
  text.replace(at, 6, "vertx");
  expect_stl_error(write("m.stl", text), "line 12: expected 'vertex', found 'vertx'");

  const TriangleList one = {{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}};
  std::string bad_number = ascii_stl(one);
  bad_number.replace(bad_number.find("vertex 1 0 0"), 12, "vertex 1 zero 0");
  expect_stl_error(write("n.stl", bad_number), "line 5: expected a number, found 'zero'");

  std::string cut = ascii_stl(one);
  cut.resize(cut.find("endloop"));
  expect_stl_error(write("c.stl", cut), "expected 'endloop', found end of file");
}

TEST_F(StlFileTest, NoTrianglesNamesPath) {
  expect_stl_error(write("a.stl", "solid nothing\nendsolid nothing\n"), "no triangles");
  expect_stl_error(write("b.stl", binary_stl({})), "no triangles");
  const TriangleList degenerate = {{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{2, 0, 0}}};
  expect_stl_error(write("c.stl", binary_stl(degenerate)), "no non-degenerate triangles");
}

TEST_F(StlFileTest, NonFiniteCoordinateNamesPath) {
  const double inf = std::numeric_limits<double>::infinity();
  const TriangleList bad = {{Vec3{0, 0, 0}, Vec3{1, 0, inf}, Vec3{0, 1, 0}}};
  expect_stl_error(write("b.stl", binary_stl(bad)), "non-finite vertex coordinate in triangle 1");
  std::string text = ascii_stl({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}});
  text.replace(text.find("vertex 1 0 0"), 12, "vertex 1 nan 0");
  expect_stl_error(write("a.stl", text), "line 5: non-finite vertex coordinate");
  // Finite in the file but overflowing once scaled.
  expect_stl_error(write("s.stl", ascii_stl({{Vec3{0, 0, 0}, Vec3{1e300, 0, 0}, Vec3{0, 1, 0}}})),
                   "non-finite", 1e10);
}

TEST_F(StlFileTest, NonPositiveScaleNamesPath) {
  const std::string path = write("cube.stl", ascii_stl(unit_cube_triangles()));
  expect_stl_error(path, "scale must be positive", 0.0);
  expect_stl_error(path, "scale must be positive", -1.0);
  expect_stl_error(path, "scale must be positive", std::numeric_limits<double>::quiet_NaN());
}

TEST(TriangleMeshWeld, MergesWithinToleranceAcrossCellBoundaries) {
  // 0.000999999 and 0.001000001 lie in different cells of side 1e-3 but are 2e-9 apart.
  const TriangleList triangles = {
      {Vec3{0.000999999, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}},
      {Vec3{0.001000001, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}},
  };
  EXPECT_EQ(TriangleMesh::from_triangles(triangles, 1e-3).vertex_count(), 4);
  EXPECT_EQ(TriangleMesh::from_triangles(triangles, 1e-10).vertex_count(), 5);
}

TEST(TriangleMeshWeld, DropsDegenerateTrianglesAndTheirUnusedVertices) {
  const TriangleList triangles = {
      {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}},          // kept
      {Vec3{5, 5, 5}, Vec3{5, 5, 5}, Vec3{6, 5, 5}},          // repeated vertex
      {Vec3{7, 0, 0}, Vec3{8, 0, 0}, Vec3{9, 0, 0}},          // collinear: zero area
      {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1 + 1e-12, 0, 0}},  // collapses when welded
  };
  const TriangleMesh mesh = TriangleMesh::from_triangles(triangles, 1e-9);
  ASSERT_EQ(mesh.triangle_count(), 1);
  EXPECT_EQ(mesh.vertex_count(), 3);
  expect_near(mesh.bbox_min(), {0, 0, 0});
  expect_near(mesh.bbox_max(), {1, 1, 0});
}

TEST(TriangleMeshWeld, RejectsBadToleranceAndNonFiniteVertices) {
  const TriangleList good = {{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}};
  EXPECT_THROW(TriangleMesh::from_triangles(good, -1.0), InputError);
  const TriangleList bad = {{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, std::nan(""), 0}}};
  EXPECT_THROW(TriangleMesh::from_triangles(bad), InputError);
}

TEST(TriangleMeshWeld, LargeGridWeldsEveryInteriorVertex) {
  // 100 x 100 cells given as independent triangles: 20000 triangles, 101^2 vertices.
  const TriangleMesh grid = make_rectangle_mesh(0, 1, 0, 1, 0, 100, 100);
  TriangleList loose;
  for (int t = 0; t < grid.triangle_count(); ++t) {
    const auto& ids = grid.triangle(t);
    loose.push_back({grid.vertex(ids[0]), grid.vertex(ids[1]), grid.vertex(ids[2])});
  }
  const TriangleMesh welded = TriangleMesh::from_triangles(loose);
  EXPECT_EQ(welded.triangle_count(), 20000);
  EXPECT_EQ(welded.vertex_count(), 101 * 101);
}

TEST(TriangleMeshBox, DistanceToTriangleBoundingBox) {
  const TriangleMesh mesh =
      TriangleMesh::from_triangles({{Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{0, 1, 1}}});
  EXPECT_DOUBLE_EQ(mesh.box_distance2(0, {1, 0.5, 0.5}), 0.0);  // inside the box
  EXPECT_DOUBLE_EQ(mesh.box_distance2(0, {3, 0.5, 0.5}), 1.0);
  EXPECT_DOUBLE_EQ(mesh.box_distance2(0, {-1, 3, -2}), 1.0 + 4.0 + 4.0);
}

// Triangle A(0,0,0) B(2,0,0) C(0,2,0), whose Voronoi regions are easy to work out by hand.
class ClosestPointTest : public ::testing::Test {
 protected:
  const Vec3 A{0, 0, 0}, B{2, 0, 0}, C{0, 2, 0};
  const TriangleMesh mesh = TriangleMesh::from_triangles({{A, B, C}});

  void expect_vertex(const Vec3& p, const Vec3& corner) {
    const TriangleClosest c = mesh.closest_point(0, p);
    EXPECT_EQ(c.feature, MeshFeature::vertex);
    ASSERT_GE(c.a, 0);
    EXPECT_TRUE(same(mesh.vertex(c.a), corner));
    EXPECT_EQ(c.b, -1);
    expect_near(c.point, corner);
  }
  void expect_edge(const Vec3& p, const Vec3& end0, const Vec3& end1, const Vec3& point) {
    const TriangleClosest c = mesh.closest_point(0, p);
    EXPECT_EQ(c.feature, MeshFeature::edge);
    ASSERT_GE(c.a, 0);
    ASSERT_GE(c.b, 0);
    EXPECT_LT(c.a, c.b);
    const Vec3 &u = mesh.vertex(c.a), &v = mesh.vertex(c.b);
    EXPECT_TRUE((same(u, end0) && same(v, end1)) || (same(u, end1) && same(v, end0)));
    expect_near(c.point, point);
  }
};

TEST_F(ClosestPointTest, FaceInterior) {
  const TriangleClosest c = mesh.closest_point(0, {0.5, 0.5, 1.0});
  EXPECT_EQ(c.feature, MeshFeature::face);
  EXPECT_EQ(c.a, 0);
  EXPECT_EQ(c.b, -1);
  expect_near(c.point, {0.5, 0.5, 0});
  expect_near(mesh.closest_point(0, {0.2, 1.1, -3.0}).point, {0.2, 1.1, 0});
}

TEST_F(ClosestPointTest, EdgeRegions) {
  expect_edge({1, -1, 1}, A, B, {1, 0, 0});
  expect_edge({-1, 1.5, 0.5}, A, C, {0, 1.5, 0});
  expect_edge({2, 2, 1}, B, C, {1, 1, 0});  // (2,2) projects to the midpoint of BC
}

TEST_F(ClosestPointTest, VertexRegions) {
  expect_vertex({-1, -1, 0.3}, A);
  expect_vertex({3, -1, 0}, B);
  expect_vertex({-1, 3, 2}, C);
  expect_vertex({4, 0.5, 0}, B);  // beyond B along AB, slightly off the line
}

TEST_F(ClosestPointTest, PointsExactlyOnFeatures) {
  expect_vertex(A, A);
  expect_vertex(B, B);
  expect_vertex({0, 2, 0.7}, C);  // straight above C
  expect_edge({1, 0, 0}, A, B, {1, 0, 0});
  expect_edge({1, 1, 0}, B, C, {1, 1, 0});
  expect_edge({0, 0.3, -0.2}, A, C, {0, 0.3, 0});  // straight below AC
}

TEST(TriangleMeshClosest, SharedEdgesAndVerticesClassifyConsistently) {
  // Inexact coordinates (multiples of 0.1) so that rounding differs between the triangles.
  const TriangleMesh mesh = make_rectangle_mesh(0.1, 0.7, 0.3, 0.9, 0.1, 3, 3);
  int shared_edges_checked = 0;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    for (int u = t + 1; u < mesh.triangle_count(); ++u) {
      std::vector<int> common;
      for (int v : mesh.triangle(t)) {
        const auto& other = mesh.triangle(u);
        if (std::find(other.begin(), other.end(), v) != other.end()) common.push_back(v);
      }
      if (common.size() != 2) continue;
      ++shared_edges_checked;
      const Vec3 p0 = mesh.vertex(common[0]), p1 = mesh.vertex(common[1]);
      for (int k = 1; k < 10; ++k) {
        const Vec3 above = p0 + (p1 - p0) * (k / 10.0) + Vec3{0, 0, 0.037 * k};
        for (int tri : {t, u}) {
          const TriangleClosest c = mesh.closest_point(tri, above);
          EXPECT_EQ(c.feature, MeshFeature::edge) << "triangle " << tri << " k " << k;
          EXPECT_EQ(c.a, std::min(common[0], common[1]));
          EXPECT_EQ(c.b, std::max(common[0], common[1]));
        }
      }
    }
  }
  EXPECT_EQ(shared_edges_checked, 3 * 3 + 2 * 3 * 2);  // diagonals + interior grid lines

  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3 above = mesh.vertex(v) + Vec3{0, 0, 0.05};
    for (int t = 0; t < mesh.triangle_count(); ++t) {
      const auto& ids = mesh.triangle(t);
      if (std::find(ids.begin(), ids.end(), v) == ids.end()) continue;
      const TriangleClosest c = mesh.closest_point(t, above);
      EXPECT_EQ(c.feature, MeshFeature::vertex);
      EXPECT_EQ(c.a, v);
    }
  }
}

// What a caller does: take the triangles whose boxes are within reach, fill in the hits.
std::vector<MeshHit> hits_for(const TriangleMesh& mesh, const Vec3& centre, double radius) {
  std::vector<MeshHit> hits;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    if (mesh.box_distance2(t, centre) >= radius * radius) continue;
    MeshHit hit;
    hit.triangle = t;
    hit.closest = mesh.closest_point(t, centre);
    hit.distance = norm(centre - hit.closest.point);
    hits.push_back(hit);
  }
  return hits;
}

std::vector<MeshHit> active_hits(const TriangleMesh& mesh, const Vec3& centre, double radius) {
  std::vector<MeshHit> hits = hits_for(mesh, centre, radius);
  resolve_mesh_contacts(mesh, hits, centre, radius);
  std::vector<MeshHit> active;
  std::copy_if(hits.begin(), hits.end(), std::back_inserter(active),
               [](const MeshHit& h) { return h.active; });
  return active;
}

int in_contact_count(const std::vector<MeshHit>& hits, double radius) {
  return int(std::count_if(hits.begin(), hits.end(),
                           [radius](const MeshHit& h) { return h.distance < radius; }));
}

TriangleList triangles_of(const TriangleMesh& mesh) {
  TriangleList triangles;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const auto& ids = mesh.triangle(t);
    triangles.push_back({mesh.vertex(ids[0]), mesh.vertex(ids[1]), mesh.vertex(ids[2])});
  }
  return triangles;
}

// Maps a flat mesh's (x, y) through `map` into 3-D.
template <class Map>
TriangleList mapped(const TriangleMesh& flat, Map map) {
  TriangleList triangles = triangles_of(flat);
  for (auto& triangle : triangles) {
    for (Vec3& v : triangle) v = map(v.x, v.y);
  }
  return triangles;
}

Vec3 unit_normal(const TriangleMesh& mesh, int t) {
  const auto& ids = mesh.triangle(t);
  const Vec3 n =
      cross(mesh.vertex(ids[1]) - mesh.vertex(ids[0]), mesh.vertex(ids[2]) - mesh.vertex(ids[0]));
  return n * (1.0 / norm(n));
}

// Floor [0,1]^2 at z = 0 in 2 x 2 cells of two triangles each.
const TriangleMesh& floor_mesh() {
  static const TriangleMesh mesh = make_rectangle_mesh(0, 1, 0, 1, 0, 2, 2);
  return mesh;
}
constexpr double kRadius = 0.1;

TEST(ResolveMeshContacts, SphereAboveSharedGridEdgeGivesOneEdgeContact) {
  const auto active = active_hits(floor_mesh(), {0.5, 0.25, 0.09}, kRadius);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(active[0].closest.feature, MeshFeature::edge);
  expect_near(active[0].closest.point, {0.5, 0.25, 0});
  EXPECT_NEAR(active[0].distance, 0.09, 1e-12);
}

TEST(ResolveMeshContacts, SphereAboveSharedDiagonalGivesOneEdgeContact) {
  const auto active = active_hits(floor_mesh(), {0.3, 0.3, 0.07}, kRadius);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(active[0].closest.feature, MeshFeature::edge);
  EXPECT_NEAR(active[0].distance, 0.07, 1e-12);
}

TEST(ResolveMeshContacts, SphereAboveSharedVertexGivesOneVertexContact) {
  const auto active = active_hits(floor_mesh(), {0.5, 0.5, 0.09}, kRadius);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(active[0].closest.feature, MeshFeature::vertex);
  expect_near(floor_mesh().vertex(active[0].closest.a), {0.5, 0.5, 0});
}

TEST(ResolveMeshContacts, SphereOverFaceNearEdgeGivesOneFaceContact) {
  const Vec3 centre{0.49, 0.25, 0.09};
  const auto hits = hits_for(floor_mesh(), centre, kRadius);
  // The neighbour across the edge does see the sphere, through the shared edge...
  EXPECT_TRUE(std::any_of(hits.begin(), hits.end(), [](const MeshHit& h) {
    return h.closest.feature == MeshFeature::edge && h.distance < kRadius;
  }));
  // ...but only the face contact is kept.
  const auto active = active_hits(floor_mesh(), centre, kRadius);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(active[0].closest.feature, MeshFeature::face);
  expect_near(active[0].closest.point, {0.49, 0.25, 0});
}

// The case that broke the former rule (a face hit suppressed only the edges of its own
// triangle): near a vertex of a flat fan, a triangle that touches the sphere only through an
// edge it does not share with the touched face gave a second contact.
TEST(ResolveMeshContacts, FlatFanNearVertexGivesOneFaceContact) {
  for (const Vec3& centre : {Vec3{0.52, 0.51, 0.09}, Vec3{0.51, 0.52, 0.09}}) {
    const auto hits = hits_for(floor_mesh(), centre, kRadius);
    EXPECT_GE(std::count_if(hits.begin(), hits.end(),
                            [](const MeshHit& h) {
                              return h.closest.feature != MeshFeature::face && h.distance < kRadius;
                            }),
              3)
        << "the fan's edges and vertex are within reach";
    const auto active = active_hits(floor_mesh(), centre, kRadius);
    ASSERT_EQ(active.size(), 1u) << centre.x << ", " << centre.y;
    EXPECT_EQ(active[0].closest.feature, MeshFeature::face);
    expect_near(active[0].closest.point, {centre.x, centre.y, 0});
    EXPECT_NEAR(active[0].distance, 0.09, 1e-12);
  }
}

// Anywhere above a flat patch, including exactly over edges and vertices, there is one
// contact, straight below the centre: the sum of pushes never depends on the triangulation.
TEST(ResolveMeshContacts, FlatPatchSweepAlwaysGivesOneContactStraightBelow) {
  // Inexact coordinates (multiples of 0.1) so that rounding differs between triangles.
  const TriangleMesh mesh = make_rectangle_mesh(0.1, 0.7, 0.3, 0.9, 0.1, 3, 3);
  const double r = 0.15;
  int checked = 0;
  for (int i = 0; i <= 60; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double x = 0.1 + 0.01 * i, y = 0.3 + 0.01 * j;  // steps of 0.01 hit every vertex
      for (double h : {0.0, 0.03, 0.149}) {
        const Vec3 centre{x, y, 0.1 + h};
        const auto active = active_hits(mesh, centre, r);
        ASSERT_EQ(active.size(), 1u) << x << ", " << y << ", h = " << h;
        expect_near(active[0].closest.point, {x, y, 0.1}, 1e-12);
        EXPECT_NEAR(active[0].distance, h, 1e-12);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 61 * 61 * 3);
}

TEST(ResolveMeshContacts, SphereOutOfReachHasNoContact) {
  EXPECT_TRUE(active_hits(floor_mesh(), {0.3, 0.2, 0.1}, kRadius).empty());  // exactly touching
  EXPECT_TRUE(active_hits(floor_mesh(), {1.2, 0.5, 0.0}, kRadius).empty());
}

// Floor z = 0 and wall x = 0 meeting along the y axis, sharing welded vertices there.
TriangleMesh concave_corner_mesh() {
  TriangleList corner = triangles_of(floor_mesh());
  const TriangleList wall = mapped(floor_mesh(), [](double u, double v) { return Vec3{0, u, v}; });
  corner.insert(corner.end(), wall.begin(), wall.end());
  return TriangleMesh::from_triangles(corner);
}

TEST(ResolveMeshContacts, SphereInConcaveCornerTouchesBothFaces) {
  const TriangleMesh mesh = concave_corner_mesh();
  ASSERT_EQ(mesh.vertex_count(), 9 + 6);

  // Close enough that the corner line itself (0.085 away) is also within the radius.
  const auto active = active_hits(mesh, {0.06, 0.3, 0.06}, kRadius);
  ASSERT_EQ(active.size(), 2u);
  for (const MeshHit& hit : active) {
    EXPECT_EQ(hit.closest.feature, MeshFeature::face);
    EXPECT_NEAR(hit.distance, 0.06, 1e-12);
  }
  expect_near(active[0].closest.point + active[1].closest.point, {0.06, 0.6, 0.06});

  // Over a shared grid line of both faces: still one contact per face.
  const auto on_lines = active_hits(mesh, {0.05, 0.5, 0.07}, kRadius);
  ASSERT_EQ(on_lines.size(), 2u);
  expect_near(on_lines[0].closest.point + on_lines[1].closest.point, {0.05, 1.0, 0.07});

  // Touching the floor only (the wall is 0.12 away): one contact.
  const auto floor_only = active_hits(mesh, {0.12, 0.3, 0.06}, kRadius);
  ASSERT_EQ(floor_only.size(), 1u);
  expect_near(floor_only[0].closest.point, {0.12, 0.3, 0});
}

TEST(ResolveMeshContacts, SphereInsideBoxCornerTouchesThreeFacesAndAtEdgeTwo) {
  // The cube's triangles face outwards; the rule does not depend on orientation.
  const TriangleMesh cube = TriangleMesh::from_triangles(unit_cube_triangles());
  const auto corner = active_hits(cube, {0.05, 0.06, 0.07}, kRadius);
  ASSERT_EQ(corner.size(), 3u);
  double sum = 0;
  for (const MeshHit& hit : corner) {
    EXPECT_EQ(hit.closest.feature, MeshFeature::face);
    sum += hit.distance;
  }
  EXPECT_NEAR(sum, 0.05 + 0.06 + 0.07, 1e-12);

  const auto edge = active_hits(cube, {0.5, 0.06, 0.07}, kRadius);
  ASSERT_EQ(edge.size(), 2u);
  EXPECT_NEAR(edge[0].distance + edge[1].distance, 0.06 + 0.07, 1e-12);
}

// Two strips meeting along x = 1: z = 0 for x < 1 and rising at angle theta for x > 1.
TriangleMesh crease_mesh(double theta) {
  TriangleList strips = triangles_of(make_rectangle_mesh(0, 1, 0, 1, 0, 1, 1));
  const TriangleList up = mapped(make_rectangle_mesh(1, 2, 0, 1, 0, 1, 1), [&](double x, double y) {
    return Vec3{1 + (x - 1) * std::cos(theta), y, (x - 1) * std::sin(theta)};
  });
  strips.insert(strips.end(), up.begin(), up.end());
  return TriangleMesh::from_triangles(strips);
}

TEST(ResolveMeshContacts, ConcaveCreaseCountsTwiceUnlessFlatterThanTolerance) {
  // The centre sits 0.5 h theta before the crease, where both faces' closest points are
  // inside the faces, so each face really is touched.
  for (const double theta : {0.3, 0.1, 0.01}) {
    const double h = 0.09;
    const Vec3 centre{1 - 0.5 * h * theta, 0.5, h};
    const auto active = active_hits(crease_mesh(theta), centre, kRadius);
    ASSERT_EQ(active.size(), 2u) << "theta " << theta;
    for (const MeshHit& hit : active) EXPECT_EQ(hit.closest.feature, MeshFeature::face);
  }
  // A crease of 1 mrad puts the second point only ~ h theta^2 / 2 = 4.5e-8 in front of the
  // first plane, below 1e-5 R: it counts as flat (...but only the nearer one counts).
  const double theta = 1e-3, h = 0.09;
  const TriangleMesh mesh = crease_mesh(theta);
  const Vec3 centre{1 - 0.5 * h * theta, 0.5, h};
  const auto hits = hits_for(mesh, centre, kRadius);
  ASSERT_EQ(in_contact_count(hits, kRadius), 2);  // both faces are touched...
  for (const MeshHit& hit : hits) {
    if (hit.distance < kRadius) {
      EXPECT_EQ(hit.closest.feature, MeshFeature::face);
    }
  }
  const auto active = active_hits(mesh, centre, kRadius);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(active[0].closest.feature, MeshFeature::face);
}

// Roof with a ridge along y at x = 0.5, z = 0.5: slopes z = x and z = 1 - x.
TriangleMesh roof_mesh() {
  TriangleList roof = mapped(make_rectangle_mesh(0, 0.5, 0, 1, 0, 1, 2), [](double x, double y) {
    return Vec3{x, y, x};
  });
  const TriangleList right =
      mapped(make_rectangle_mesh(0.5, 1, 0, 1, 0, 1, 2), [](double x, double y) {
        return Vec3{x, y, 1 - x};
      });
  roof.insert(roof.end(), right.begin(), right.end());
  return TriangleMesh::from_triangles(roof);
}

TEST(ResolveMeshContacts, SphereOnConvexRidgeGivesOneEdgeContact) {
  const TriangleMesh mesh = roof_mesh();
  for (const Vec3& centre : {Vec3{0.5, 0.3, 0.59}, Vec3{0.52, 0.3, 0.58}}) {
    const auto hits = hits_for(mesh, centre, kRadius);
    const auto active = active_hits(mesh, centre, kRadius);
    EXPECT_GE(in_contact_count(hits, kRadius), 2);
    ASSERT_EQ(active.size(), 1u);
    EXPECT_EQ(active[0].closest.feature, MeshFeature::edge);
    expect_near(mesh.vertex(active[0].closest.a) + mesh.vertex(active[0].closest.b),
                {1.0, 0.5, 1.0});  // the ridge edge from y = 0 to y = 0.5
    expect_near(active[0].closest.point, {0.5, 0.3, 0.5});
  }
}

TEST(ResolveMeshContacts, SphereOverSlopeNearRidgeGivesOneFaceContact) {
  // Over the left slope (normal (-1, 0, 1)/sqrt 2), 0.01 from the ridge along the slope.
  const TriangleMesh mesh = roof_mesh();
  const double s = 1 / std::sqrt(2.0), h = 0.08;
  const Vec3 foot{0.5 - 0.01 * s, 0.3, 0.5 - 0.01 * s};
  const Vec3 centre = foot + Vec3{-s, 0, s} * h;
  const auto hits = hits_for(mesh, centre, kRadius);
  EXPECT_GE(in_contact_count(hits, kRadius), 2);  // the right slope, through the ridge
  const auto active = active_hits(mesh, centre, kRadius);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(active[0].closest.feature, MeshFeature::face);
  expect_near(active[0].closest.point, foot);
  EXPECT_NEAR(active[0].distance, h, 1e-12);
}

TEST(ResolveMeshContacts, SphereOnConvexCubeEdgeAndCornerGivesOneContact) {
  const TriangleMesh cube = TriangleMesh::from_triangles(unit_cube_triangles());
  const double d = 0.05;
  const auto on_edge = active_hits(cube, {1 + d, 0.6, 1 + d}, kRadius);
  ASSERT_EQ(on_edge.size(), 1u);
  EXPECT_EQ(on_edge[0].closest.feature, MeshFeature::edge);
  expect_near(on_edge[0].closest.point, {1, 0.6, 1});

  const auto on_corner = active_hits(cube, {1 + d, 1 + d, 1 + d}, kRadius);
  ASSERT_EQ(on_corner.size(), 1u);
  EXPECT_EQ(on_corner[0].closest.feature, MeshFeature::vertex);
  expect_near(on_corner[0].closest.point, {1, 1, 1});
}

// Around a convex body every position in reach gives exactly one contact, at the true
// nearest point: random centres outside the unit cube, within 0.1 of it.
TEST(ResolveMeshContacts, RandomCentresOutsideCubeGiveOneContactAtNearestPoint) {
  const TriangleMesh cube = TriangleMesh::from_triangles(unit_cube_triangles());
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> coordinate(-0.1, 1.1);
  int checked = 0;
  while (checked < 3000) {
    const Vec3 centre{coordinate(random), coordinate(random), coordinate(random)};
    const Vec3 nearest{std::clamp(centre.x, 0.0, 1.0), std::clamp(centre.y, 0.0, 1.0),
                       std::clamp(centre.z, 0.0, 1.0)};
    const double distance = norm(centre - nearest);
    if (!(distance > 1e-6 && distance < 0.099)) continue;  // outside and in reach
    const auto active = active_hits(cube, centre, kRadius);
    ASSERT_EQ(active.size(), 1u) << centre.x << ", " << centre.y << ", " << centre.z;
    expect_near(active[0].closest.point, nearest, 1e-12);
    ++checked;
  }
}

TEST(ResolveMeshContacts, TubeInsideGivesOneContactOnFacetAndTwoAtConcaveSeam) {
  const int segments = 16;
  const double r = 0.05, R = 0.01;
  const TriangleMesh tube = make_tube_mesh(r, 0, 0.2, segments);
  const double half = std::numbers::pi / segments;
  // Against the middle of facet 0 (between angles 0 and 2 half), 0.5 mm of overlap.
  const double apothem = r * std::cos(half);
  const Vec3 mid{(apothem - R + 5e-4) * std::cos(half), (apothem - R + 5e-4) * std::sin(half), 0.1};
  const auto facet = active_hits(tube, mid, R);
  ASSERT_EQ(facet.size(), 1u);
  EXPECT_NEAR(facet[0].distance, R - 5e-4, 1e-12);
  // Against the seam at angle 0, close enough to touch both facets meeting there.
  const Vec3 seam{r - 0.9 * R, 0, 0.1};
  const auto both = active_hits(tube, seam, R);
  ASSERT_EQ(both.size(), 2u);
  for (const MeshHit& hit : both) EXPECT_EQ(hit.closest.feature, MeshFeature::face);
  EXPECT_NEAR(both[0].distance, both[1].distance, 1e-12);  // symmetric about the seam
}

TEST(ResolveMeshContacts, CentreOnTheSurfaceUsesTheFacetNormal) {
  const auto active = active_hits(floor_mesh(), {0.3, 0.2, 0.0}, kRadius);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_NEAR(active[0].distance, 0.0, 1e-15);
  const auto on_vertex = active_hits(floor_mesh(), {0.5, 0.5, 0.0}, kRadius);
  ASSERT_EQ(on_vertex.size(), 1u);
  EXPECT_EQ(on_vertex[0].closest.feature, MeshFeature::vertex);
}

// Hand-made hits on a flat mesh, all at the same distance with the same closest point.
class HandMadeHits : public ::testing::Test {
 protected:
  const TriangleMesh mesh = floor_mesh();
  const Vec3 centre{0.5, 0.5, 0.05};
  MeshHit hit(int triangle, MeshFeature feature, int a, int b = -1, double distance = 0.05) {
    MeshHit h;
    h.triangle = triangle;
    h.closest = {Vec3{0.5, 0.5, 0}, feature, a, b};
    h.distance = distance;
    h.active = true;  // stale flags must be cleared
    return h;
  }
  std::vector<bool> resolve(std::vector<MeshHit> hits) {
    resolve_mesh_contacts(mesh, hits, centre, kRadius);
    std::vector<bool> active;
    for (const MeshHit& h : hits) active.push_back(h.active);
    return active;
  }
};

TEST_F(HandMadeHits, IdenticalFeaturesCountOnceAndTiesGoToTheLowestTriangle) {
  EXPECT_EQ(resolve({hit(5, MeshFeature::vertex, 4), hit(2, MeshFeature::vertex, 4),
                     hit(3, MeshFeature::vertex, 4)}),
            (std::vector<bool>{false, true, false}));
  EXPECT_EQ(resolve({hit(6, MeshFeature::edge, 1, 4), hit(1, MeshFeature::edge, 1, 4)}),
            (std::vector<bool>{false, true}));
}

TEST_F(HandMadeHits, TiesGoFaceBeforeEdgeBeforeVertex) {
  EXPECT_EQ(resolve({hit(0, MeshFeature::vertex, 4), hit(7, MeshFeature::edge, 1, 4),
                     hit(7, MeshFeature::face, 7)}),
            (std::vector<bool>{false, false, true}));
  EXPECT_EQ(resolve({hit(0, MeshFeature::vertex, 4), hit(7, MeshFeature::edge, 1, 4)}),
            (std::vector<bool>{false, true}));
}

TEST_F(HandMadeHits, NearestWinsAndOnlyDistancesBelowTheRadiusCount) {
  // A farther hit at the same point is on the nearer one's tangent plane.
  EXPECT_EQ(resolve({hit(0, MeshFeature::face, 0, -1, 0.06), hit(3, MeshFeature::face, 3)}),
            (std::vector<bool>{false, true}));
  EXPECT_EQ(resolve({hit(0, MeshFeature::face, 0, -1, kRadius),
                     hit(1, MeshFeature::face, 1, -1, std::nan(""))}),
            (std::vector<bool>{false, false}));
  EXPECT_TRUE(resolve({}).empty());
}

// The outcome depends on the hits, not on the order the caller lists them in, and the
// caller's order is kept (it pairs hits with contact histories).
TEST(ResolveMeshContacts, ResultDoesNotDependOnHitOrderAndOrderIsKept) {
  const TriangleMesh cube = TriangleMesh::from_triangles(unit_cube_triangles());
  const TriangleMesh corner = concave_corner_mesh();
  struct Scene {
    const TriangleMesh* mesh;
    Vec3 centre;
  };
  std::mt19937 random(7);
  for (const Scene& scene :
       {Scene{&floor_mesh(), {0.52, 0.51, 0.09}}, Scene{&floor_mesh(), {0.5, 0.5, 0.05}},
        Scene{&corner, {0.06, 0.5, 0.06}}, Scene{&cube, {0.05, 0.06, 0.07}},
        Scene{&cube, {1.05, 1.05, 0.5}}}) {
    std::vector<MeshHit> hits = hits_for(*scene.mesh, scene.centre, kRadius);
    resolve_mesh_contacts(*scene.mesh, hits, scene.centre, kRadius);
    std::vector<int> expected;
    for (const MeshHit& h : hits)
      if (h.active) expected.push_back(h.triangle);
    ASSERT_FALSE(expected.empty());
    for (int trial = 0; trial < 20; ++trial) {
      std::shuffle(hits.begin(), hits.end(), random);
      std::vector<int> order;
      for (const MeshHit& h : hits) order.push_back(h.triangle);
      resolve_mesh_contacts(*scene.mesh, hits, scene.centre, kRadius);
      std::vector<int> kept, order_after;
      for (const MeshHit& h : hits) {
        order_after.push_back(h.triangle);
        if (h.active) kept.push_back(h.triangle);
      }
      EXPECT_EQ(order_after, order);
      std::sort(kept.begin(), kept.end());
      EXPECT_EQ(kept, expected);
    }
  }
}

TEST(GeneratedMeshes, TubeHasVerticesOnRadiusAndInwardNormals) {
  const double r = 0.05;
  const int segments = 24;
  const TriangleMesh tube = make_tube_mesh(r, 0.1, 0.4, segments);
  EXPECT_EQ(tube.triangle_count(), 2 * segments);
  EXPECT_EQ(tube.vertex_count(), 2 * segments);
  for (int v = 0; v < tube.vertex_count(); ++v) {
    const Vec3& p = tube.vertex(v);
    EXPECT_NEAR(std::hypot(p.x, p.y), r, 1e-15);
    EXPECT_TRUE(p.z == 0.1 || p.z == 0.4);
  }
  expect_near(tube.bbox_min(), {-r, -r, 0.1}, 1e-15);
  expect_near(tube.bbox_max(), {r, r, 0.4}, 1e-15);
  for (int t = 0; t < tube.triangle_count(); ++t) {
    const auto& ids = tube.triangle(t);
    const Vec3 centroid =
        (tube.vertex(ids[0]) + tube.vertex(ids[1]) + tube.vertex(ids[2])) * (1.0 / 3.0);
    const Vec3 towards_axis{-centroid.x, -centroid.y, 0};
    EXPECT_GT(dot(unit_normal(tube, t), towards_axis), 0.99 * norm(towards_axis));
  }
  // A particle on the axis sees the facet middles at r cos(pi / segments).
  const Vec3 centre{0, 0, 0.25};
  double nearest = 1e9;
  for (int t = 0; t < tube.triangle_count(); ++t) {
    nearest = std::min(nearest, norm(tube.closest_point(t, centre).point - centre));
  }
  EXPECT_NEAR(nearest, r * std::cos(std::numbers::pi / segments), 1e-12);
}

TEST(GeneratedMeshes, RectangleCountsBoundsAndUpwardNormals) {
  const TriangleMesh rect = make_rectangle_mesh(-0.3, 0.7, 0.1, 0.4, 0.2, 5, 3);
  EXPECT_EQ(rect.triangle_count(), 2 * 5 * 3);
  EXPECT_EQ(rect.vertex_count(), 6 * 4);
  EXPECT_TRUE(same(rect.bbox_min(), {-0.3, 0.1, 0.2}));
  EXPECT_TRUE(same(rect.bbox_max(), {0.7, 0.4, 0.2}));
  for (int t = 0; t < rect.triangle_count(); ++t) {
    expect_near(unit_normal(rect, t), {0, 0, 1});
  }
}

TEST(GeneratedMeshes, RejectBadArguments) {
  EXPECT_THROW(make_tube_mesh(0, 0, 1, 8), InputError);
  EXPECT_THROW(make_tube_mesh(1, 1, 1, 8), InputError);
  EXPECT_THROW(make_tube_mesh(1, 0, 1, 2), InputError);
  EXPECT_THROW(make_rectangle_mesh(1, 0, 0, 1, 0, 1, 1), InputError);
  EXPECT_THROW(make_rectangle_mesh(0, 1, 0, 1, 0, 0, 1), InputError);
}

}  // namespace
}  // namespace repose
