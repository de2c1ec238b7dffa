// ParaView output: the .vtp text is well-formed XML whose declared counts match its arrays,
// particle data reads back exactly, walls are triangulated where they are (displaced, at the
// shell's radii), and the .pvd collections list the frames in order with their times.
#include "io/vtk_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "dem/world.hpp"
#include "io/wall_surfaces.hpp"
#include "study/study_data.hpp"

namespace repose {
namespace {

namespace fs = std::filesystem;

// A minimal XML reader, enough to check the structure of what we write: elements with
// attributes and text, <?...?> skipped, every opening tag closed by the matching name.
struct Node {
  std::string name;
  std::map<std::string, std::string> attr;
  std::string text;
  std::vector<std::unique_ptr<Node>> children;

  const Node* child(const std::string& n) const {
    for (const auto& c : children)
      if (c->name == n) return c.get();
    return nullptr;
  }
  std::vector<const Node*> all(const std::string& n) const {
    std::vector<const Node*> out;
    for (const auto& c : children)
      if (c->name == n) out.push_back(c.get());
    return out;
  }
  const Node* array(const std::string& n) const {
    for (const auto& c : children)
      if (c->name == "DataArray" && c->attr.count("Name") && c->attr.at("Name") == n)
        return c.get();
    return nullptr;
  }
};

// Throws std::runtime_error on malformed input; returns the root element.
std::unique_ptr<Node> parse_xml(const std::string& s) {
  auto fail = [](const std::string& why) { throw std::runtime_error("bad XML: " + why); };
  auto root = std::make_unique<Node>();  // a document node holding the root element
  std::vector<Node*> stack{root.get()};
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] != '<') {
      const std::size_t j = s.find('<', i);
      stack.back()->text += s.substr(i, j - i);
      if (j == std::string::npos) break;
      i = j;
      continue;
    }
    const std::size_t close = s.find('>', i);
    if (close == std::string::npos) fail("unterminated tag");
    std::string tag = s.substr(i + 1, close - i - 1);
    i = close + 1;
    if (tag.starts_with("?")) {
      if (!tag.ends_with("?")) fail("bad declaration");
      continue;
    }
    if (tag.starts_with("/")) {
      if (stack.size() < 2 || stack.back()->name != tag.substr(1)) fail("mismatched </" + tag);
      stack.pop_back();
      continue;
    }
    const bool self_closing = tag.ends_with("/");
    if (self_closing) tag.pop_back();
    auto node = std::make_unique<Node>();
    std::istringstream in(tag);
    in >> node->name;
    if (node->name.empty()) fail("empty tag");
    std::string rest;
    std::getline(in, rest);
    std::size_t k = 0;
    while (true) {
      const std::size_t eq = rest.find('=', k);
      if (eq == std::string::npos) break;
      const std::string key = rest.substr(k, eq - k);
      const std::string trimmed = key.substr(key.find_first_not_of(' '));
      if (eq + 1 >= rest.size() || rest[eq + 1] != '"') fail("unquoted attribute");
      const std::size_t end = rest.find('"', eq + 2);
      if (end == std::string::npos) fail("unterminated attribute");
      if (node->attr.count(trimmed)) fail("duplicate attribute " + trimmed);
      node->attr[trimmed] = rest.substr(eq + 2, end - eq - 2);
      k = end + 1;
    }
    if (rest.find_first_not_of(' ', k) != std::string::npos) fail("junk in <" + tag);
    Node* raw = node.get();
    stack.back()->children.push_back(std::move(node));
    if (!self_closing) stack.push_back(raw);
  }
  if (stack.size() != 1) fail("unclosed <" + stack.back()->name + ">");
  if (root->children.size() != 1) fail("not exactly one root element");
  return std::move(root->children.front());
}

std::vector<double> numbers(const Node* a) {
  std::vector<double> v;
  if (!a) return v;
  std::istringstream in(a->text);
  for (double x; in >> x;) v.push_back(x);
  return v;
}

int count_attr(const Node* n, const std::string& key) {
  return std::stoi(n->attr.at(key));
}

