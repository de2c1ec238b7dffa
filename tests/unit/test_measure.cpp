// The pile measurement on analytic cones of spheres (the angle comes back in every direction),
// its warnings, JSON and CSV forms, and the particle-file readers with their error messages.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "dem/errors.hpp"
#include "io/particle_table_reader.hpp"
#include "measure/measurement_json.hpp"
#include "measure/pile_selection.hpp"
#include "measure/profile_angle.hpp"
#include "support/analytic_piles.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

constexpr double kD = 0.010;          // sphere diameter (m)
constexpr double kBaseRadius = 0.10;  // cone base radius (m)

double radians(double deg) {
  return deg * 3.14159265358979323846 / 180.0;
}

// An analytic cone of base radius 0.1 m (tests/support/analytic_piles.hpp).
PileSample column_cone(double alpha_deg, double cx = 0, double cy = 0, double base_z = 0) {
  return testing::column_cone(alpha_deg, kBaseRadius, kD, cx, cy, base_z);
}

// A face-centred cubic packing of spheres clipped to a cone of the given base radius: a sphere
// stays when its top is under the cone surface. The surface is a staircase, as on a real pile.
PileSample clipped_lattice_cone(double alpha_deg, double base_radius) {
  const double R = kD / 2, slope = std::tan(radians(alpha_deg)), H = base_radius * slope;
  const double a = kD * std::sqrt(2.0);  // fcc cell edge for touching spheres
  const Vec3 basis[] = {{0, 0, 0}, {a / 2, a / 2, 0}, {a / 2, 0, a / 2}, {0, a / 2, a / 2}};
  PileSample s;
  const int n = static_cast<int>(base_radius / a) + 2;
  for (int k = 0; k * a < H; ++k)
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i)
        for (const Vec3& b : basis) {
          const Vec3 c{i * a + b.x, j * a + b.y, R + k * a + b.z};
          if (c.z + R <= H - slope * std::hypot(c.x, c.y)) {
            s.centre.push_back(c);
            s.radius.push_back(R);
          }
        }
  return s;
}

const DirectionProfile& direction(const PileMeasurement& m, const std::string& name) {
  for (const auto& p : m.directions)
    if (p.name == name) return p;
  throw std::runtime_error("no direction " + name);
}

using testing::expect_input_error;

TEST(Measure, AParticleFarOutsideThePileIsLeftOutAndSaidSo) {
  // A cone of 0.1 m and one sphere that rolled to 0.85 m: the sphere is left out, the angle
  // and the toe are the cone's alone, bit for bit, and a warning says so.
  const PileSample cone = column_cone(30);
  PileSample with_stray = cone;
  with_stray.centre.push_back({0.85, 0.0, kD / 2});
  with_stray.radius.push_back(kD / 2);
  const PileMeasurement alone = measure_pile(cone, ProfileOptions{});
  const PileMeasurement m = measure_pile(with_stray, ProfileOptions{});
  EXPECT_EQ(alone.left_out, 0);
  EXPECT_EQ(m.left_out, 1);
  EXPECT_EQ(m.angle_mean, alone.angle_mean);
  EXPECT_EQ(m.base_radius, alone.base_radius);
  EXPECT_LT(m.base_radius, 0.2);
  ASSERT_FALSE(m.warnings.empty());
  EXPECT_NE(m.warnings.front().find("1 particle far outside the pile left out"), std::string::npos)
      << m.warnings.front();
  EXPECT_NE(m.warnings.front().find("0.85 m from the axis"), std::string::npos);
  EXPECT_EQ(stray_particles(with_stray, 0, 0), std::vector<std::size_t>{cone.centre.size()});
  // A second heap as large as the first is no stray: nothing is left out.
  PileSample two = cone;
  for (std::size_t i = 0; i < cone.centre.size(); ++i) {
    two.centre.push_back({cone.centre[i].x + 0.6, cone.centre[i].y, cone.centre[i].z});
    two.radius.push_back(cone.radius[i]);
  }
  EXPECT_TRUE(stray_particles(two, 0, 0).empty());
  // The toe's own thinning (gaps of a diameter or two) is pile.
  PileSample toe = cone;
  for (int k = 1; k <= 3; ++k) {
    toe.centre.push_back({kBaseRadius + 2.5 * k * kD, 0.0, kD / 2});
    toe.radius.push_back(kD / 2);
  }
  EXPECT_TRUE(stray_particles(toe, 0, 0).empty());
}

