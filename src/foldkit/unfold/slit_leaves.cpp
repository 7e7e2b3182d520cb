#include "foldkit/unfold/slit_leaves.hpp"

#include <algorithm>
#include <cmath>

namespace foldkit {

double slit_tab_room(double defect, double edge_length) {
  // A 45-degree trapezoid on [s0 L, L] with its top keeping 15 % of its base is at most
  // 0.425 (1 - s0) L tall; its top corner near the leaf, at (s0 L + h, h) from the leaf along
  // the edge, must stay below the other copy of the edge, the line at angle `defect`.
  constexpr double kHalfBase = 0.5 * (1 - 0.15);
  if (!(defect > 0) || !(edge_length > 0)) return 0;
  if (defect >= M_PI / 4) return kHalfBase * edge_length;
  const double t = std::tan(defect), k = t / (1 - t);
  return kHalfBase * k / (k + kHalfBase) * edge_length;
}

SlitCounter::SlitCounter(const TriangleMesh& mesh, const MeshTopology& topo, const SlitOptions& options)
    : topo_(&topo), defect_(vertex_defects(mesh)) {
  vertex_edges_.assign(mesh.vertices.size(), {});
  edge_length_.resize(topo.num_edges());
  for (int e = 0; e < topo.num_edges(); ++e) {
    const MeshEdge& me = topo.edges[e];
    vertex_edges_[me.v0].push_back(e);
    vertex_edges_[me.v1].push_back(e);
    edge_length_[e] = norm(mesh.vertices[me.v1] - mesh.vertices[me.v0]);
  }
  tab_height_ = options.tab_height;
  if (!(tab_height_ > 0) && !edge_length_.empty()) {
    std::vector<double> sorted = edge_length_;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    tab_height_ = 0.15 * sorted[sorted.size() / 2];
  }
}

bool SlitCounter::narrow_at(int vertex, const std::vector<char>& crease, int opened, int closed) const {
  int cuts = 0, last = -1;
  for (int e : vertex_edges_[vertex]) {
    const bool is_crease = e == opened ? false : e == closed ? true : crease[e] != 0;
    if (!is_crease) ++cuts, last = e;
    if (cuts > 1) return false;
  }
  return cuts == 1 && slit_tab_room(defect_[vertex], edge_length_[last]) < tab_height_;
}

std::vector<Slit> SlitCounter::narrow_slits(const std::vector<char>& crease) const {
  std::vector<Slit> out;
  for (int v = 0; v < static_cast<int>(vertex_edges_.size()); ++v)
    if (narrow_at(v, crease, -1, -1)) {
      Slit s;
      s.vertex = v;
      for (int e : vertex_edges_[v])
        if (!crease[e]) s.edge = e;
      s.room = slit_tab_room(defect_[v], edge_length_[s.edge]);
      out.push_back(s);
    }
  return out;
}

int SlitCounter::count_narrow(const std::vector<char>& crease) const {
  int n = 0;
  for (int v = 0; v < static_cast<int>(vertex_edges_.size()); ++v) n += narrow_at(v, crease, -1, -1);
  return n;
}

int SlitCounter::swap_delta(const std::vector<char>& crease, int opened, int closed) const {
  const MeshEdge &a = topo_->edges[opened], &b = topo_->edges[closed];
  int touched[4] = {a.v0, a.v1, b.v0, b.v1};
  std::sort(touched, touched + 4);
  int delta = 0;
  for (int i = 0; i < 4; ++i) {
    if (i > 0 && touched[i] == touched[i - 1]) continue;
    delta += static_cast<int>(narrow_at(touched[i], crease, opened, closed)) -
             static_cast<int>(narrow_at(touched[i], crease, -1, -1));
  }
  return delta;
}

}  // namespace foldkit
