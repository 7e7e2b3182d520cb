// Picks the reader by extension (glTF by content too), then applies what every format shares:
// the unit scale, the finite-coordinate check and the model name.
#include "foldkit/mesh/load_mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/mesh/load_gltf.hpp"
#include "foldkit/mesh/load_polygon_file.hpp"

namespace foldkit {

namespace fs = std::filesystem;

double unit_to_mm(const std::string& unit) {
  if (unit == "mm") return 1.0;
  if (unit == "cm") return 10.0;
  if (unit == "m") return 1000.0;
  if (unit == "in") return 25.4;
  if (unit == "auto") return 0.0;
  throw UsageError("unknown unit '" + unit + "' (use auto, mm, cm, m or in)");
}

namespace {

std::string lower_extension(const std::string& path_or_format) {
  std::string ext = fs::path(path_or_format).extension().string();
  ext = ext.empty() ? path_or_format : ext.substr(1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

double resolve_unit_mm(double unit_mm, const std::string& path_or_format) {
  if (unit_mm != 0) return unit_mm;
  const std::string ext = lower_extension(path_or_format);
  return ext == "gltf" || ext == "glb" ? 1000.0 : 1.0;
}

std::string unit_name(double unit_mm) {
  if (unit_mm == 1) return "mm";
  if (unit_mm == 10) return "cm";
  if (unit_mm == 1000) return "m";
  if (unit_mm == 25.4) return "in";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g mm", unit_mm);
  return buf;
}

TriangleMesh load_mesh_from_memory(const std::string& bytes, const std::string& format, const std::string& where,
                                   const LoadOptions& options, const std::string& base_dir) {
  if (!(options.unit_mm >= 0) || !std::isfinite(options.unit_mm))
    throw UsageError("unit scale must be a positive number of millimetres (or 0 for the format's unit)");
  const double unit_mm = resolve_unit_mm(options.unit_mm, format);
  if (bytes.size() > options.max_file_bytes)
    throw InputError(where, "file is " + std::to_string(bytes.size()) + " bytes, larger than the limit of " +
                                std::to_string(options.max_file_bytes));
  TriangleMesh mesh;
  if (format == "gltf" || format == "glb") mesh = load_gltf(bytes, where, base_dir, options);
  else if (format == "obj" || format == "off" || format == "ply" || format == "stl")
    mesh = load_polygon_file(bytes, format, where, options);
  else
    throw InputError(where,
                     "unknown model format '" + format + "' (foldkit reads .obj, .off, .ply, .stl, .gltf, .glb)");
  if (mesh.faces.empty()) throw InputError(where, "the model has no triangles");
  // Only vertices that faces use matter: an unused NaN vertex is harmless, a used one is not.
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const Face& f : mesh.faces)
    for (int v : f) used[v] = true;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!used[i]) continue;
    Vec3& p = mesh.vertices[i];
    if (!is_finite(p))
      throw InputError(where, "vertex " + std::to_string(i) + " has a non-finite coordinate (" + std::to_string(p.x) +
                                  ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
    p = unit_mm * p;
    if (!is_finite(p)) throw InputError(where, "vertex " + std::to_string(i) + " overflows when scaled to mm");
  }
  mesh.name = fs::path(where).stem().string();
  return mesh;
}

TriangleMesh load_mesh(const std::string& path, const LoadOptions& options) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty()) ext = ext.substr(1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::string bytes = read_file(path, options.max_file_bytes);
  // A .gltf that is really a GLB container (or the reverse) still loads: glTF readers decide by magic.
  if (ext == "gltf" || ext == "glb") ext = bytes.compare(0, 4, "glTF") == 0 ? "glb" : "gltf";
  std::error_code ec;
  const fs::path dir = fs::absolute(fs::path(path), ec).parent_path();
  return load_mesh_from_memory(bytes, ext, path, options, dir.string());
}

}  // namespace foldkit
