// Settled-bed files: a bed read back has the written state to the last bit and runs on to the
// same bits; a file that is not a bed file, or is for another bed, is refused with a message
// naming the file and the line or key; the benchmark saves a bed once and loads it after.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "bench/bed_file.hpp"
#include "bench/bench_runner.hpp"
#include "dem/errors.hpp"
#include "scenes/scenes.hpp"

namespace repose {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / (std::string("repose-bed-") + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

World small_bed(int count) {
  SettledBedOptions o;
  o.count = count;
  return make_settled_bed(o);
}

bool same_bits(const Vec3& a, const Vec3& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(BedFile, ReadsBackTheSameBitsAndRunsOnAlike) {
  const fs::path d = temp_dir("roundtrip");
  World a = small_bed(120);
  a.run(300);
  const std::string path = (d / "bed.csv").string();
  write_bed_file(path, a, {120, 300 * 1.5e-5, 1.5e-5, settled_bed_width(120)});
  World b = small_bed(120), c = small_bed(120);
  const BedFileHeader h = read_bed_file(path, b);
  EXPECT_EQ(h.count, 120);
  EXPECT_EQ(h.time_step, 1.5e-5);
  EXPECT_EQ(h.box_width, settled_bed_width(120));
  read_bed_file(path, c);
  for (int i = 0; i < 120; ++i) {
    EXPECT_TRUE(same_bits(b.particles().position[i], a.particles().position[i])) << i;
    EXPECT_TRUE(same_bits(b.particles().velocity[i], a.particles().velocity[i])) << i;
    EXPECT_TRUE(same_bits(b.particles().omega[i], a.particles().omega[i])) << i;
  }
  b.run(100);
  c.run(100);
  for (int i = 0; i < 120; ++i)
    EXPECT_TRUE(same_bits(b.particles().position[i], c.particles().position[i])) << i;
}

// The message of the InputError that reading `text` as a bed of 3 particles throws.
std::string refusal(const std::string& text) {
  const fs::path d = temp_dir("bad");
  const std::string path = (d / "bad.csv").string();
  std::ofstream(path) << text;
  World w = small_bed(3);
  try {
    read_bed_file(path, w);
  } catch (const InputError& e) {
    return e.what();
  }
  return "not refused";
}

TEST(BedFile, BadFilesAreRefusedNamingTheFileAndLine) {
  const std::string head =
      "# repose settled bed,count=3,settle_time_s=0.1,time_step_s=1.5e-05,box_width_m=0.036\n"
      "x,y,z,vx,vy,vz,wx,wy,wz\n";
  const std::string row = "0,0,0.1,0,0,0,0,0,0\n";
  // The control: the same file without a defect is read.
  EXPECT_EQ(refusal(head + row + row + row), "not refused");
  EXPECT_NE(refusal("id,x,y,z\n").find("bad.csv:1: not a settled-bed file"), std::string::npos);
  EXPECT_NE(refusal("# repose settled bed,count=4,settle_time_s=0.1,time_step_s=1e-5,"
                    "box_width_m=1\n")
                .find("key 'count' = 4, but the bed has 3 particles"),
            std::string::npos);
  EXPECT_NE(refusal("# repose settled bed,count=3,time_step_s=1e-5,box_width_m=1\n")
                .find("lacks key 'settle_time_s'"),
            std::string::npos);
  EXPECT_NE(
      refusal(head + row + "0,0,abc,0,0,0,0,0,0\n" + row).find("bad.csv:4: 'abc' in column z"),
      std::string::npos);
  EXPECT_NE(refusal(head + row + "0,0,nan,0,0,0,0,0,0\n" + row).find("not a finite number"),
            std::string::npos);
  EXPECT_NE(refusal(head + row + "0,0,0\n" + row).find("bad.csv:4: has 3 columns"),
            std::string::npos);
  EXPECT_NE(refusal(head + row).find("ends after 1 of 3"), std::string::npos);
  EXPECT_NE(refusal("# repose settled bed,count=3,settle_time_s=0.1,time_step_s=1e-5,"
                    "box_width_m=1,shuffled_rows=2\n")
                .find("key 'shuffled_rows' = 2; allowed 0 or 1"),
            std::string::npos);
  EXPECT_NE(refusal(head + row + row + row + row).find("more rows"), std::string::npos);
}

TEST(BedFile, TheBenchmarkSavesABedOnceAndThenLoadsIt) {
  const fs::path d = temp_dir("bench");
  BenchOptions o;
  o.sizes = {150};
  o.threads = {1};
  o.steps = 20;
  o.settle_time = 0.01;
  o.verbose = false;
  o.beds_dir = (d / "beds").string();
  const std::vector<BenchRun> first = run_bed_benchmark(o);
  ASSERT_TRUE(fs::exists(bed_path(o, 150)));
  EXPECT_FALSE(first[0].bed_loaded);
  const std::vector<BenchRun> second = run_bed_benchmark(o);
  EXPECT_TRUE(second[0].bed_loaded);
  EXPECT_EQ(second[0].settle_wall_seconds, 0.0);
  const std::vector<BenchRun> third = run_bed_benchmark(o);
  // From one file the same state: the counts repeat exactly.
  EXPECT_EQ(third[0].contacts_per_particle, second[0].contacts_per_particle);
  World bed = small_bed(150);
  const BedFileHeader h = read_bed_file(bed_path(o, 150), bed);
  EXPECT_EQ(h.sort_interval, o.sort_interval);
  EXPECT_EQ(h.shuffled_rows, 1);
  // A bed settled for another time, or with other row options, is not silently reused.
  o.sort_interval = 3;
  EXPECT_THROW(run_bed_benchmark(o), InputError);
  o.sort_interval = BenchOptions{}.sort_interval;
  o.shuffle_rows = false;
  EXPECT_THROW(run_bed_benchmark(o), InputError);
  o.shuffle_rows = true;
  o.settle_time = 0.02;
  EXPECT_THROW(run_bed_benchmark(o), InputError);
}

}  // namespace
}  // namespace repose
