#include "foldkit/learn/configuration_checker.hpp"

#include <algorithm>
#include <cmath>

#include "foldkit/fold/triangle_distance.hpp"
#include "foldkit/net/flat_overlap.hpp"

namespace foldkit {

ConfigurationChecker::ConfigurationChecker(const Net& net, double shrink_relative)
    : an_(make_articulated_net(net, 0.0)) {
  an_ = make_articulated_net(net, shrink_relative * an_.size);
  hinge_of_face_.assign(net.num_faces(), -1);
  for (int f = 0; f < net.num_faces(); ++f)
    if (net.parent[f] >= 0) {
      hinge_of_face_[f] = static_cast<int>(hinge_face_.size());
      hinge_face_.push_back(f);
    }
  flat_overlaps_ = !foldkit::flat_overlaps(net).empty();
}

std::vector<double> ConfigurationChecker::folded() const {
  std::vector<double> q;
  q.reserve(hinge_face_.size());
  for (int f : hinge_face_) q.push_back(an_.theta[f]);
  return q;
}

void ConfigurationChecker::pose(const double* q, std::vector<Rigid>& out) const {
  out.resize(an_.num_faces);
  for (int f : an_.order) {
    if (an_.parent[f] < 0) {
      out[f] = Rigid{};
      continue;
    }
    // Faces live in mesh coordinates (hinge at its target angle); turn back by q - theta.
    const double phi = q[hinge_of_face_[f]] - an_.theta[f];
    const double c = std::cos(phi), s = std::sin(phi), C = 1 - c;
    const Vec3 e = an_.axis_dir[f];
    const double X[9] = {c + e.x * e.x * C,       e.x * e.y * C - e.z * s, e.x * e.z * C + e.y * s,
                         e.y * e.x * C + e.z * s, c + e.y * e.y * C,       e.y * e.z * C - e.x * s,
                         e.z * e.x * C - e.y * s, e.z * e.y * C + e.x * s, c + e.z * e.z * C};
    const Vec3 a = an_.axis_point[f];
    const Vec3 Xa{X[0] * a.x + X[1] * a.y + X[2] * a.z, X[3] * a.x + X[4] * a.y + X[5] * a.z,
                  X[6] * a.x + X[7] * a.y + X[8] * a.z};
    const Vec3 tx = a - Xa;
    const Rigid& P = out[an_.parent[f]];
    Rigid& W = out[f];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        W.R[3 * i + j] = P.R[3 * i] * X[j] + P.R[3 * i + 1] * X[3 + j] + P.R[3 * i + 2] * X[6 + j];
    W.T = Vec3{P.R[0] * tx.x + P.R[1] * tx.y + P.R[2] * tx.z, P.R[3] * tx.x + P.R[4] * tx.y + P.R[5] * tx.z,
               P.R[6] * tx.x + P.R[7] * tx.y + P.R[8] * tx.z} +
          P.T;
  }
}

bool ConfigurationChecker::collides(const double* q) const {
  const int n = an_.num_faces;
  bool flat = true;
  for (int i = 0; i < num_hinges(); ++i) flat = flat && q[i] == 0.0;
  if (flat) return flat_overlaps_;
  thread_local std::vector<Rigid> pose_buf;
  thread_local std::vector<Triangle3> tri;
  thread_local std::vector<std::array<double, 6>> box;
  thread_local std::vector<int> order;
  pose(q, pose_buf);
  tri.resize(n);
  box.resize(n);
  order.resize(n);
  for (int f = 0; f < n; ++f) {
    tri[f] = transform(pose_buf[f], an_.shrunk[f]);
    auto& b = box[f];
    b = {tri[f][0].x, tri[f][0].y, tri[f][0].z, tri[f][0].x, tri[f][0].y, tri[f][0].z};
    for (int k = 1; k < 3; ++k) {
      b[0] = std::min(b[0], tri[f][k].x), b[1] = std::min(b[1], tri[f][k].y), b[2] = std::min(b[2], tri[f][k].z);
      b[3] = std::max(b[3], tri[f][k].x), b[4] = std::max(b[4], tri[f][k].y), b[5] = std::max(b[5], tri[f][k].z);
    }
    order[f] = f;
  }
  // Sort and sweep along x.
  std::sort(order.begin(), order.end(), [&](int a, int b) { return box[a][0] < box[b][0]; });
  for (int i = 0; i < n; ++i) {
    const int a = order[i];
    for (int j = i + 1; j < n; ++j) {
      const int b = order[j];
      if (box[b][0] > box[a][3]) break;
      if (box[b][1] > box[a][4] || box[a][1] > box[b][4] || box[b][2] > box[a][5] || box[a][2] > box[b][5]) continue;
      if (an_.parent[a] == b || an_.parent[b] == a) continue;
      if (an_.piece[a] != an_.piece[b]) continue;
      if (triangles_intersect(tri[a], tri[b])) return true;
    }
  }
  return false;
}

}  // namespace foldkit
