// Verification of the particle-wall contacts of every wall kind (section 7 of the table):
//  - a pellet resting under gravity on a plane, on the inner and outer faces of a cylinder
//    shell, on the inner face of a cone frustum, on a triangle of a flat mesh and on a facet
//    of a meshed tube carries exactly its weight, at the Hertz static overlap;
//  - thrown at the rounded rims of a cylinder shell, or at a convex edge or corner of a
//    closed box mesh, it bounces straight back like off a plane at the same speed (same
//    restitution, peak force and peak overlap) and never gets through;
//  - rolling and sliding across a finely triangulated flat mesh, it is pushed up by exactly
//    its weight at every step, across edges and vertices alike (one contact, not two).
// Geometry used for the checks (clearances, overlaps) is computed here independently of the
// engine's wall code.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "dem/contact/effective_properties.hpp"
#include "dem/timestep.hpp"
#include "dem/walls/mesh_shapes.hpp"
#include "study/study_data.hpp"
#include "support/record.hpp"
#include "support/rigs.hpp"

namespace repose {
namespace {

using testing::expect_near_recorded;
using testing::quiet_settings;
using testing::table_with;

constexpr double kR = 0.005;           // pellet radius (m)
constexpr double kRestitution = 0.62;  // pellet-steel (study value)
constexpr double kG = 9.81;

MaterialTable pellet_steel() {
  return table_with(study::pellet(), study::steel(),
                    study::find_pair("pellet", "pellet")->coefficients,
                    {kRestitution, study::find_pair("pellet", "steel")->coefficients.mu_s,
                     study::find_pair("pellet", "steel")->coefficients.mu_r});
}
double pellet_mass() {
  return 4.0 / 3.0 * M_PI * kR * kR * kR * study::pellet().density;
}
double e_star() {
  return effective_youngs(study::pellet(), study::steel());
}
// Hertz static overlap under force F: F = 4/3 E* sqrt(R) delta^1.5.
double hertz_static_overlap(double F) {
  return std::pow(3.0 * F / (4.0 * e_star() * std::sqrt(kR)), 2.0 / 3.0);
}
std::string speed_tag(double v) {
  return "v=" + std::to_string(v).substr(0, 3);
}
Vec3 unit(const Vec3& v) {
  return v * (1.0 / norm(v));
}

// Distance in a meridian half-plane from (r, z) to the segment (r0, z0)-(r1, z1).
double segment_distance(double r, double z, double r0, double z0, double r1, double z1) {
  const double sr = r1 - r0, sz = z1 - z0;
  const double t = std::clamp(((r - r0) * sr + (z - z0) * sz) / (sr * sr + sz * sz), 0.0, 1.0);
  return std::hypot(r - (r0 + t * sr), z - (z0 + t * sz));
}
// Distance from a point to the surface of a shell (negative inside the shell's material).
double shell_clearance(const ShellGeometry& g, const Vec3& x) {
  const double r = std::hypot(x.x - g.axis_x, x.y - g.axis_y);
  return segment_distance(r, x.z, g.r0, g.z0, g.r1, g.z1) - g.half_thickness;
}

// Closed box [0, L]^3 as 12 triangles (two per face), outward normals.
TriangleMesh box_mesh(double L) {
  const auto corner = [L](int i) { return Vec3{L * (i & 1), L * ((i >> 1) & 1), L * (i >> 2)}; };
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<std::array<Vec3, 3>> triangles;
  for (const auto& q : quads) {
    triangles.push_back({corner(q[0]), corner(q[1]), corner(q[2])});
    triangles.push_back({corner(q[0]), corner(q[2]), corner(q[3])});
  }
  return TriangleMesh::from_triangles(triangles);
}
// Signed distance from a point to the solid box [0, L]^3.
double box_clearance(double L, const Vec3& x) {
  const Vec3 c{std::clamp(x.x, 0.0, L), std::clamp(x.y, 0.0, L), std::clamp(x.z, 0.0, L)};
  const double outside = norm(x - c);
  if (outside > 0) return outside;
  return -std::min({x.x, L - x.x, x.y, L - x.y, x.z, L - x.z});
}

// ---------------------------------------------------------------------------------------
// 1. Static rest against each wall kind.

struct RestCase {
  std::string name;
  Wall wall;
  Vec3 contact_point;  // where the sphere touches the wall surface
  Vec3 normal;         // unit surface normal at the contact, towards the sphere
  // Distance from a sphere centre to the wall surface, computed by the test.
  std::function<double(const Vec3&)> clearance;
};

// A triangle of a flat-faceted mesh far enough from its edges for a sphere of radius kR:
// the one whose incircle is largest, touched at its incentre.
RestCase mesh_face_case(const std::string& name, TriangleMesh mesh) {
  double best_inradius = 0;
  Vec3 centre, normal;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const auto& ids = mesh.triangle(t);
    const Vec3 a = mesh.vertex(ids[0]), b = mesh.vertex(ids[1]), c = mesh.vertex(ids[2]);
    const double la = norm(c - b), lb = norm(a - c), lc = norm(b - a);
    const Vec3 n2 = cross(b - a, c - a);
    const double inradius = norm(n2) / (la + lb + lc);
    if (inradius > best_inradius) {
      best_inradius = inradius;
      centre = (a * la + b * lb + c * lc) * (1.0 / (la + lb + lc));
      normal = unit(n2);
    }
  }
  EXPECT_GT(best_inradius, 1.2 * kR) << name << ": facets too small to touch one face only";
  RestCase rc{name, make_mesh_wall(name, 1, std::move(mesh)), centre, normal, {}};
  rc.clearance = [centre, normal](const Vec3& x) { return dot(x - centre, normal); };
  return rc;
}

std::vector<RestCase> rest_cases() {
  std::vector<RestCase> cases;
  cases.push_back({"plane",
                   make_plane_wall("plane", 1, {0, 0, 0}, {0, 0, 1}),
                   {0, 0, 0},
                   {0, 0, 1},
                   [](const Vec3& x) { return x.z; }});

  // Inner diameter 0.1 m, wall 4 mm: inner face at r = 0.05, outer face at r = 0.054.
  const ShellGeometry cylinder = ShellGeometry::cylinder(0, 0, 0.1, 0, 0.2, 0.004);
  const auto cylinder_clearance = [cylinder](const Vec3& x) {
    return shell_clearance(cylinder, x);
  };
  cases.push_back({"cylinder inner face",
                   make_shell_wall("cylinder", 1, cylinder),
                   {0.05, 0, 0.1},
                   {-1, 0, 0},
                   cylinder_clearance});
  cases.push_back({"cylinder outer face",
                   make_shell_wall("cylinder", 1, cylinder),
                   {0.054, 0, 0.1},
                   {1, 0, 0},
                   cylinder_clearance});

  // Funnel widening upwards; touched on its inner face half way up, in the plane y = 0.
  const ShellGeometry cone = ShellGeometry::frustum(0, 0, 0.06, 0.2, 0, 0.1, 0.004);
  {
    const double sr = cone.r1 - cone.r0, sz = cone.z1 - cone.z0, l = std::hypot(sr, sz);
    const Vec3 inward{-sz / l, 0, sr / l};  // meridian normal towards the axis, upwards
    const Vec3 mid{0.5 * (cone.r0 + cone.r1), 0, 0.5 * (cone.z0 + cone.z1)};
    cases.push_back({"cone inner face", make_shell_wall("cone", 1, cone),
                     mid + inward * cone.half_thickness, inward,
                     [cone](const Vec3& x) { return shell_clearance(cone, x); }});
  }

  cases.push_back(mesh_face_case("mesh rectangle face",
                                 make_rectangle_mesh(-0.05, 0.05, -0.05, 0.05, 0, 2, 2)));
  cases.push_back(mesh_face_case("mesh tube inner face", make_tube_mesh(0.05, 0, 0.05, 12)));
  return cases;
}

TEST(WallsVerification, SphereRestsOnEveryWallKindWithItsWeightAtHertzOverlap) {
  const double weight = pellet_mass() * kG;
  const double delta = hertz_static_overlap(weight);
  for (RestCase& rc : rest_cases()) {
    const std::string test = "7 walls static " + rc.name;
    WorldSettings s = quiet_settings(1e-5, RollingModel::none);
    const Vec3 g_dir = rc.normal * -1.0;  // gravity pushes the sphere into the wall
    s.gravity = g_dir * kG;
    World w(pellet_steel(), s);
    w.add_wall(rc.wall);
    // Released one static overlap clear of the wall: it drops, bounces and settles.
    const Vec3 start = rc.contact_point + rc.normal * (kR + delta);
    w.particles().add(start, kR, study::pellet().density, 0);
    ASSERT_NEAR(rc.clearance(start), kR + delta, 1e-12) << test;
    long max_contacts = 0;
    for (int s_ = 0; s_ < 30000; ++s_) {  // 0.3 s
      w.step();
      max_contacts = std::max(max_contacts, w.last_stats().wall_contacts);
    }
    const Vec3 F = w.wall(0).contact_force;
    const double along = dot(F, g_dir);
    expect_near_recorded(test, "wall force along g (N)", weight, along, 1e-6 * weight);
    expect_near_recorded(test, "wall force across g (N)", 0.0, norm(F - g_dir * along),
                         1e-6 * weight);
    const double overlap = kR - rc.clearance(w.particles().position[0]);
    expect_near_recorded(test, "static overlap (um)", delta * 1e6, overlap * 1e6,
                         0.01 * delta * 1e6);
    EXPECT_EQ(max_contacts, 1) << test;
    EXPECT_LT(w.max_speed(), 1e-9) << test;
  }
}

// ---------------------------------------------------------------------------------------
// 2 and 3. Head-on shots at rims, edges and corners, compared with a plane at the same speed.

struct ShotResult {
  double rebound = 0;        // speed after, back along the aim line (m/s)
  double sideways = 0;       // speed after, across the aim line (m/s)
  double max_overlap = 0;    // largest kR - clearance (m)
  double min_clearance = 0;  // smallest centre-to-surface distance (m)
  double peak_force = 0;     // largest |force on the wall| (N)
  long max_contacts = 0;     // most wall contacts in one step
  bool crossed = false;      // the `crossed` predicate held at some step
};

// A sphere launched at speed v along `aim` (unit), without gravity, so that its path goes
// through `target` (the centre of curvature of the feature, at distance `feature_radius`
// behind the surface), starting 0.1 mm clear of the surface. Runs until it has left contact.
template <class Clearance, class Crossed>
ShotResult shoot(const Wall& wall, const Vec3& target, double feature_radius, const Vec3& aim,
                 double v, Clearance clearance, Crossed crossed) {
  const double m = pellet_mass();
  const double dt = hertz_contact_time(e_star(), kR, m, v) / 200;
  World w(pellet_steel(), quiet_settings(dt, RollingModel::none));
  w.add_wall(wall);
  const double gap = 1e-4;
  const Vec3 start = target - aim * (feature_radius + kR + gap);
  w.particles().add(start, kR, study::pellet().density, 0, false, aim * v);
  EXPECT_NEAR(clearance(start), kR + gap, 1e-12);
  ShotResult r;
  r.min_clearance = clearance(start);
  bool touched = false;
  for (long s = 0; s < 1000000; ++s) {
    w.step();
    const Vec3& x = w.particles().position[0];
    const double c = clearance(x);
    r.min_clearance = std::min(r.min_clearance, c);
    r.max_overlap = std::max(r.max_overlap, kR - c);
    r.peak_force = std::max(r.peak_force, norm(w.wall(0).contact_force));
    r.max_contacts = std::max(r.max_contacts, w.last_stats().wall_contacts);
    r.crossed = r.crossed || crossed(x);
    if (c < kR) touched = true;
    if (touched && c > kR) break;
  }
  EXPECT_TRUE(touched);
  const Vec3 u = w.particles().velocity[0];
  r.rebound = -dot(u, aim);
  r.sideways = norm(u + aim * r.rebound);
  return r;
}

ShotResult plane_shot(double v) {
  return shoot(
      make_plane_wall("plane", 1, {0, 0, 0}, {0, 0, 1}), {0, 0, 0}, 0.0, {0, 0, -1}, v,
      [](const Vec3& x) { return x.z; }, [](const Vec3& x) { return x.z < 0; });
}

// Checks one shot against e v and against the plane impact at the same speed.
void check_shot(const std::string& test, double v, const ShotResult& r, const ShotResult& plane) {
  expect_near_recorded(test, "rebound speed (m/s) " + speed_tag(v), kRestitution * v, r.rebound,
                       0.02 * kRestitution * v);
  expect_near_recorded(test, "sideways speed (m/s) " + speed_tag(v), 0.0, r.sideways, 0.01 * v);
  expect_near_recorded(test, "peak force (N) " + speed_tag(v), plane.peak_force, r.peak_force,
                       0.02 * plane.peak_force);
  expect_near_recorded(test, "max overlap (um) " + speed_tag(v), plane.max_overlap * 1e6,
                       r.max_overlap * 1e6, 0.02 * plane.max_overlap * 1e6);
  EXPECT_EQ(r.max_contacts, 1) << test << " " << speed_tag(v);
  // Never inside the wall material, let alone through it: the centre keeps at least
  // R - (plane peak overlap) from the surface at every step, and never reaches the far side.
  EXPECT_GT(r.min_clearance, kR - 1.05 * plane.max_overlap) << test << " " << speed_tag(v);
  EXPECT_FALSE(r.crossed) << test << " " << speed_tag(v);
}

// The reference the rims, edges and corners are compared with; the plane itself is verified
// against Hertz theory in test_normal_impact.cpp. Damping makes the peaks lower than the
// elastic Hertz ones.
TEST(WallsVerification, PlaneImpactReference) {
  for (double v : {0.5, 2.0}) {
    const ShotResult plane = plane_shot(v);
    expect_near_recorded("7 walls impact plane (reference)", "rebound speed (m/s) " + speed_tag(v),
                         kRestitution * v, plane.rebound, 0.02 * kRestitution * v);
    const double m = pellet_mass();
    EXPECT_LT(plane.peak_force, hertz_max_force(e_star(), kR, m, v));
    EXPECT_LT(plane.max_overlap, hertz_max_overlap(e_star(), kR, m, v));
    EXPECT_GT(plane.max_overlap, 0.5 * hertz_max_overlap(e_star(), kR, m, v));
  }
}

TEST(WallsVerification, CylinderRimsBounceBackAndAreNeverPassed) {
  // Inner diameter 0.1 m, wall 4 mm: mid-surface at r = 0.052 from z = 0.002 to 0.198,
  // rounded rims of radius 2 mm; the lower rim's lowest point is (r = 0.052, z = 0).
  const ShellGeometry g = ShellGeometry::cylinder(0, 0, 0.1, 0, 0.2, 0.004);
  const double h = g.half_thickness, rm = g.r0;
  const Wall wall = make_shell_wall("cylinder", 1, g);
  const auto clearance = [g](const Vec3& x) { return shell_clearance(g, x); };
  const auto radius_of = [](const Vec3& x) { return std::hypot(x.x, x.y); };
  const Vec3 lower_rim{rm, 0, g.z0}, upper_rim{rm, 0, g.z1};

  for (double v : {0.5, 2.0}) {
    const ShotResult plane = plane_shot(v);
    // Straight up at the lower rim: the centre must never rise to the rim's lowest point
    // while within the wall's thickness band.
    check_shot(
        "7 walls cylinder lower rim, from below", v,
        shoot(wall, lower_rim, h, {0, 0, 1}, v, clearance,
              [&](const Vec3& x) { return std::fabs(radius_of(x) - rm) <= h && x.z >= g.z0 - h; }),
        plane);
    // Up and inwards at 45 degrees from outside, below the rim: must stay outside the
    // outer face's radius while below the rim's top, and never end up inside the tube.
    check_shot("7 walls cylinder lower rim, oblique from outside", v,
               shoot(wall, lower_rim, h, unit({-1, 0, 1}), v, clearance,
                     [&](const Vec3& x) {
                       return radius_of(x) < rm - h || (radius_of(x) < rm + h && x.z > g.z0);
                     }),
               plane);
    // Horizontally at the upper rim, from inside and from outside: must stay on its side.
    check_shot("7 walls cylinder upper rim, horizontal from inside", v,
               shoot(wall, upper_rim, h, {1, 0, 0}, v, clearance,
                     [&](const Vec3& x) { return radius_of(x) > rm - h; }),
               plane);
    check_shot("7 walls cylinder upper rim, horizontal from outside", v,
               shoot(wall, upper_rim, h, {-1, 0, 0}, v, clearance,
                     [&](const Vec3& x) { return radius_of(x) < rm + h; }),
               plane);
  }
}

TEST(WallsVerification, BoxMeshEdgeAndCornerBounceBackLikeAPlane) {
  const double L = 0.05;
  const TriangleMesh box = box_mesh(L);
  ASSERT_EQ(box.triangle_count(), 12);
  ASSERT_EQ(box.vertex_count(), 8);
  const Wall wall = make_mesh_wall("box", 1, box);
  const auto clearance = [L](const Vec3& x) { return box_clearance(L, x); };
  const auto inside = [L](const Vec3& x) { return box_clearance(L, x) < 0; };
  for (double v : {0.5, 2.0}) {
    const ShotResult plane = plane_shot(v);
    // Convex edge x = z = L (along y), along its bisector; corner (L, L, L), along the diagonal.
    check_shot("7 walls box mesh convex edge", v,
               shoot(wall, {L, 0.37 * L, L}, 0.0, unit({-1, 0, -1}), v, clearance, inside), plane);
    check_shot("7 walls box mesh corner vertex", v,
               shoot(wall, {L, L, L}, 0.0, unit({-1, -1, -1}), v, clearance, inside), plane);
    // A face of the box, over the diagonal shared by its two triangles.
    check_shot("7 walls box mesh face diagonal", v,
               shoot(wall, {L, 0.3 * L, 0.3 * L}, 0.0, {-1, 0, 0}, v, clearance, inside), plane);
  }
}

// ---------------------------------------------------------------------------------------
// 3 (continued). Rolling and sliding across a finely triangulated flat mesh under gravity.

TEST(WallsVerification, SphereCrossingManyTrianglesIsPushedByItsWeightOnly) {
  const double weight = pellet_mass() * kG;
  const double delta = hertz_static_overlap(weight);
  struct Path {
    std::string name;
    Vec3 start;  // foot of the sphere on the mesh
    Vec3 direction;
  };
  // 10 x 10 cells of 1 cm (the sphere's diameter), diagonals from (i, j) to (i+1, j+1).
  const std::vector<Path> paths = {
      {"along a grid line (edges)", {0.02, 0.05, 0}, {1, 0, 0}},
      {"along the cell diagonals (vertices)", {0.02, 0.02, 0}, unit({1, 1, 0})},
      {"oblique across edges", {0.02, 0.031, 0}, unit({1, 0.37, 0})},
  };
  for (const Path& path : paths) {
    const std::string test = "7 walls mesh 10x10 rolling " + path.name;
    WorldSettings s = quiet_settings(1e-5, RollingModel::epsd);
    s.gravity = {0, 0, -kG};
    World w(pellet_steel(), s);
    w.add_wall(make_mesh_wall("floor", 1, make_rectangle_mesh(0, 0.1, 0, 0.1, 0, 10, 10)));
    // Released at the static overlap, sliding at 0.5 m/s without spin: it slides, then rolls
    // (slowed by rolling resistance), crossing several cells in 0.1 s.
    w.particles().add(path.start + Vec3{0, 0, kR - delta}, kR, study::pellet().density, 0, false,
                      path.direction * 0.5);
    double worst = 0;
    long max_contacts = 0, steps_in_contact = 0;
    for (int step = 0; step < 10000; ++step) {
      w.step();
      if (step < 100) continue;  // 1 ms to settle
      worst = std::max(worst, std::fabs(-w.wall(0).contact_force.z / weight - 1.0));
      max_contacts = std::max(max_contacts, w.last_stats().wall_contacts);
      if (w.last_stats().wall_contacts > 0) ++steps_in_contact;
    }
    const Vec3 x = w.particles().position[0];
    const double travelled = norm(Vec3{x.x, x.y, 0} - path.start);
    EXPECT_GT(travelled, 0.025) << test;              // at least two and a half cells
    EXPECT_LT(std::max(x.x, x.y), 0.1 - kR) << test;  // still on the mesh
    expect_near_recorded(test, "max |Fz / (m g) - 1| after 1 ms", 0.0, worst, 1e-3);
    EXPECT_EQ(max_contacts, 1) << test;
    EXPECT_EQ(steps_in_contact, 10000 - 100) << test;
  }
}

}  // namespace
}  // namespace repose