TEST(Measure, AnalyticConesGiveTheirAngleInEveryDirection) {
  for (double alpha : {20.0, 25.0, 30.0, 35.0}) {
    SCOPED_TRACE("alpha = " + std::to_string(alpha));
    const PileMeasurement m = measure_pile(column_cone(alpha), ProfileOptions{});
    ASSERT_EQ(m.directions.size(), 64u);
    for (const DirectionProfile& p : m.directions) {
      EXPECT_TRUE(p.valid) << p.name;
      EXPECT_NEAR(p.angle_deg, alpha, 0.5) << p.name;
      RecordProperty("column_cone_" + std::to_string(int(alpha)) + "_" + p.name,
                     std::to_string(p.angle_deg));
    }
    EXPECT_NEAR(m.angle_mean, alpha, 0.5);
    EXPECT_NEAR(m.four_mean, alpha, 0.5);
    EXPECT_LT(m.angle_std, 0.5);
    EXPECT_NEAR(m.cone_angle_deg, alpha, 0.5);
    EXPECT_NEAR(m.height, kBaseRadius * std::tan(radians(alpha)), 1e-9);
    EXPECT_NEAR(m.base_radius, kBaseRadius, kD / 2);
    EXPECT_NEAR(m.mean_diameter, kD, 1e-12);
    EXPECT_TRUE(m.warnings.empty());
  }
}

// The lattice's steps are aligned over the whole flank, so their errors add up instead of
// averaging out: on the 0.1 m cone (H = 4..7 d) they cost up to 5 degrees per direction, in
// line with physics.md's "one particle of profile noise at d/H = 1/10 moves the angle by about
// 1 degree". At 0.3 m (H = 11..21 d) the steps are small enough for 1 degree.
TEST(Measure, StaircaseSurfaceOfALargeClippedLatticeGivesTheAngle) {
  for (double alpha : {20.0, 25.0, 30.0, 35.0}) {
    SCOPED_TRACE("alpha = " + std::to_string(alpha));
    const PileMeasurement m = measure_pile(clipped_lattice_cone(alpha, 0.3), ProfileOptions{});
    for (const char* name : {"+x", "-x", "+y", "-y"}) {
      EXPECT_NEAR(direction(m, name).angle_deg, alpha, 1.0) << name;
      RecordProperty("lattice_cone_" + std::to_string(int(alpha)) + "_" + name,
                     std::to_string(direction(m, name).angle_deg));
    }
    EXPECT_NEAR(m.angle_mean, alpha, 1.0);
    EXPECT_NEAR(m.cone_angle_deg, alpha, 1.0);
  }
}

TEST(Measure, OffCentreConeIsMeasuredAboutItsCentroid) {
  const PileSample s = column_cone(30, 0.3, -0.2, 0.05);
  const AxisXY axis = centroid_xy(s);
  EXPECT_NEAR(axis.x, 0.3, 1e-9);
  EXPECT_NEAR(axis.y, -0.2, 1e-9);
  ProfileOptions o;
  o.axis_x = axis.x;
  o.axis_y = axis.y;
  o.base_z = 0.05;
  const PileMeasurement m = measure_pile(s, o);
  for (const char* name : {"+x", "-x", "+y", "-y"})
    EXPECT_NEAR(direction(m, name).angle_deg, 30.0, 1.0) << name;
  EXPECT_NEAR(m.angle_mean, 30.0, 1.0);
  EXPECT_NEAR(m.cone_angle_deg, 30.0, 1.0);
  EXPECT_NEAR(m.base_radius, kBaseRadius, kD / 2);
}

TEST(Measure, MissingSideIsInvalidWarnedAndLeftOutOfTheMean) {
  const PileSample full = column_cone(30);
  PileSample half;  // nothing on the -y side
  for (std::size_t i = 0; i < full.centre.size(); ++i)
    if (full.centre[i].y > -kD / 4) {
      half.centre.push_back(full.centre[i]);
      half.radius.push_back(full.radius[i]);
    }
  const PileMeasurement m = measure_pile(half, ProfileOptions{});
  EXPECT_FALSE(direction(m, "-y").valid);
  EXPECT_TRUE(direction(m, "+y").valid);
  ASSERT_FALSE(m.warnings.empty());
  EXPECT_NE(m.warnings[0].find("-y"), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[0].find("need 3"), std::string::npos) << m.warnings[0];
  EXPECT_NEAR(m.angle_mean, 30.0, 1.0);
  const auto j = measurement_to_json(m, ProfileOptions{});
  EXPECT_TRUE(j["angle"]["directions"]["-y"].is_null());
  EXPECT_EQ(j["warnings"].size(), m.warnings.size());
}

