// STL reading: turns an ASCII or binary STL file into a plain list of triangles, exactly as
// stored (no welding, degenerate triangles kept). TriangleMesh::from_stl builds a mesh from it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dem/vec3.hpp"

namespace repose {

// Reads ASCII or binary STL (detected from the content, not the extension). Coordinates
// are multiplied by `scale` (e.g. 0.001 for a file in millimetres). Throws InputError
// naming the file for a bad scale, or an unreadable, empty, truncated or malformed file, or
// one holding no triangles.
std::vector<std::array<Vec3, 3>> read_stl_triangles(const std::string& path, double scale);

}  // namespace repose
