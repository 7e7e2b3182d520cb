// The certifier against an independent oracle: dense sampling of the same path with CGAL's
// exact triangle intersection. Over many nets of several meshes, the certifier must never
// call a path free where the oracle finds a collision.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "sanitizer_build.hpp"
#include "test_meshes.hpp"

namespace foldkit {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

K::Triangle_3 cgal(const Triangle3& t) {
  return {K::Point_3(t[0].x, t[0].y, t[0].z), K::Point_3(t[1].x, t[1].y, t[1].z), K::Point_3(t[2].x, t[2].y, t[2].z)};
}

// The part of a triangle's corner sector at corner k beyond `rho` (fraction of its edges) from
// the corner, with both sides turned inwards by `eps` radians: the certifier's wedge semantics
// (faces that only touch along a shared ray do not collide), as two triangles for CGAL.
std::array<Triangle3, 2> beyond_corner(const Triangle3& t, int k, double rho, double eps) {
  const Vec3 v = t[k], a = t[(k + 1) % 3], b = t[(k + 2) % 3];
  const double la = norm(a - v), lb = norm(b - v);
  const Vec3 u = normalized(a - v), w = normalized(b - v);
  const double angle = std::atan2(norm(cross(u, w)), dot(u, w));
  const double e = std::min(eps, 0.25 * angle);
  auto turn = [&](Vec3 from, Vec3 to) {  // rotate `from` towards `to` by e in their plane
    const Vec3 perp = normalized(to - dot(from, to) * from);
    return std::cos(e) * from + std::sin(e) * perp;
  };
  const Vec3 u2 = turn(u, w), w2 = turn(w, u);
  // Where the turned sides leave the triangle through its far edge ab.
  const Vec3 n = cross(a - v, b - v);
  auto exit_point = [&](Vec3 dir) {
    const double lambda = -dot(n, cross(a - v, dir)) / dot(n, cross(b - a, dir));
    return a + lambda * (b - a);
  };
  const Vec3 a2 = exit_point(u2), b2 = exit_point(w2);
  const Vec3 va = v + rho * la * u2, vb = v + rho * lb * w2;
  return {Triangle3{va, a2, b2}, Triangle3{va, b2, vb}};
}

struct OracleHit {
  int a = -1, b = -1;
  const char* kind = "";
};

// How the oracle treats each pair of faces, decided once per net from the net's definition
// (independently of the certifier's own classification).
struct OraclePair {
  int a, b;
  int ka = -1, kb = -1;  // corners at a shared net vertex (wedge pair), else -1
  bool share_mesh_vertex = false;
};

std::vector<OraclePair> oracle_pairs(const Net& net) {
  const int n = net.num_faces();
  const std::vector<int> piece = net.piece_of_face();
  // Net vertex: faces reachable from a through creases that all contain mesh vertex v.
  auto reach_around = [&](int a, int v) {
    std::vector<int> stack{a}, seen{a};
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int g = 0; g < n; ++g) {
        const bool linked = net.parent[g] == f || net.parent[f] == g;
        if (!linked || std::find(seen.begin(), seen.end(), g) != seen.end()) continue;
        const auto& fg = net.mesh.faces[g];
        if (fg[0] != v && fg[1] != v && fg[2] != v) continue;
        seen.push_back(g);
        stack.push_back(g);
      }
    }
    return seen;
  };
  std::vector<OraclePair> pairs;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (piece[a] != piece[b] || net.parent[a] == b || net.parent[b] == a) continue;
      OraclePair p{a, b};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          if (net.mesh.faces[a][i] == net.mesh.faces[b][j]) {
            p.share_mesh_vertex = true;
            const auto around = reach_around(a, net.mesh.faces[a][i]);
            if (p.ka < 0 && std::find(around.begin(), around.end(), b) != around.end()) p.ka = i, p.kb = j;
          }
      pairs.push_back(p);
    }
  return pairs;
}

