#include "write_mesh_text.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace foldkit::examples {

namespace {

std::string commented(const std::string& comment) {
  std::string out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out += "# " + line + "\n";
  return out;
}

// Avoids "-0.000", which would make otherwise equal files differ.
std::string coordinate(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  if (std::string(buf) == "-0.000") return "0.000";
  return buf;
}

std::string point(const Vec3& p) { return coordinate(p.x) + " " + coordinate(p.y) + " " + coordinate(p.z); }

}  // namespace

std::string obj_text(const TriangleMesh& mesh, const std::string& comment) {
  std::string out = commented(comment);
  for (const Vec3& p : mesh.vertices) out += "v " + point(p) + "\n";
  for (const Face& f : mesh.faces)
    out += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + "\n";
  return out;
}

std::string off_text(const TriangleMesh& mesh, const std::string& comment) {
  // No comment lines: OpenMesh's OFF reader (behind foldkit's loader) misreads a '#' line
  // after the header as the counts. The provenance is in examples/README.md instead.
  (void)comment;
  std::string out = "OFF\n";
  out += std::to_string(mesh.num_vertices()) + " " + std::to_string(mesh.num_faces()) + " 0\n";
  for (const Vec3& p : mesh.vertices) out += point(p) + "\n";
  for (const Face& f : mesh.faces)
    out += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return out;
}

}  // namespace foldkit::examples