TEST(Measure, DiagonalsAreAddedOnlyWhenAskedFor) {
  ProfileOptions o;
  o.diagonals = true;
  const PileMeasurement m = measure_pile(column_cone(25), o);
  ASSERT_EQ(m.directions.size(), 64u);  // the eight named ones first
  for (std::size_t k = 0; k < 8; ++k)
    EXPECT_EQ(m.directions[k].name, (std::vector<std::string>{"+x", "-x", "+y", "-y", "+x+y",
                                                              "-x+y", "-x-y", "+x-y"}[k]));
  for (const char* name : {"+x+y", "-x+y", "-x-y", "+x-y"})
    EXPECT_NEAR(direction(m, name).angle_deg, 25.0, 1.0) << name;
  EXPECT_NEAR(m.angle_mean, 25.0, 1.0);
}

std::set<std::string> keys(const nlohmann::json& object) {
  std::set<std::string> k;
  for (const auto& [key, value] : object.items()) k.insert(key);
  return k;
}

TEST(Measure, JsonHasTheStableFieldNames) {
  ProfileOptions o;
  o.base_z = 0.002;
  PileSample s = column_cone(30, 0, 0, 0.002);
  const PileMeasurement m = measure_pile(s, o);
  const nlohmann::json j = measurement_to_json(m, o);
  using Keys = std::set<std::string>;
  EXPECT_EQ(keys(j), (Keys{"angle", "pile", "method", "warnings"}));
  EXPECT_EQ(keys(j["angle"]),
            (Keys{"mean", "std", "sem", "four_directions", "directions", "cone_fit"}));
  const Keys named{"+x", "-x", "+y", "-y", "+x+y", "-x+y", "-x-y", "+x-y"};
  const Keys all = keys(j["angle"]["directions"]);
  EXPECT_EQ(all.size(), 64u);  // the named ones and 56 between them, named by their angle
  for (const auto& k : named) EXPECT_EQ(all.count(k), 1u) << k;
  EXPECT_EQ(all.count("5.625"), 1u);
  EXPECT_EQ(keys(j["pile"]), (Keys{"height", "base_radius", "left_out"}));
  EXPECT_EQ(
      keys(j["method"]),
      (Keys{"axis_x", "axis_y", "base_z", "flank", "toe_height", "top_margin", "window_residual",
            "slab_half_width", "bin_width", "band_low", "band_high", "diagonals", "azimuths",
            "bin_phases", "direction_offset_deg", "min_bins", "mean_diameter"}));
  EXPECT_DOUBLE_EQ(j["angle"]["mean"].get<double>(), m.angle_mean);
  EXPECT_DOUBLE_EQ(j["angle"]["directions"]["-x"].get<double>(), direction(m, "-x").angle_deg);
  EXPECT_DOUBLE_EQ(j["angle"]["cone_fit"].get<double>(), m.cone_angle_deg);
  EXPECT_DOUBLE_EQ(j["pile"]["height"].get<double>(), m.height);
  EXPECT_DOUBLE_EQ(j["method"]["base_z"].get<double>(), 0.002);
  EXPECT_EQ(j["method"]["min_bins"].get<int>(), 3);
  EXPECT_TRUE(j["method"]["diagonals"].get<bool>());
  EXPECT_EQ(j["method"]["flank"].get<std::string>(), "ruler");
  EXPECT_DOUBLE_EQ(j["angle"]["sem"].get<double>(), m.angle_sem);
  EXPECT_DOUBLE_EQ(j["angle"]["four_directions"].get<double>(), m.four_mean);
  EXPECT_TRUE(j["warnings"].is_array());
}

TEST(Measure, ProfileCsvHasEveryBinOfEveryDirection) {
  const PileMeasurement m = measure_pile(column_cone(30), ProfileOptions{});
  const std::string csv = profile_csv(m);
  EXPECT_EQ(csv.rfind("direction,r,h\n", 0), 0u);
  std::size_t bins = 0;
  for (const auto& p : m.directions) {
    bins += p.r.size();
    EXPECT_GT(static_cast<int>(p.r.size()), p.bins_used);  // apex and toe bins are listed too
  }
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), bins + 1);
  EXPECT_NE(csv.find("\n+x,"), std::string::npos);
  EXPECT_NE(csv.find("\n-y,"), std::string::npos);
}