const Node* piece_of(const Node& root) {
  EXPECT_EQ(root.name, "VTKFile");
  EXPECT_EQ(root.attr.at("type"), "PolyData");
  const Node* poly = root.child("PolyData");
  return poly ? poly->child("Piece") : nullptr;
}

// Checks the cell section `tag` of a piece: `cells` cells of `per_cell` points each, ids in
// range; returns the connectivity.
std::vector<double> check_cells(const Node* piece, const std::string& tag, int cells, int per_cell,
                                int points) {
  const Node* sec = piece->child(tag);
  EXPECT_NE(sec, nullptr) << tag;
  if (!sec) return {};
  const auto conn = numbers(sec->array("connectivity"));
  const auto offs = numbers(sec->array("offsets"));
  EXPECT_EQ(conn.size(), static_cast<std::size_t>(cells * per_cell)) << tag;
  EXPECT_EQ(offs.size(), static_cast<std::size_t>(cells)) << tag;
  for (std::size_t c = 0; c < offs.size(); ++c) EXPECT_EQ(offs[c], (c + 1.0) * per_cell);
  for (double id : conn) {
    EXPECT_GE(id, 0);
    EXPECT_LT(id, points);
  }
  return conn;
}

struct Scene {
  World world{study::table(), WorldSettings{}};
  int plane, cylinder, cone, mesh;
  Vec3 plane_shift{0.01, -0.02, 0.03}, cylinder_shift{0.004, 0.005, 0.25};
  Vec3 mesh_shift{0, 0, -0.5};

  Scene() {
    const int steel = world.materials().id("steel");
    const int pellet = world.materials().id("pellet");
    Particles& p = world.particles();
    p.add({0.1234567890123, -0.2, 0.05}, 0.005, study::pellet().density, pellet, false, {1, 2, -3},
          {4, 5, 6});
    p.add({1e-7, 3.0 / 7.0, 0.1}, 0.004, study::pellet().density, pellet);
    p.add({-0.03, 0.02, 0.0125}, 0.006, study::pellet().density, pellet, true);
    plane = world.add_wall(make_plane_wall("base", steel, {3, 4, -0.1}, {0, 0, 1}));
    world.wall(plane).displacement = plane_shift;
    cylinder = world.add_wall(
        make_shell_wall("cylinder", steel, ShellGeometry::cylinder(0.1, 0.2, 0.2, 0.0, 0.3, 0.01)));
    world.wall(cylinder).displacement = cylinder_shift;
    cone = world.add_wall(
        make_shell_wall("funnel", steel, ShellGeometry::frustum(0, 0, 0.05, 0.3, 0.4, 0.6, 0.004)));
    mesh = world.add_wall(make_mesh_wall(
        "ramp", steel,
        TriangleMesh::from_triangles({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0.5}},
                                      {Vec3{0, 0, 0}, Vec3{1, 1, 0.5}, Vec3{0, 1, 0.5}}})));
    world.wall(mesh).displacement = mesh_shift;
  }
};

