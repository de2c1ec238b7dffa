#!/usr/bin/env bash
# Writes an ASCII STL of the lifting cylinder for LIGGGHTS (whose meshes are zero-thickness
# triangle surfaces): a closed tube wall of thickness T, made of its inner face, its outer
# face and flat top and bottom rims, standing on z = 0.
#
# usage: bench/liggghts/cylinder-stl.sh INNER_DIAMETER HEIGHT THICKNESS [SIDES=64] [ROWS=1] > cyl.stl
#
# The faces are regular SIDES-gons whose flat sides are tangent to the circles of radius
# INNER_DIAMETER/2 and INNER_DIAMETER/2 + THICKNESS (the corners lie a little outside), so
# nothing inside the nominal inner radius is cut off. Each face can be split into ROWS rows
# (one row: 0.30 m by 4.9 mm triangles, 60:1; LIGGGHTS handles them, and a short test ran as
# fast with 1 row as with 10). THICKNESS 0 writes the inner face alone (an open
# zero-thickness tube).
set -euo pipefail
if (($# < 3)); then
  echo "usage: $0 INNER_DIAMETER HEIGHT THICKNESS [SIDES=64] [ROWS=1]" >&2
  exit 2
fi
awk -v d="$1" -v h="$2" -v t="$3" -v n="${4:-64}" -v rows="${5:-1}" '
function facet(ax, ay, az, bx, by, bz, cx, cy, cz,    ux, uy, uz, vx, vy, vz, nx, ny, nz, l) {
  ux = bx - ax; uy = by - ay; uz = bz - az
  vx = cx - ax; vy = cy - ay; vz = cz - az
  nx = uy * vz - uz * vy; ny = uz * vx - ux * vz; nz = ux * vy - uy * vx
  l = sqrt(nx * nx + ny * ny + nz * nz)
  printf "  facet normal %.9e %.9e %.9e\n    outer loop\n", nx / l, ny / l, nz / l
  printf "      vertex %.9e %.9e %.9e\n", ax, ay, az
  printf "      vertex %.9e %.9e %.9e\n", bx, by, bz
  printf "      vertex %.9e %.9e %.9e\n", cx, cy, cz
  printf "    endloop\n  endfacet\n"
}
# A quad a-b-c-d (counter-clockwise seen from the side its normal points to) as two triangles.
function quad(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz) {
  facet(ax, ay, az, bx, by, bz, cx, cy, cz)
  facet(ax, ay, az, cx, cy, cz, dx, dy, dz)
}
BEGIN {
  pi = atan2(0, -1)
  ri = 0.5 * d / cos(pi / n)          # corner radius of the inner polygon
  ro = (0.5 * d + t) / cos(pi / n)    # and of the outer one
  for (k = 0; k <= n; k++) {
    a = 2 * pi * (k % n) / n
    c[k] = cos(a); s[k] = sin(a)
  }
  print "solid cylinder"
  for (k = 0; k < n; k++) {
    for (j = 0; j < rows; j++) {
      z0 = h * j / rows; z1 = h * (j + 1) / rows
      # inner face, normal towards the axis
      quad(ri * c[k], ri * s[k], z0, ri * c[k], ri * s[k], z1,
           ri * c[k + 1], ri * s[k + 1], z1, ri * c[k + 1], ri * s[k + 1], z0)
      if (t <= 0) continue
      # outer face, normal away from the axis
      quad(ro * c[k], ro * s[k], z0, ro * c[k + 1], ro * s[k + 1], z0,
           ro * c[k + 1], ro * s[k + 1], z1, ro * c[k], ro * s[k], z1)
    }
    if (t <= 0) continue
    # top rim (normal +z) and bottom rim (normal -z)
    quad(ri * c[k], ri * s[k], h, ro * c[k], ro * s[k], h,
         ro * c[k + 1], ro * s[k + 1], h, ri * c[k + 1], ri * s[k + 1], h)
    quad(ri * c[k], ri * s[k], 0, ri * c[k + 1], ri * s[k + 1], 0,
         ro * c[k + 1], ro * s[k + 1], 0, ro * c[k], ro * s[k], 0)
  }
  print "endsolid cylinder"
}'
