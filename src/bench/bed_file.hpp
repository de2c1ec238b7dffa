// A settled bed's particle state as a CSV file, so that benchmarks of different commits (and
// of LIGGGHTS, bench/liggghts-scaling.sh) can start from one state instead of settling a bed
// of 2e5 pellets for minutes each time. The first line records what the state is:
//   # repose settled bed,count=N,settle_time_s=S,time_step_s=DT,box_width_m=W,sort_interval=K,
//   shuffled_rows=0|1
// (the last two: the options the bed was settled with; optional when read)
// then a header x,y,z,vx,vy,vz,wx,wy,wz and one row per particle (SI units, every digit
// needed to read back the same bits). Contact history is not kept.
#pragma once

#include <string>

#include "dem/world.hpp"

namespace repose {

struct BedFileHeader {
  int count = 0;
  double settle_time = 0, time_step = 0, box_width = 0;
  int sort_interval = -1, shuffled_rows = -1;  // -1: not recorded
};

// Writes the particles' positions, velocities and spins (temporary file, then rename).
void write_bed_file(const std::string& path, const World& w, const BedFileHeader& h);
// Replaces the positions, velocities and spins of w's particles, row by row, with the file's,
// and returns its first line. Throws InputError naming the file, and the line or key, if it is
// not a bed file, if a value is not a finite number, or if its count is not w's.
BedFileHeader read_bed_file(const std::string& path, World& w);

}  // namespace repose
