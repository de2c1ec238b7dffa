// Generated triangle meshes for tests and examples: an open cylinder tube and a flat
// rectangle.
#pragma once

#include "dem/walls/triangle_mesh.hpp"

namespace repose {

// Meshed shapes for tests and examples: an open cylinder tube (inner radius r) from z0 to z1
// with `segments` facets around, and a flat rectangle [x0,x1]x[y0,y1] at height z split in
// nx*ny*2 triangles.
TriangleMesh make_tube_mesh(double r, double z0, double z1, int segments);
TriangleMesh make_rectangle_mesh(double x0, double x1, double y0, double y1, double z, int nx,
                                 int ny);

}  // namespace repose
