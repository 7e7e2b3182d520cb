// A small closed test solid for the simulator: an L-shaped cross-section (three unit squares)
// extruded along z, 16 vertices and 28 triangles, counter-clockwise from outside.
#pragma once

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

// `unit_mm`: side of the three squares of the L; `depth_mm`: extrusion length.
TriangleMesh make_l_prism_mesh(double unit_mm = 20.0, double depth_mm = 20.0);

}  // namespace foldkit
