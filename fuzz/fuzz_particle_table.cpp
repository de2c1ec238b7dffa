// Fuzz target: a particle table (our final.csv, a LIGGGHTS/LAMMPS dump, another program's CSV
// such as an EDEM export) through read_particle_table. A table that is accepted must hold
// what the header promises: one centre, radius, material and frozen flag per particle, finite
// centres, radii > 0 and material indices into material_names. InputError is the expected
// answer to bad input.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "dem/errors.hpp"
#include "io/particle_table_reader.hpp"
#include "memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static repose::fuzz::MemoryFile file;
  try {
    const repose::ParticleTable t = repose::read_particle_table(file.hold(data, size));
    const std::size_t n = t.centre.size();
    if (n == 0 || t.radius.size() != n || t.material.size() != n || t.frozen.size() != n)
      std::abort();
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(t.centre[i].x) || !std::isfinite(t.centre[i].y) ||
          !std::isfinite(t.centre[i].z) || !(t.radius[i] > 0) || !std::isfinite(t.radius[i]))
        std::abort();
      if (t.material[i] < 0 || t.material[i] >= static_cast<int>(t.material_names.size()))
        std::abort();
    }
  } catch (const repose::InputError&) {
  }
  return 0;
}
