// Fuzz target: an STL file, ASCII or binary, through TriangleMesh::from_stl (read_stl_triangles,
// then the vertex welding and the dropping of degenerate triangles), at the scale of a file in
// millimetres. InputError is the expected answer to bad input.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "dem/errors.hpp"
#include "dem/walls/triangle_mesh.hpp"
#include "memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static repose::fuzz::MemoryFile file;
  try {
    const auto mesh = repose::TriangleMesh::from_stl(file.hold(data, size), 1e-3);
    // A mesh that was accepted must be usable: every triangle names welded vertices.
    for (int t = 0; t < mesh.triangle_count(); ++t)
      for (int v : mesh.triangle(t))
        if (v < 0 || v >= mesh.vertex_count()) std::abort();
  } catch (const repose::InputError&) {
  }
  return 0;
}
