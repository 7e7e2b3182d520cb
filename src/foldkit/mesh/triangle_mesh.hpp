// The mesh every stage works on: an indexed triangle mesh in millimetres, faces
// counter-clockwise seen from outside, with optional per-face colour and a map back to the
// faces of the file it came from.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "foldkit/geometry/vec.hpp"

namespace foldkit {

struct Color {
  float r = 1, g = 1, b = 1, a = 1;  // linear 0..1, as in glTF baseColorFactor
};

using Face = std::array<int, 3>;

struct TriangleMesh {
  std::vector<Vec3> vertices;  // mm
  std::vector<Face> faces;     // counter-clockwise from outside
  // Empty, or one entry per face (material baseColorFactor times averaged COLOR_0).
  std::vector<Color> face_colors;
  // Empty (identity), or for each face the index of the source-file face it came from
  // (after triangulation, before welding/simplification).
  std::vector<int> source_face;
  std::string name;  // model name (file stem) for titles and reports

  int num_faces() const { return static_cast<int>(faces.size()); }
  int num_vertices() const { return static_cast<int>(vertices.size()); }
};

}  // namespace foldkit
