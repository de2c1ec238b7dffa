// VTK XML PolyData and collection writing (ASCII: readable, diffable, no base64 needed).
#include "io/vtk_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "dem/world.hpp"
#include "io/atomic_file.hpp"
#include "io/number_text.hpp"
#include "io/wall_surfaces.hpp"

namespace repose {
namespace {

// Values of one DataArray, six to a line to keep lines short in a text editor.
template <class Get>
void data_array(std::string& s, const char* type, const char* name, int components, int count,
                Get get) {
  s += "        <DataArray type=\"";
  s += type;
  s += "\"";
  if (name) {
    s += " Name=\"";
    s += name;
    s += "\"";
  }
  if (components > 1) {
    s += " NumberOfComponents=\"";
    append_number(s, components);
    s += "\"";
  }
  s += " format=\"ascii\">\n";
  for (int i = 0; i < count; ++i) {
    s += (i % 6 == 0) ? "          " : " ";
    get(s, i);
    if (i % 6 == 5 || i == count - 1) s += "\n";
  }
  s += "        </DataArray>\n";
}

void put_vec(std::string& s, const Vec3& v) {
  append_number(s, v.x);
  s += ' ';
  append_number(s, v.y);
  s += ' ';
  append_number(s, v.z);
}

std::string header(int points, int verts, int polys) {
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <PolyData>\n"
      "    <Piece NumberOfPoints=\"";
  append_number(s, points);
  s += "\" NumberOfVerts=\"";
  append_number(s, verts);
  s += "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"";
  append_number(s, polys);
  s += "\">\n";
  return s;
}

const char* footer =
    "    </Piece>\n"
    "  </PolyData>\n"
    "</VTKFile>\n";

void points_section(std::string& s, const std::vector<Vec3>& x) {
  s += "      <Points>\n";
  data_array(s, "Float64", "Points", 3, static_cast<int>(x.size()),
             [&](std::string& o, int i) { put_vec(o, x[i]); });
  s += "      </Points>\n";
}

// Connectivity and offsets of cells with `per_cell` points each; VTK's offsets are the end
// of each cell (no leading 0).
template <class Conn>
void cells_section(std::string& s, const char* tag, int cells, int per_cell, Conn conn) {
  s += "      <";
  s += tag;
  s += ">\n";
  data_array(s, "Int32", "connectivity", 1, cells, conn);
  data_array(s, "Int32", "offsets", 1, cells,
             [&](std::string& o, int i) { append_number(o, (i + 1) * per_cell); });
  s += "      </";
  s += tag;
  s += ">\n";
}

std::string xml_escaped(const std::string& in) {
  std::string s;
  for (char c : in) {
    switch (c) {
      case '&':
        s += "&amp;";
        break;
      case '<':
        s += "&lt;";
        break;
      case '>':
        s += "&gt;";
        break;
      case '"':
        s += "&quot;";
        break;
      default:
        s += c;
    }
  }
  return s;
}

// Farthest any particle or non-plane wall reaches from the origin.
double scene_reach(const World& w) {
  double r = 0;
  const Particles& p = w.particles();
  for (int i = 0; i < p.size(); ++i) r = std::max(r, norm(p.position[i]) + p.radius[i]);
  for (int k = 0; k < w.wall_count(); ++k) {
    const Wall& wall = w.wall(k);
    if (std::holds_alternative<PlaneGeometry>(wall.geometry)) continue;
    SurfaceTriangles s;
    append_wall_surface(wall, k, 0.0, s);
    for (const Vec3& x : s.points) r = std::max(r, norm(x));
  }
  return r;
}

}  // namespace

std::string particles_vtp(const Particles& p) {
  const int n = p.size();
  std::string s = header(n, n, 0);
  s += "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  data_array(s, "Float64", "radius", 1, n,
             [&](std::string& o, int i) { append_number(o, p.radius[i]); });
  data_array(s, "Float64", "velocity", 3, n,
             [&](std::string& o, int i) { put_vec(o, p.velocity[i]); });
  data_array(s, "Float64", "omega", 3, n, [&](std::string& o, int i) { put_vec(o, p.omega[i]); });
  data_array(s, "Float64", "speed", 1, n,
             [&](std::string& o, int i) { append_number(o, norm(p.velocity[i])); });
  data_array(s, "Int32", "material", 1, n,
             [&](std::string& o, int i) { append_number(o, p.material[i]); });
  data_array(s, "UInt8", "frozen", 1, n,
             [&](std::string& o, int i) { append_number(o, static_cast<int>(p.frozen[i])); });
  data_array(s, "Int32", "id", 1, n, [&](std::string& o, int i) { append_number(o, p.id[i]); });
  s += "      </PointData>\n";
  points_section(s, p.position);
  cells_section(s, "Verts", n, 1, [&](std::string& o, int i) { append_number(o, i); });
  s += footer;
  return s;
}

