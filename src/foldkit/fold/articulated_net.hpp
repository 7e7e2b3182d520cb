// A net seen as a tree-shaped articulated robot: one revolute joint per crease, the root face
// of each piece fixed. Precomputes what the path checks need (hinge axes, chain lengths for
// the speed bounds, net-vertex groups, ancestors) and poses the net at any path time t.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "foldkit/fold/triangle_distance.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

// Linear: every hinge at t * theta. Uniform: every hinge turns at the same rate max|theta| and
// stops at its target (t_i = |theta_i| / max|theta|).
enum class FoldPath { Linear, Uniform };
FoldPath fold_path_from_string(const std::string& s);  // "linear" | "uniform"
const char* to_string(FoldPath p);

// A rigid motion x -> R x + T (R row-major).
struct Rigid {
  double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 T;
  Vec3 apply(Vec3 p) const {
    return {R[0] * p.x + R[1] * p.y + R[2] * p.z + T.x, R[3] * p.x + R[4] * p.y + R[5] * p.z + T.y,
            R[6] * p.x + R[7] * p.y + R[8] * p.z + T.z};
  }
};

struct ArticulatedNet {
  int num_faces = 0;
  std::vector<int> parent;  // -1 at roots
  std::vector<int> order;   // parents before children
  std::vector<int> depth;
  std::vector<int> piece;
  std::vector<Vec3> axis_point;  // a point of the hinge to the parent (mesh coordinates)
  std::vector<Vec3> axis_dir;    // unit direction of the hinge, as ordered in the parent face
  std::vector<double> theta;     // signed target angle of the hinge
  double max_abs_theta = 0;
  std::vector<Triangle3> rest;    // each face at its mesh position (its local frame)
  std::vector<Triangle3> shrunk;  // rest, moved inwards by the face shrink
  // Speed-bound data (foldability.md): chain length from the root to the hinge midpoint m_F,
  // and the largest distance of F's corners from m_F.
  std::vector<double> chain_length;
  std::vector<double> reach;
  // Net vertex of each corner: corners of faces joined by creases through a mesh vertex share it.
  std::vector<std::array<int, 3>> net_vertex;
  std::vector<std::vector<int>> up;  // binary-lifting ancestor table, up[j][f]
  double size = 1;                   // bounding-box diagonal of the mesh (mm)

  int lca(int a, int b) const;
  // Hinge progress s_c(t) in [0,1] on the given path.
  double progress(FoldPath path, int face, double t) const;
  // Largest hinge rate |d(angle)/dt| of `face` anywhere on [t0, t1].
  double rate(FoldPath path, int face, double t0, double t1) const;
  // Pose at time t: one rigid motion per face (mesh coordinates -> world).
  void pose(FoldPath path, double t, std::vector<Rigid>& out) const;
  // Pose for arbitrary hinge angles: `turn(f)` is the rotation (rad) applied at f's hinge,
  // relative to its mesh position (so 0 everywhere is the folded mesh, -theta the flat net).
  template <class TurnOfFace>
  void pose_with(TurnOfFace turn, std::vector<Rigid>& out) const {
    out.resize(num_faces);
    for (int f : order) {
      if (parent[f] < 0) out[f] = Rigid{};
      else compose_hinge(f, turn(f), out);
    }
  }
  // out[f] = out[parent] * rotation about f's hinge by phi.
  void compose_hinge(int f, double phi, std::vector<Rigid>& out) const;
};

// `shrink_offset_mm` moves every face inwards for `shrunk` (see CertifyOptions).
ArticulatedNet make_articulated_net(const Net& net, double shrink_offset_mm);

inline Triangle3 transform(const Rigid& m, const Triangle3& t) { return {m.apply(t[0]), m.apply(t[1]), m.apply(t[2])}; }

}  // namespace foldkit