TEST(Measure, RefusesAnEmptyOrFlatSampleAndBadOptions) {
  expect_input_error([] { measure_pile(PileSample{}, ProfileOptions{}); }, {"empty"});
  ProfileOptions above;
  above.base_z = 1.0;
  expect_input_error([&] { measure_pile(column_cone(30), above); },
                     {"pile height", "not positive"});
  ProfileOptions band;
  band.band_low = 0.8;
  band.band_high = 0.2;
  expect_input_error([&] { measure_pile(column_cone(30), band); }, {"band_low", "band_high"});
  ProfileOptions slab;
  slab.slab_half_width = 0;
  expect_input_error([&] { measure_pile(column_cone(30), slab); }, {"slab_half_width"});
  PileSample bad = column_cone(30);
  bad.radius[3] = -1;
  expect_input_error([&] { measure_pile(bad, ProfileOptions{}); }, {"particle 3", "radius"});
}

TEST(Measure, BaseIsLeftOutAndItsTopIsTheAutomaticBase) {
  ParticleTable t;
  t.centre = {{0, 0, 0.005}, {0.01, 0, 0.006}, {0, 0, 0.02}, {0.01, 0, 0.03}};
  t.radius = {0.005, 0.005, 0.005, 0.004};
  t.frozen = {1, 1, 0, 0};
  t.material = {0, 0, 0, 0};
  const PileSample pile = pile_particles(t, true);
  ASSERT_EQ(pile.centre.size(), 2u);
  EXPECT_DOUBLE_EQ(pile.centre[1].z, 0.03);
  EXPECT_DOUBLE_EQ(auto_base_z(t), 0.011);  // highest frozen top
  EXPECT_EQ(pile_particles(t, false).centre.size(), 4u);
  t.frozen = {0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(auto_base_z(t), 0.0);  // lowest particle bottom
  expect_input_error([] { centroid_xy(PileSample{}); }, {"no pile particles"});
}

// Files for the readers, in a folder of this test's own.
class ParticleTableReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("repose_particle_table_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(ParticleTableReader, ReadsOurFinalCsv) {
  const std::string path = write("final.csv",
                                 "id,x,y,z,radius,material,frozen\n"
                                 "0,0.0,0.0,0.005,0.005,steel,1\n"
                                 "1,0.01,0.0,0.005,0.005,steel,1\n"
                                 "2,0.0,0.0,0.015,0.005,pellet,0\n"
                                 "3,1e-3,-2e-3,0.025,0.0045,pellet,0\n");
  const ParticleTable t = read_particle_table(path);
  EXPECT_EQ(t.format, "repose");
  ASSERT_EQ(t.centre.size(), 4u);
  EXPECT_EQ(t.material_names, (std::vector<std::string>{"steel", "pellet"}));
  EXPECT_EQ(t.material, (std::vector<int>{0, 0, 1, 1}));
  EXPECT_EQ(t.frozen, (std::vector<int>{1, 1, 0, 0}));
  EXPECT_DOUBLE_EQ(t.centre[3].y, -2e-3);
  EXPECT_DOUBLE_EQ(t.radius[3], 0.0045);
}

TEST_F(ParticleTableReader, ReadsTheLastSnapshotOfALiggghtsDumpInAnyColumnOrder) {
  auto head = [](int n) {
    return "ITEM: NUMBER OF ATOMS\n" + std::to_string(n) +
           "\nITEM: BOX BOUNDS ff ff ff\n-0.1 0.1\n-0.1 0.1\n0 0.2\n";
  };
  const std::string path = write("dump.liggghts", "ITEM: TIMESTEP\n0\n" + head(2) +
                                                      "ITEM: ATOMS id type x y z radius\n"
                                                      "1 1 0 0 0.1 0.005\n"
                                                      "2 1 0 0 0.2 0.005\n"
                                                      "ITEM: TIMESTEP\n50000\n" +
                                                      head(3) +
                                                      "ITEM: ATOMS radius z vx type id x y\n"
                                                      "0.004 0.011 0 2 1 0.001 0.002\n"
                                                      "0.005 0.021 0 1 2 0.003 0.004\n"
                                                      "0.005 0.031 0 2 3 -0.005 -0.006\n");
  const ParticleTable t = read_particle_table(path);
  EXPECT_EQ(t.format, "liggghts-dump");
  ASSERT_EQ(t.centre.size(), 3u);
  EXPECT_DOUBLE_EQ(t.centre[0].x, 0.001);
  EXPECT_DOUBLE_EQ(t.centre[0].y, 0.002);
  EXPECT_DOUBLE_EQ(t.centre[0].z, 0.011);
  EXPECT_DOUBLE_EQ(t.radius[0], 0.004);
  EXPECT_DOUBLE_EQ(t.centre[2].x, -0.005);
  EXPECT_EQ(t.material_names, (std::vector<std::string>{"2", "1"}));  // types, first seen first
  EXPECT_EQ(t.material, (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(t.frozen, (std::vector<int>{0, 0, 0}));

  const ParticleTable d =
      read_particle_table(write("dump_diameter.liggghts", "ITEM: TIMESTEP\n7\n" + head(1) +
                                                              "ITEM: ATOMS id type diameter x y z\n"
                                                              "1 1 0.01 0.1 0.2 0.3\n"));
  ASSERT_EQ(d.radius.size(), 1u);
  EXPECT_DOUBLE_EQ(d.radius[0], 0.005);
}

TEST_F(ParticleTableReader, ReadsASemicolonCsvWithADiameterColumn) {
  const std::string path = write("edem.csv",
                                 "Particle ID;X;Y;Z;Diameter;Velocity Magnitude\r\n"
                                 "1;0.001;0.002;0.003;0.01;0.0\r\n"
                                 "2;0,004;-0,005;0,006;0,012;0,1\r\n");
  const ParticleTable t = read_particle_table(path);
  EXPECT_EQ(t.format, "csv");
  ASSERT_EQ(t.centre.size(), 2u);
  EXPECT_DOUBLE_EQ(t.centre[0].z, 0.003);
  EXPECT_DOUBLE_EQ(t.radius[0], 0.005);
  EXPECT_DOUBLE_EQ(t.centre[1].y, -0.005);  // decimal comma of a ';' export
  EXPECT_DOUBLE_EQ(t.radius[1], 0.006);
  EXPECT_EQ(t.material_names, (std::vector<std::string>{"unnamed"}));
  EXPECT_EQ(t.frozen, (std::vector<int>{0, 0}));
}

TEST_F(ParticleTableReader, ErrorsNameTheFileTheLineAndWhatIsMissing) {
  const std::string missing = (dir_ / "nowhere.csv").string();
  expect_input_error([&] { read_particle_table(missing); }, {missing, "cannot open"});
  const std::string empty = write("empty.csv", "\n  \n");
  expect_input_error([&] { read_particle_table(empty); }, {empty, "empty"});
  const std::string header_only = write("header.csv", "x,y,z,radius\n");
  expect_input_error([&] { read_particle_table(header_only); }, {header_only, "no particle rows"});
  const std::string no_columns = write("columns.csv", "id,X,Zed,z\n1,0,0,0\n");
  expect_input_error([&] { read_particle_table(no_columns); },
                     {no_columns + ":1:", "missing column(s) y, radius (or diameter)", "needed"});
  const std::string text = write("text.csv", "x,y,z,radius\n0,0,0,0.005\n0,abc,0,0.005\n");
  expect_input_error([&] { read_particle_table(text); }, {text + ":3:", "'y'", "'abc'"});
  const std::string nan = write("nan.csv", "x;y;z;radius\n0;0;nan;0,005\n");
  expect_input_error([&] { read_particle_table(nan); }, {nan + ":2:", "'z'", "not finite"});
  const std::string zero = write("zero.csv", "x,y,z,diameter\n0,0,0,0.01\n0,0,0,0\n");
  expect_input_error([&] { read_particle_table(zero); }, {zero + ":3:", "diameter", "> 0"});
  const std::string fields = write("fields.csv", "x,y,z,radius\n0,0,0\n");
  expect_input_error([&] { read_particle_table(fields); }, {fields + ":2:", "3 fields"});
  const std::string cut = write("cut.dump",
                                "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n3\n"
                                "ITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                                "ITEM: ATOMS id type x y z radius\n1 1 0 0 0 0.005\n");
  expect_input_error([&] { read_particle_table(cut); }, {cut + ":10:", "1 of 3 atoms"});
  const std::string short_block = write("short.dump",
                                        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\n"
                                        "ITEM: ATOMS id x y z radius\n1 0 0 0 0.005\n"
                                        "ITEM: TIMESTEP\n10\n");
  expect_input_error([&] { read_particle_table(short_block); },
                     {short_block + ":7:", "timestep 0", "1 of 2 atoms"});
  const std::string dump_columns = write("cols.dump",
                                         "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\n"
                                         "ITEM: ATOMS id type xs ys zs\n1 1 0 0 0\n");
  expect_input_error([&] { read_particle_table(dump_columns); },
                     {dump_columns + ":5:", "missing column(s) x, y, z, radius (or diameter)"});
}

}  // namespace
}  // namespace repose
