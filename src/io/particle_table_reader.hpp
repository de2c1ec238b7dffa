// Reads a table of particles (centre, radius, material, frozen) from a file written by us or by
// another DEM code, so that the pile measurement can run on any of them. Auto-detects:
//   (a) our final.csv:  id,x,y,z,radius,material,frozen  (material by name);
//   (b) a LIGGGHTS/LAMMPS custom dump (ITEM: ... blocks, columns in any order, last snapshot,
//       `type` as material, radius or diameter);
//   (c) any CSV whose header names x, y, z and radius or diameter (case-insensitive, ',' or
//       ';' separated, other columns ignored), e.g. an EDEM export.
#pragma once

#include <string>
#include <vector>

#include "dem/vec3.hpp"

namespace repose {

struct ParticleTable {
  std::vector<Vec3> centre;    // m
  std::vector<double> radius;  // m
  std::vector<int> material;   // index into material_names
  std::vector<int> frozen;  // 1 for a frozen (base) particle; all 0 if the file has no such column
  std::vector<std::string> material_names;  // as spelled in the file; "unnamed" if it has none
  std::string format;                       // "repose", "liggghts-dump" or "csv"
};

// Throws InputError naming the file (and the line, where there is one) for an unreadable or
// empty file, missing columns (naming the ones needed), a non-numeric or non-finite value, or a
// radius <= 0.
ParticleTable read_particle_table(const std::string& path);

}  // namespace repose
