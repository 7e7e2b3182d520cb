#include "foldkit/fold/articulated_net.hpp"

#include <algorithm>
#include <cmath>

#include "foldkit/error.hpp"

namespace foldkit {

FoldPath fold_path_from_string(const std::string& s) {
  if (s == "linear") return FoldPath::Linear;
  if (s == "uniform") return FoldPath::Uniform;
  throw UsageError("unknown folding path '" + s + "' (linear, uniform)");
}

const char* to_string(FoldPath p) { return p == FoldPath::Linear ? "linear" : "uniform"; }

int ArticulatedNet::lca(int a, int b) const {
  if (depth[a] < depth[b]) std::swap(a, b);
  int diff = depth[a] - depth[b];
  for (int j = 0; diff; ++j, diff >>= 1)
    if (diff & 1) a = up[j][a];
  if (a == b) return a;
  for (int j = static_cast<int>(up.size()) - 1; j >= 0; --j)
    if (up[j][a] != up[j][b]) a = up[j][a], b = up[j][b];
  return up[0][a];
}

double ArticulatedNet::progress(FoldPath path, int face, double t) const {
  if (path == FoldPath::Linear) return t;
  const double a = std::abs(theta[face]);
  if (a <= 0) return 1.0;
  return std::min(1.0, t * max_abs_theta / a);
}

double ArticulatedNet::rate(FoldPath path, int face, double t0, double t1) const {
  const double a = std::abs(theta[face]);
  if (path == FoldPath::Linear) return a;
  if (a <= 0 || max_abs_theta <= 0) return 0.0;
  const double stop = a / max_abs_theta;
  return t0 < stop ? max_abs_theta : 0.0;
}

void ArticulatedNet::pose(FoldPath path, double t, std::vector<Rigid>& out) const {
  pose_with([&](int f) { return (progress(path, f, t) - 1.0) * theta[f]; }, out);
}

void ArticulatedNet::compose_hinge(int f, double phi, std::vector<Rigid>& out) const {
  // X = rotation about the hinge line by phi; W_f = W_parent * X.
  const double c = std::cos(phi), s = std::sin(phi), C = 1 - c;
  const Vec3 e = axis_dir[f];
  const double X[9] = {c + e.x * e.x * C,       e.x * e.y * C - e.z * s, e.x * e.z * C + e.y * s,
                       e.y * e.x * C + e.z * s, c + e.y * e.y * C,       e.y * e.z * C - e.x * s,
                       e.z * e.x * C - e.y * s, e.z * e.y * C + e.x * s, c + e.z * e.z * C};
  const Vec3 a = axis_point[f];
  const Vec3 Xa{X[0] * a.x + X[1] * a.y + X[2] * a.z, X[3] * a.x + X[4] * a.y + X[5] * a.z,
                X[6] * a.x + X[7] * a.y + X[8] * a.z};
  const Vec3 tx = a - Xa;  // X(p) = X p + (a - X a)
  const Rigid& P = out[parent[f]];
  Rigid& W = out[f];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      W.R[3 * i + j] = P.R[3 * i] * X[j] + P.R[3 * i + 1] * X[3 + j] + P.R[3 * i + 2] * X[6 + j];
  W.T = Vec3{P.R[0] * tx.x + P.R[1] * tx.y + P.R[2] * tx.z, P.R[3] * tx.x + P.R[4] * tx.y + P.R[5] * tx.z,
             P.R[6] * tx.x + P.R[7] * tx.y + P.R[8] * tx.z} +
        P.T;
}

ArticulatedNet make_articulated_net(const Net& net, double shrink_offset_mm) {
  ArticulatedNet an;
  const int nf = net.num_faces();
  an.num_faces = nf;
  an.parent = net.parent;
  an.piece = net.piece_of_face();
  an.theta = net.fold_angle;
  an.depth.assign(nf, 0);
  an.axis_point.assign(nf, Vec3{});
  an.axis_dir.assign(nf, Vec3{});
  an.chain_length.assign(nf, 0);
  an.reach.assign(nf, 0);
  an.rest.resize(nf);
  an.shrunk.resize(nf);
  const auto& V = net.mesh.vertices;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& v : V) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  an.size = V.empty() ? 1.0 : std::max(norm(hi - lo), 1e-9);
  for (int f = 0; f < nf; ++f) {
    const Face& t = net.mesh.faces[f];
    an.rest[f] = {V[t[0]], V[t[1]], V[t[2]]};
    an.shrunk[f] = shrink_triangle(an.rest[f], shrink_offset_mm);
    an.max_abs_theta = std::max(an.max_abs_theta, std::abs(an.theta[f]));
  }

  // Children lists and a parents-first order.
  std::vector<std::vector<int>> children(nf);
  for (int f = 0; f < nf; ++f)
    if (an.parent[f] >= 0) children[an.parent[f]].push_back(f);
  for (int f = 0; f < nf; ++f)
    if (an.parent[f] < 0) an.order.push_back(f);
  for (size_t i = 0; i < an.order.size(); ++i)
    for (int c : children[an.order[i]]) an.order.push_back(c);
  if (static_cast<int>(an.order.size()) != nf) throw InputError("", "net parent links are not a forest");

  // Hinge axes: the shared edge as ordered in the parent face.
  std::vector<Vec3> mid(nf);
  for (int f : an.order) {
    const int p = an.parent[f];
    const Face& tf = net.mesh.faces[f];
    if (p < 0) {
      mid[f] = (1.0 / 3.0) * (V[tf[0]] + V[tf[1]] + V[tf[2]]);
    } else {
      const Face& tp = net.mesh.faces[p];
      int a = -1, b = -1;
      for (int k = 0; k < 3 && a < 0; ++k)
        for (int j = 0; j < 3; ++j)
          if (tf[j] == tp[(k + 1) % 3] && tf[(j + 1) % 3] == tp[k]) {
            a = tp[k], b = tp[(k + 1) % 3];
            break;
          }
      if (a < 0) throw InputError("", "face " + std::to_string(f) + " shares no edge with its parent");
      an.axis_point[f] = V[a];
      an.axis_dir[f] = normalized(V[b] - V[a]);
      mid[f] = 0.5 * (V[a] + V[b]);
      an.depth[f] = an.depth[p] + 1;
      an.chain_length[f] = an.chain_length[p] + norm(mid[f] - mid[p]);
    }
    for (int k = 0; k < 3; ++k) an.reach[f] = std::max(an.reach[f], norm(V[tf[k]] - mid[f]));
  }

  // Binary lifting.
  int levels = 1;
  while ((1 << levels) < nf) ++levels;
  an.up.assign(levels, std::vector<int>(nf));
  for (int f = 0; f < nf; ++f) an.up[0][f] = an.parent[f] < 0 ? f : an.parent[f];
  for (int j = 1; j < levels; ++j)
    for (int f = 0; f < nf; ++f) an.up[j][f] = an.up[j - 1][an.up[j - 1][f]];

  const std::vector<int> label = net_vertex_labels(net);
  an.net_vertex.assign(nf, {0, 0, 0});
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) an.net_vertex[f][k] = label[3 * f + k];
  return an;
}

}  // namespace foldkit