TEST(VtkWriter, ParticlesAreWellFormedAndReadBackExactly) {
  Scene sc;
  const Particles& p = sc.world.particles();
  const auto root = parse_xml(particles_vtp(p));
  const Node* piece = piece_of(*root);
  ASSERT_NE(piece, nullptr);
  const int n = p.size();
  EXPECT_EQ(count_attr(piece, "NumberOfPoints"), n);
  EXPECT_EQ(count_attr(piece, "NumberOfVerts"), n);
  EXPECT_EQ(count_attr(piece, "NumberOfPolys"), 0);
  check_cells(piece, "Verts", n, 1, n);

  const auto x = numbers(piece->child("Points")->child("DataArray"));
  ASSERT_EQ(x.size(), 3u * n);
  for (int i = 0; i < n; ++i) {
    const Vec3& e = p.position[i];
    const double scale = std::max(norm(e), 1e-300);
    EXPECT_LE(norm(Vec3{x[3 * i], x[3 * i + 1], x[3 * i + 2]} - e), 1e-9 * scale) << i;
  }

  const Node* pd = piece->child("PointData");
  ASSERT_NE(pd, nullptr);
  const std::map<std::string, int> components{{"radius", 1}, {"velocity", 3}, {"omega", 3},
                                              {"speed", 1},  {"material", 1}, {"frozen", 1},
                                              {"id", 1}};
  for (const auto& [name, comp] : components) {
    const Node* a = pd->array(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(numbers(a).size(), static_cast<std::size_t>(comp * n)) << name;
    EXPECT_EQ(a->attr.count("NumberOfComponents") ? std::stoi(a->attr.at("NumberOfComponents")) : 1,
              comp)
        << name;
  }
  EXPECT_EQ(pd->array("radius")->attr.at("type"), "Float64");
  EXPECT_EQ(pd->array("material")->attr.at("type"), "Int32");
  EXPECT_EQ(pd->array("frozen")->attr.at("type"), "UInt8");
  EXPECT_EQ(pd->array("id")->attr.at("type"), "Int32");
  EXPECT_EQ(numbers(pd->array("radius"))[1], p.radius[1]);
  EXPECT_EQ(numbers(pd->array("omega"))[2], 6.0);
  EXPECT_NEAR(numbers(pd->array("speed"))[0], std::sqrt(14.0), 1e-12);
  EXPECT_EQ(numbers(pd->array("frozen")), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(numbers(pd->array("id")), (std::vector<double>{0, 1, 2}));
}

TEST(VtkWriter, EmptyParticleSetIsStillValid) {
  const auto root = parse_xml(particles_vtp(Particles{}));
  const Node* piece = piece_of(*root);
  ASSERT_NE(piece, nullptr);
  EXPECT_EQ(count_attr(piece, "NumberOfPoints"), 0);
}

struct WallsFile {
  std::unique_ptr<Node> root;
  std::vector<double> x, conn, wall;
  int points = 0;
};

WallsFile read_walls(const std::string& text) {
  WallsFile f;
  f.root = parse_xml(text);
  const Node* piece = piece_of(*f.root);
  EXPECT_NE(piece, nullptr);
  if (!piece) return f;
  f.points = count_attr(piece, "NumberOfPoints");
  const int polys = count_attr(piece, "NumberOfPolys");
  EXPECT_EQ(count_attr(piece, "NumberOfVerts"), 0);
  f.x = numbers(piece->child("Points")->child("DataArray"));
  EXPECT_EQ(f.x.size(), 3u * f.points);
  f.conn = check_cells(piece, "Polys", polys, 3, f.points);
  f.wall = numbers(piece->child("CellData")->array("wall"));
  EXPECT_EQ(f.wall.size(), static_cast<std::size_t>(polys));
  return f;
}

// Distinct points used by the triangles of wall `w`.
std::vector<Vec3> wall_points(const WallsFile& f, int w) {
  std::vector<char> used(f.points, 0);
  for (std::size_t t = 0; t < f.wall.size(); ++t)
    if (f.wall[t] == w)
      for (int k = 0; k < 3; ++k) used[static_cast<int>(f.conn[3 * t + k])] = 1;
  std::vector<Vec3> out;
  for (int i = 0; i < f.points; ++i)
    if (used[i]) out.push_back({f.x[3 * i], f.x[3 * i + 1], f.x[3 * i + 2]});
  return out;
}

int triangles_of(const WallsFile& f, int w) {
  int n = 0;
  for (double v : f.wall) n += v == w;
  return n;
}

TEST(VtkWriter, WallsAreTriangulatedWhereTheyAre) {
  Scene sc;
  const double half = 0.75;
  const WallsFile f = read_walls(walls_vtp(sc.world, half));
  ASSERT_FALSE(f.x.empty());

  // Plane: a square centred on (0, 0, -0.1), moved by its displacement.
  EXPECT_EQ(triangles_of(f, sc.plane), 2);
  const auto plane = wall_points(f, sc.plane);
  ASSERT_EQ(plane.size(), 4u);
  Vec3 centre;
  for (const Vec3& q : plane) {
    centre += 0.25 * q;
    EXPECT_NEAR(q.z, -0.1 + sc.plane_shift.z, 1e-12);
    EXPECT_NEAR(std::max(std::abs(q.x - sc.plane_shift.x), std::abs(q.y - sc.plane_shift.y)), half,
                1e-12);
  }
  EXPECT_NEAR(norm(centre - (Vec3{0, 0, -0.1} + sc.plane_shift)), 0, 1e-12);

  // Cylinder: inner radius 0.1, outer 0.11 about the displaced axis, from z 0 to 0.3.
  const int segs = kShellSegments;
  EXPECT_EQ(triangles_of(f, sc.cylinder), 4 * 2 * segs);
  const auto cyl = wall_points(f, sc.cylinder);
  ASSERT_EQ(cyl.size(), 4u * segs);
  int inner = 0, outer = 0;
  for (const Vec3& q : cyl) {
    const Vec3 d = q - sc.cylinder_shift;
    const double r = std::hypot(d.x - 0.1, d.y - 0.2);
    inner += std::abs(r - 0.1) < 1e-12;
    outer += std::abs(r - 0.11) < 1e-12;
    EXPECT_TRUE(std::abs(d.z) < 1e-12 || std::abs(d.z - 0.3) < 1e-12) << d.z;
  }
  EXPECT_EQ(inner, 2 * segs);
  EXPECT_EQ(outer, 2 * segs);

  // Cone: every point is a corner of the mid-surface segment's rectangle in the meridian
  // plane, h off it on either side and h beyond either end.
  const ShellGeometry g = ShellGeometry::frustum(0, 0, 0.05, 0.3, 0.4, 0.6, 0.004);
  const auto cone = wall_points(f, sc.cone);
  ASSERT_EQ(cone.size(), 4u * segs);
  for (const Vec3& q : cone) {
    const double r = std::hypot(q.x, q.y);
    const double sr = g.r1 - g.r0, sz = g.z1 - g.z0, l = std::hypot(sr, sz);
    const double along = ((r - g.r0) * sr + (q.z - g.z0) * sz) / l;
    const double across = ((r - g.r0) * sz - (q.z - g.z0) * sr) / l;
    const double h = g.half_thickness;
    EXPECT_TRUE(std::abs(along + h) < 1e-12 || std::abs(along - l - h) < 1e-12) << along;
    EXPECT_NEAR(std::abs(across), g.half_thickness, 1e-12);
  }

  // Mesh: its two triangles, shifted.
  EXPECT_EQ(triangles_of(f, sc.mesh), 2);
  const auto mesh = wall_points(f, sc.mesh);
  ASSERT_EQ(mesh.size(), 4u);
  for (const Vec3& q : mesh) EXPECT_NEAR(q.z, -0.5 + 0.5 * q.y, 1e-12);
}

TEST(VtkWriter, ShellTrianglesFaceOutOfTheMaterial) {
  // Normals of the inner face point towards the axis, of the outer face away from it.
  Wall w = make_shell_wall("c", 0, ShellGeometry::cylinder(0, 0, 0.2, 0, 0.3, 0.01));
  SurfaceTriangles s;
  append_wall_surface(w, 0, 1.0, s);
  for (const auto& t : s.triangles) {
    const Vec3 a = s.points[t[0]], b = s.points[t[1]], c = s.points[t[2]];
    const Vec3 n = cross(b - a, c - a);
    const Vec3 m = (1.0 / 3.0) * (a + b + c);
    const double r = std::hypot(m.x, m.y);
    const double radial = (n.x * m.x + n.y * m.y) / r;
    if (std::abs(m.z) < 1e-12)
      EXPECT_LT(n.z, 0);  // bottom rim faces down
    else if (std::abs(m.z - 0.3) < 1e-12)
      EXPECT_GT(n.z, 0);  // top rim faces up
    else if (r < 0.105)
      EXPECT_LT(radial, 0);  // inner face
    else
      EXPECT_GT(radial, 0);  // outer face
  }
}

TEST(VtkWriter, PlanePatchFollowsItsNormal) {
  const Vec3 n = Vec3{1, -2, 0.5} * (1.0 / norm(Vec3{1, -2, 0.5}));
  const auto [t1, t2] = plane_tangents(n);
  EXPECT_NEAR(norm(t1), 1, 1e-14);
  EXPECT_NEAR(norm(t2), 1, 1e-14);
  EXPECT_NEAR(dot(t1, n), 0, 1e-14);
  EXPECT_NEAR(norm(cross(t1, t2) - n), 0, 1e-14);
  Wall w = make_plane_wall("p", 0, Vec3{2, 0, 0}, n);
  SurfaceTriangles s;
  append_wall_surface(w, 0, 0.5, s);
  for (const auto& t : s.triangles) {
    const Vec3 c = cross(s.points[t[1]] - s.points[t[0]], s.points[t[2]] - s.points[t[0]]);
    EXPECT_GT(dot(c, n), 0);  // wound towards the particle side
  }
  for (const Vec3& q : s.points) EXPECT_NEAR(dot(q - Vec3{2, 0, 0}, n), 0, 1e-14);
}

struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("repose_vtk_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(VtkWriter, FramesAreListedInOrderInTheirSeries) {
  TempDir tmp;
  Scene sc;
  const std::string dir = tmp.path.string();
  PvdSeries particles(dir, "particles"), walls(dir, "walls");
  std::vector<double> times;
  for (int frame = 0; frame < 3; ++frame) {
    if (frame > 0) sc.world.run(5);
    times.push_back(sc.world.time());
    write_frame(sc.world, dir, frame, particles, walls);
  }
  EXPECT_GT(times[2], times[1]);
  for (const char* stem : {"particles", "walls"}) {
    const auto root = parse_xml(slurp(tmp.path / (std::string(stem) + ".pvd")));
    EXPECT_EQ(root->attr.at("type"), "Collection");
    const Node* coll = root->child("Collection");
    ASSERT_NE(coll, nullptr);
    const auto sets = coll->all("DataSet");
    ASSERT_EQ(sets.size(), 3u) << stem;
    for (int k = 0; k < 3; ++k) {
      char name[64];
      std::snprintf(name, sizeof name, "%s_%05d.vtp", stem, k);
      EXPECT_EQ(sets[k]->attr.at("file"), name);
      EXPECT_EQ(std::stod(sets[k]->attr.at("timestep")), times[k]);
      EXPECT_EQ(sets[k]->attr.at("part"), "0");
      ASSERT_TRUE(fs::exists(tmp.path / name)) << name;
      parse_xml(slurp(tmp.path / name));  // each frame file is complete XML
    }
  }
  // No temporary files left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(tmp.path)) files += e.is_regular_file();
  EXPECT_EQ(files, 2 + 6);
}

TEST(VtkWriter, SeriesInAnotherDirectoryListsRelativePaths) {
  TempDir tmp;
  Scene sc;
  PvdSeries particles(tmp.path.string(), "particles"), walls(tmp.path.string(), "walls");
  write_frame(sc.world, (tmp.path / "frames").string(), 7, particles, walls, 2.0);
  ASSERT_EQ(particles.entries().size(), 1u);
  EXPECT_EQ(particles.entries()[0].file, "frames/particles_00007.vtp");
  EXPECT_EQ(walls.entries()[0].file, "frames/walls_00007.vtp");
  EXPECT_TRUE(fs::exists(tmp.path / "frames" / "walls_00007.vtp"));
}

TEST(VtkWriter, FileNamesAreEscapedAndAutoPlaneSizeIsRound) {
  TempDir tmp;
  PvdSeries s(tmp.path.string(), "odd");
  s.add(0.5, "a&b\"<c>.vtp");
  const auto root = parse_xml(s.xml());
  EXPECT_EQ(root->child("Collection")->child("DataSet")->attr.at("file"),
            "a&amp;b&quot;&lt;c&gt;.vtp");
  Scene sc;
  // The shifted ramp reaches |(1, 1, 0)| = 1.41 m; 1.1 x that rounds up to 2.
  EXPECT_EQ(auto_plane_half_size(sc.world), 2.0);
}

}  // namespace
}  // namespace repose
