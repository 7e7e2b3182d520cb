// Quadric edge-collapse decimation with OpenMesh's Decimater (see docs/mesh-input.md for why
// OpenMesh rather than CGAL). Half-edge collapses keep every output vertex on an input vertex;
// OpenMesh's collapse check (link condition) keeps the mesh a closed 2-manifold, and two binary
// modules veto collapses that would flip a face (normal deviation) or create slivers
// (roundness). When those vetoes stop the decimation above the target, the limits are relaxed
// step by step: reaching a papercraft-sized face count matters more than the last degree.
#include "foldkit/mesh/simplify_mesh.hpp"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/ModRoundnessT.hh>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>

#include "foldkit/error.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"

namespace foldkit {

namespace {

struct DecimationTraits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<DecimationTraits>;

OMesh to_openmesh(const TriangleMesh& in) {
  OMesh m;
  std::vector<OMesh::VertexHandle> vh;
  vh.reserve(in.vertices.size());
  for (const Vec3& p : in.vertices) vh.push_back(m.add_vertex(OMesh::Point(p.x, p.y, p.z)));
  for (int f = 0; f < in.num_faces(); ++f) {
    const Face& t = in.faces[f];
    if (!m.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid())
      throw InputError(in.name, "cannot simplify: face " + std::to_string(f) +
                                    " makes the mesh non-manifold (run it through prepare_closed_mesh)");
  }
  return m;
}

TriangleMesh from_openmesh(OMesh& m) {
  m.garbage_collection();
  TriangleMesh out;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    out.vertices.push_back({p[0], p[1], p[2]});
  }
  for (auto f : m.faces()) {
    Face t;
    int k = 0;
    for (auto v : m.fv_range(f)) t[k++] = v.idx();
    out.faces.push_back(t);
  }
  return out;
}

double min_angle_deg(const TriangleMesh& m) {
  double best = 180;
  for (const Face& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = m.vertices[f[k]], b = m.vertices[f[(k + 1) % 3]], c = m.vertices[f[(k + 2) % 3]];
      const Vec3 u = b - a, v = c - a;
      const double nu = norm(u), nv = norm(v);
      if (nu == 0 || nv == 0) return 0;
      const double cosang = std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0);
      best = std::min(best, std::acos(cosang) * 180.0 / M_PI);
    }
  return best;
}

struct Limits {
  double min_angle_deg;       // roundness veto; 0 disables it
  double max_normal_dev_deg;  // a collapse may turn a face normal at most this much
};

TriangleMesh decimate(const TriangleMesh& in, int target, const Limits& lim) {
  OMesh m = to_openmesh(in);
  using Decimater = OpenMesh::Decimater::DecimaterT<OMesh>;
  Decimater dec(m);
  OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OMesh>::Handle flipping;
  OpenMesh::Decimater::ModRoundnessT<OMesh>::Handle roundness;
  dec.add(quadric);  // the priority: quadric error, unbounded
  dec.add(flipping);
  dec.module(flipping).set_max_normal_deviation(lim.max_normal_dev_deg);
  if (lim.min_angle_deg > 0) {
    dec.add(roundness);
    dec.module(roundness).set_min_angle(static_cast<float>(lim.min_angle_deg), true);
  }
  if (!dec.initialize()) throw InputError(in.name, "the decimater could not be initialised");
  dec.decimate_to_faces(0, static_cast<std::size_t>(target));
  return from_openmesh(m);
}

// Maps each output face to the input face nearest to its centroid: output vertices are input
// vertices, so a face's centroid lies on or near the input surface region it replaces.
std::vector<int> nearest_input_faces(const TriangleMesh& input, const TriangleMesh& output) {
  using K = CGAL::Simple_cartesian<double>;
  using Triangle = K::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  std::vector<Triangle> tris;
  tris.reserve(input.faces.size());
  auto pt = [](const Vec3& p) { return K::Point_3(p.x, p.y, p.z); };
  for (const Face& f : input.faces)
    tris.emplace_back(pt(input.vertices[f[0]]), pt(input.vertices[f[1]]), pt(input.vertices[f[2]]));
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  std::vector<int> map;
  map.reserve(output.faces.size());
  for (const Face& f : output.faces) {
    const Vec3 c = (1.0 / 3.0) * (output.vertices[f[0]] + output.vertices[f[1]] + output.vertices[f[2]]);
    const auto hit = tree.closest_point_and_primitive(pt(c));
    map.push_back(static_cast<int>(hit.second - tris.cbegin()));
  }
  return map;
}

}  // namespace

SimplifyResult simplify_mesh(const TriangleMesh& mesh, const SimplifyOptions& options,
                             const ProgressCallback& progress) {
  if (options.target_faces < 4) throw UsageError("target face count must be at least 4 (a tetrahedron)");
  SimplifyResult result;
  result.input_faces = mesh.num_faces();
  if (mesh.num_faces() <= options.target_faces) {
    result.mesh = mesh;
    result.min_angle_deg = min_angle_deg(mesh);
    result.reached_target = true;
    return result;
  }
  const double a = std::max(0.0, std::min(options.min_angle_deg, 59.0));
  // From strict to permissive; the last keeps only the flip veto.
  const std::vector<Limits> schedule = {
      {a, 45}, {a, 75}, {a * 0.6, 90}, {a * 0.3, 120}, {0, 150}};
  TriangleMesh best;
  bool have_best = false;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    report(progress, "simplify", static_cast<double>(i) / schedule.size(),
           "min angle " + std::to_string(static_cast<int>(schedule[i].min_angle_deg)) + " deg, normal change " +
               std::to_string(static_cast<int>(schedule[i].max_normal_dev_deg)) + " deg");
    TriangleMesh candidate = decimate(mesh, options.target_faces, schedule[i]);
    const MeshReport r = analyze_mesh(candidate);
    if (!r.closed_manifold) continue;  // never hand on a broken mesh
    if (!have_best || candidate.num_faces() < best.num_faces()) {
      best = std::move(candidate);
      have_best = true;
    }
    if (best.num_faces() <= options.target_faces) break;
  }
  if (!have_best) throw InputError(mesh.name, "simplification could not keep the mesh a closed 2-manifold");
  report(progress, "simplify", 1.0, std::to_string(best.num_faces()) + " faces");

  const std::vector<int> nearest = nearest_input_faces(mesh, best);
  const bool has_source = mesh.source_face.size() == mesh.faces.size();
  const bool has_colors = mesh.face_colors.size() == mesh.faces.size();
  for (int f : nearest) {
    best.source_face.push_back(has_source ? mesh.source_face[f] : f);
    if (has_colors) best.face_colors.push_back(mesh.face_colors[f]);
  }
  best.name = mesh.name;
  result.min_angle_deg = min_angle_deg(best);
  result.reached_target = best.num_faces() <= options.target_faces;
  result.mesh = std::move(best);
  return result;
}

}  // namespace foldkit
