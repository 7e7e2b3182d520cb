#include "foldkit/net/net.hpp"

#include <numeric>
#include <stdexcept>

namespace foldkit {

const char* to_string(PathVerdict::Status s) {
  switch (s) {
    case PathVerdict::Status::NotChecked: return "not_checked";
    case PathVerdict::Status::Free: return "free";
    case PathVerdict::Status::Collides: return "collides";
    case PathVerdict::Status::Unknown: return "unknown";
  }
  return "unknown";
}

PathVerdict::Status path_status_from_string(const std::string& s) {
  if (s == "not_checked") return PathVerdict::Status::NotChecked;
  if (s == "free") return PathVerdict::Status::Free;
  if (s == "collides") return PathVerdict::Status::Collides;
  if (s == "unknown") return PathVerdict::Status::Unknown;
  throw std::invalid_argument("unknown path status '" + s + "'");
}

std::vector<int> Net::roots() const {
  std::vector<int> r;
  for (int f = 0; f < static_cast<int>(parent.size()); ++f)
    if (parent[f] < 0) r.push_back(f);
  return r;
}

std::vector<int> Net::piece_of_face() const { return piece_of_forest(parent); }

std::vector<int> piece_of_forest(const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> piece(n, -1);
  int next = 0;
  for (int f = 0; f < n; ++f)
    if (parent[f] < 0) piece[f] = next++;
  // Walk up to a face whose piece is known; parent links form a forest (validated on load).
  for (int f = 0; f < n; ++f) {
    int g = f;
    std::vector<int> path;
    while (piece[g] < 0) {
      path.push_back(g);
      g = parent[g];
    }
    for (int h : path) piece[h] = piece[g];
  }
  return piece;
}

std::vector<int> net_vertex_labels(const Net& net) {
  const int nf = net.num_faces();
  std::vector<int> uf(3 * nf);
  std::iota(uf.begin(), uf.end(), 0);
  auto find = [&](int x) {
    while (uf[x] != x) x = uf[x] = uf[uf[x]];
    return x;
  };
  // Union the corners joined by each crease at both of its endpoints.
  for (int f = 0; f < nf; ++f) {
    const int p = net.parent[f];
    if (p < 0) continue;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        if (net.mesh.faces[f][k] == net.mesh.faces[p][j]) uf[find(3 * f + k)] = find(3 * p + j);
  }
  for (int i = 0; i < 3 * nf; ++i) uf[i] = find(i);
  return uf;
}

}  // namespace foldkit