std::string walls_vtp(const std::vector<const Wall*>& walls, double plane_half_size) {
  SurfaceTriangles surf;
  for (std::size_t k = 0; k < walls.size(); ++k)
    append_wall_surface(*walls[k], static_cast<int>(k), plane_half_size, surf);
  const int np = static_cast<int>(surf.points.size());
  const int nt = static_cast<int>(surf.triangles.size());
  std::string s = header(np, 0, nt);
  s += "      <CellData Scalars=\"wall\">\n";
  data_array(s, "Int32", "wall", 1, nt,
             [&](std::string& o, int i) { append_number(o, surf.wall[i]); });
  s += "      </CellData>\n";
  points_section(s, surf.points);
  cells_section(s, "Polys", nt, 3, [&](std::string& o, int i) {
    const auto& t = surf.triangles[i];
    append_number(o, t[0]);
    o += ' ';
    append_number(o, t[1]);
    o += ' ';
    append_number(o, t[2]);
  });
  s += footer;
  return s;
}

std::string walls_vtp(const World& w, double plane_half_size) {
  std::vector<const Wall*> walls;
  for (int k = 0; k < w.wall_count(); ++k) walls.push_back(&w.wall(k));
  return walls_vtp(walls, plane_half_size);
}

double auto_plane_half_size(const World& w) {
  // 10 % margin, at least 1 cm; then the next of 1, 2, 5 x 10^k.
  const double want = std::max(1.1 * scene_reach(w), 0.01);
  const double decade = std::pow(10.0, std::floor(std::log10(want)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= want) return m * decade;
  return 10.0 * decade;
}

PvdSeries::PvdSeries(std::string dir, std::string stem)
    : dir_(std::move(dir)), stem_(std::move(stem)) {}

std::string PvdSeries::path() const {
  return (std::filesystem::path(dir_) / (stem_ + ".pvd")).string();
}

void PvdSeries::add(double time, const std::string& file_name_relative_to_dir, int part) {
  entries_.push_back({time, file_name_relative_to_dir, part});
  write_file_atomically(path(), xml());
}

std::string PvdSeries::xml() const {
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const Entry& e : entries_) {
    s += "    <DataSet timestep=\"";
    append_number(s, e.time);
    s += "\" group=\"\" part=\"";
    append_number(s, e.part);
    s += "\" file=\"";
    s += xml_escaped(e.file);
    s += "\"/>\n";
  }
  s += "  </Collection>\n</VTKFile>\n";
  return s;
}

namespace {

// `file` as the series will list it: relative to the series' directory (generic '/' form,
// which ParaView reads on every platform).
std::string relative_to(const std::filesystem::path& file, const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path a = fs::absolute(file).lexically_normal();
  const fs::path b = fs::absolute(dir.empty() ? fs::path(".") : fs::path(dir)).lexically_normal();
  const fs::path r = a.lexically_relative(b);
  return (r.empty() ? a : r).generic_string();
}

std::string frame_name(const char* stem, int frame_index) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s_%05d.vtp", stem, frame_index);
  return buf;
}

}  // namespace

void write_frame(const World& w, const std::string& dir, int frame_index, PvdSeries& particles,
                 PvdSeries& walls, double plane_half_size) {
  const double half = plane_half_size > 0 ? plane_half_size : auto_plane_half_size(w);
  const std::filesystem::path d(dir);
  const std::filesystem::path pf = d / frame_name("particles", frame_index);
  const std::filesystem::path wf = d / frame_name("walls", frame_index);
  write_file_atomically(pf.string(), particles_vtp(w.particles()));
  write_file_atomically(wf.string(), walls_vtp(w, half));
  // The frames are complete before a series names them: a viewer never sees a missing file.
  particles.add(w.time(), relative_to(pf, particles.dir()));
  walls.add(w.time(), relative_to(wf, walls.dir()));
}

}  // namespace repose
