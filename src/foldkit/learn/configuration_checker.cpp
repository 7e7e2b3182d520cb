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
  // Faces live in mesh coordinates (hinge at its target angle); turn back by q - theta.
  an_.pose_with([&](int f) { return q[hinge_of_face_[f]] - an_.theta[f]; }, out);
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