// Oracle collision test of one pose: CGAL's exact triangle intersection on every pair.
bool oracle_pose_collides(const ArticulatedNet& an, const std::vector<OraclePair>& pairs,
                          const std::vector<Rigid>& pose, double shrink, double wedge_eps, OracleHit* hit) {
  const int n = an.num_faces;
  std::vector<Triangle3> posed(n), posed_shrunk(n);
  for (int f = 0; f < n; ++f) {
    posed[f] = transform(pose[f], an.rest[f]);
    posed_shrunk[f] = transform(pose[f], shrink_triangle(an.rest[f], shrink));
  }
  for (const OraclePair& p : pairs) {
    if (p.ka >= 0) {
      for (const auto& x : beyond_corner(posed[p.a], p.ka, 0.01, wedge_eps))
        for (const auto& y : beyond_corner(posed[p.b], p.kb, 0.01, wedge_eps))
          if (CGAL::do_intersect(cgal(x), cgal(y))) {
            *hit = {p.a, p.b, "wedge"};
            return true;
          }
      continue;
    }
    const auto& ta = p.share_mesh_vertex ? posed_shrunk[p.a] : posed[p.a];
    const auto& tb = p.share_mesh_vertex ? posed_shrunk[p.b] : posed[p.b];
    if (CGAL::do_intersect(cgal(ta), cgal(tb))) {
      *hit = {p.a, p.b, p.share_mesh_vertex ? "touch-at-end" : "general"};
      return true;
    }
  }
  return false;
}

std::vector<TriangleMesh> oracle_meshes() {
  std::vector<TriangleMesh> meshes{test::box_mesh(10, 14, 20), test::octahedron_mesh(), test::tetrahedron_mesh(),
                                   test::l_prism_mesh(), test::l_prism_mesh(40, 8)};
  for (const char* f : {"classic/tripod.off", "classic/star.off", "classic/cross.off"}) {
    const std::string path = std::string(FOLDKIT_SHARED_MODELS) + "/" + f;
    if (std::filesystem::exists(path)) meshes.push_back(prepare_closed_mesh(load_mesh(path), path));
  }
  return meshes;
}

TEST(Oracle, CertifiedFreeNetsNeverCollideUnderDenseExactSampling) {
  int nets = 0, free_nets = 0, oracle_checked = 0, disagreements = 0, agree_collide = 0, conservative = 0;
  const int samples = 240;
  // 4000 nets take 25 s in a release build and 5 minutes under ASan+UBSan; there 1120 nets
  // (still over 400 certified free) run the same certifier and oracle code.
  const std::uint64_t seeds = test::kSanitizerBuild ? 30 : 120;
  for (const TriangleMesh& mesh : oracle_meshes()) {
    const MeshTopology topo = build_topology(mesh);
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      for (TreeKind kind : {TreeKind::Random, TreeKind::SteepestEdge, TreeKind::DepthFirst}) {
        if (kind == TreeKind::DepthFirst && seed > 10) continue;
        SpanningTreeOptions so{kind, seed, static_cast<int>(seed % mesh.num_faces())};
        const Net net = build_net(mesh, topo, spanning_tree(mesh, topo, so));
        for (FoldPath path : {FoldPath::Linear, FoldPath::Uniform}) {
          ++nets;
          CertifyOptions co;
          const CertifyResult r = certify_path(net, path, co);
          const bool free = r.verdict.status == PathVerdict::Status::Free;
          free_nets += free;
          // The oracle is expensive: run it on every certified-free net and on a few others.
          if (!free && seed % 10 != 0) continue;
          if (!r.flat_overlaps.empty()) continue;
          ++oracle_checked;
          const ArticulatedNet an = make_articulated_net(net, 0);
          const std::vector<OraclePair> pairs = oracle_pairs(net);
          bool oracle_collides = false;
          std::vector<Rigid> pose;
          OracleHit hit;
          double hit_time = 0;
          for (int k = 1; k < samples && !oracle_collides; ++k) {
            hit_time = static_cast<double>(k) / samples;
            an.pose(path, hit_time, pose);
            oracle_collides =
                oracle_pose_collides(an, pairs, pose, co.face_shrink_relative * an.size, co.wedge_shrink_rad, &hit);
          }
          if (free && oracle_collides) {
            ++disagreements;
            ADD_FAILURE() << mesh.name << " seed " << seed << " path " << to_string(path)
                          << ": certified free but the oracle finds a " << hit.kind << " collision of faces " << hit.a
                          << " and " << hit.b << " at t = " << hit_time;
          }
          if (!free && oracle_collides) ++agree_collide;
          if (!free && !oracle_collides) ++conservative;
        }
      }
    }
  }
  std::printf(
      "oracle: %d nets on %zu meshes, %d certified free, %d oracle-checked (%d samples each), "
      "%d both collide, %d called colliding but oracle-free, %d false free\n",
      nets, oracle_meshes().size(), free_nets, oracle_checked, samples, agree_collide, conservative, disagreements);
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(free_nets, 100);  // the comparison must cover many free verdicts to mean anything
}

}  // namespace
}  // namespace foldkit
