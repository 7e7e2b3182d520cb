#include "foldkit/learn/net_features.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

#include "foldkit/fold/articulated_net.hpp"

namespace foldkit {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

double edge_length(const TriangleMesh& mesh, const MeshEdge& e) {
  return norm(mesh.vertices[e.v1] - mesh.vertices[e.v0]);
}

Vec2 flat_centroid(const FlatTriangle& t) { return (1.0 / 3.0) * (t[0] + t[1] + t[2]); }

int corner_of(const Net& net, int f, int v) {
  for (int k = 0; k < 3; ++k)
    if (net.mesh.faces[f][k] == v) return k;
  return -1;
}

double triangle_area(const FlatTriangle& t) { return 0.5 * std::abs(cross(t[1] - t[0], t[2] - t[0])); }

double hull_area(const Net& net) {
  std::vector<Kernel::Point_2> pts, hull;
  pts.reserve(3 * net.flat.size());
  for (const auto& t : net.flat)
    for (const Vec2& q : t) pts.emplace_back(q.x, q.y);
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  double a = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const auto& p = hull[i];
    const auto& q = hull[(i + 1) % hull.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(a);
}

struct CutMeasures {
  double cut = 0, border = 0;
  int cut_edges = 0, border_edges = 0;
};

// A cut edge can be "zipped" when its two copies meet at a net vertex (the fan around one of its
// endpoints is uncut from one side of the edge to the other); otherwise it is a border cut.
CutMeasures cut_measures(const Net& net, const MeshTopology& topo) {
  std::vector<char> crease(topo.num_edges(), 0);
  for (int e : net.parent_edge)
    if (e >= 0) crease[e] = 1;
  const std::vector<int> label = net_vertex_labels(net);
  CutMeasures m;
  for (int e = 0; e < topo.num_edges(); ++e) {
    if (crease[e]) continue;
    const MeshEdge& me = topo.edges[e];
    const double len = edge_length(net.mesh, me);
    m.cut += len;
    ++m.cut_edges;
    bool zipped = false;
    for (int v : {me.v0, me.v1}) {
      const int a = corner_of(net, me.f0, v), b = corner_of(net, me.f1, v);
      if (label[3 * me.f0 + a] == label[3 * me.f1 + b]) zipped = true;
    }
    if (!zipped) {
      m.border += len;
      ++m.border_edges;
    }
  }
  return m;
}

std::vector<std::vector<int>> children_of(const Net& net) {
  std::vector<std::vector<int>> ch(net.num_faces());
  for (int f = 0; f < net.num_faces(); ++f)
    if (net.parent[f] >= 0) ch[net.parent[f]].push_back(f);
  return ch;
}

// Per-crease geodesic length: distance between the flat centroids of face and parent (0 at roots).
std::vector<double> crease_lengths(const Net& net) {
  const int nf = net.num_faces();
  std::vector<double> up_len(nf, 0.0);
  for (int f = 0; f < nf; ++f)
    if (net.parent[f] >= 0) up_len[f] = norm(flat_centroid(net.flat[f]) - flat_centroid(net.flat[net.parent[f]]));
  return up_len;
}

// Depth (hops and geodesic) from the root of every face; returns the faces in BFS order.
std::vector<int> bfs_depths(const Net& net, const std::vector<std::vector<int>>& ch, const std::vector<double>& up_len,
                            std::vector<int>& depth, std::vector<double>& gdepth) {
  const int nf = net.num_faces();
  depth.assign(nf, 0);
  gdepth.assign(nf, 0.0);
  std::vector<int> order;
  for (int r : net.roots()) order.push_back(r);
  for (size_t i = 0; i < order.size(); ++i)
    for (int c : ch[order[i]]) {
      depth[c] = depth[order[i]] + 1;
      gdepth[c] = gdepth[order[i]] + up_len[c];
      order.push_back(c);
    }
  return order;
}

// Node counts by number of children, average depths and average degree of internal nodes.
void node_features(const std::vector<std::vector<int>>& ch, const std::vector<int>& depth,
                   const std::vector<double>& gdepth, NetFeatures& out) {
  const int nf = static_cast<int>(ch.size());
  double sum_depth = 0, sum_gdepth = 0;
  int internal = 0, children_total = 0;
  for (int f = 0; f < nf; ++f) {
    sum_depth += depth[f];
    sum_gdepth += gdepth[f];
    const int n = static_cast<int>(ch[f].size());
    if (n == 0) ++out.leaf_nodes;
    if (n == 1) ++out.one_degree_nodes;
    if (n == 2) ++out.two_degree_nodes;
    if (n > 0) ++internal, children_total += n;
  }
  out.avg_node_distance = sum_depth / nf;
  out.avg_node_geodesic_distance = sum_gdepth / nf;
  out.avg_node_degree = internal > 0 ? double(children_total) / internal : 0;
}

// Branches: from each leaf up to the nearest ancestor with two or more children (or the root).
void branch_features(const Net& net, const std::vector<std::vector<int>>& ch, const std::vector<double>& up_len,
                     NetFeatures& out) {
  double sum_branch = 0, sum_gbranch = 0;
  int branches = 0;
  for (int f = 0; f < net.num_faces(); ++f) {
    if (!ch[f].empty() || net.parent[f] < 0) continue;
    int hops = 0;
    double g = 0;
    int v = f;
    while (net.parent[v] >= 0) {
      g += up_len[v];
      ++hops;
      v = net.parent[v];
      if (ch[v].size() >= 2) break;
    }
    sum_branch += hops;
    sum_gbranch += g;
    ++branches;
  }
  out.avg_branch_length = branches > 0 ? sum_branch / branches : 0;
  out.avg_geodesic_branch_length = branches > 0 ? sum_gbranch / branches : 0;
}

// Diameter: longest path (hops) in each tree, by a height pass in reverse BFS order.
int tree_diameter(const std::vector<std::vector<int>>& ch, const std::vector<int>& order) {
  int diameter = 0;
  std::vector<int> height(ch.size(), 0);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int f = *it;
    int best1 = -1, best2 = -1;  // two largest child heights + 1
    for (int c : ch[f]) {
      const int h = height[c] + 1;
      if (h > best1) best2 = best1, best1 = h;
      else if (h > best2) best2 = h;
    }
    height[f] = std::max(0, best1);
    diameter = std::max(diameter, std::max(0, best1) + std::max(0, best2));
  }
  return diameter;
}

// Vertex travel: every net vertex moves from its flat position (pose at t = 0, root fixed at
// its mesh position) to its mesh position; sum of the straight-line distances.
double vertex_travel(const Net& net) {
  const int nf = net.num_faces();
  const ArticulatedNet an = make_articulated_net(net, 0.0);
  std::vector<Rigid> pose;
  an.pose(FoldPath::Linear, 0.0, pose);
  const std::vector<int> label = net_vertex_labels(net);
  std::vector<char> seen(3 * nf, 0);
  double travel = 0;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int l = label[3 * f + k];
      if (seen[l]) continue;
      seen[l] = 1;
      const Vec3 p = net.mesh.vertices[net.mesh.faces[f][k]];
      travel += norm(pose[f].apply(p) - p);
    }
  return travel;
}

}  // namespace

const char* fitness_feature_name(int k) {
  static const char* names[] = {"leaf_ratio", "cut_length", "border_cut_ratio", "hull_area_ratio"};
  return k >= 0 && k < kNumFitnessFeatures ? names[k] : "?";
}

std::vector<double> sorted_edge_lengths(const TriangleMesh& mesh, const MeshTopology& topo) {
  std::vector<double> len;
  len.reserve(topo.num_edges());
  for (const auto& e : topo.edges) len.push_back(edge_length(mesh, e));
  std::sort(len.begin(), len.end());
  return len;
}

FitnessFeatures compute_fitness_features(const Net& net, const MeshTopology& topo,
                                         const std::vector<double>& sorted_lengths_in) {
  const std::vector<double> computed =
      sorted_lengths_in.empty() ? sorted_edge_lengths(net.mesh, topo) : std::vector<double>{};
  const std::vector<double>& len = sorted_lengths_in.empty() ? computed : sorted_lengths_in;
  const int nf = net.num_faces();
  FitnessFeatures x{};
  // Leaf ratio.
  std::vector<int> nchild(nf, 0);
  for (int f = 0; f < nf; ++f)
    if (net.parent[f] >= 0) ++nchild[net.parent[f]];
  int leaves = 0;
  for (int f = 0; f < nf; ++f) leaves += nchild[f] == 0 ? 1 : 0;
  x[kLeafRatio] = nf > 0 ? double(leaves) / nf : 0;
  // Cut length between the sum of the sigma shortest and the sigma longest mesh edges.
  const CutMeasures cm = cut_measures(net, topo);
  const int sigma = cm.cut_edges;
  const double lo = std::accumulate(len.begin(), len.begin() + sigma, 0.0);
  const double hi = std::accumulate(len.end() - sigma, len.end(), 0.0);
  x[kCutLength] = hi - lo > 1e-12 * std::max(1.0, hi) ? std::clamp((cm.cut - lo) / (hi - lo), 0.0, 1.0) : 0.0;
  x[kBorderCutRatio] = cm.cut > 0 ? cm.border / cm.cut : 0;
  double area = 0;
  for (const auto& t : net.flat) area += triangle_area(t);
  const double ha = hull_area(net);
  x[kHullAreaRatio] = ha > 0 ? std::clamp(area / ha, 0.0, 1.0) : 0;
  return x;
}

NetFeatures compute_net_features(const Net& net, const MeshTopology& topo) {
  NetFeatures out;
  const int nf = net.num_faces();
  if (nf == 0) return out;
  const auto ch = children_of(net);
  const std::vector<double> up_len = crease_lengths(net);
  std::vector<int> depth;
  std::vector<double> gdepth;
  const std::vector<int> order = bfs_depths(net, ch, up_len, depth, gdepth);
  node_features(ch, depth, gdepth, out);
  branch_features(net, ch, up_len, out);
  out.diameter = tree_diameter(ch, order);
  // Cuts and areas.
  const CutMeasures cm = cut_measures(net, topo);
  out.cut_length_mm = cm.cut;
  out.border_cut_length_mm = cm.border;
  out.cut_edges = cm.cut_edges;
  out.border_cut_edges = cm.border_edges;
  out.hull_area_mm2 = hull_area(net);
  for (const auto& t : net.flat) out.net_area_mm2 += triangle_area(t);
  out.total_vertex_travel_mm = vertex_travel(net);
  out.fitness = compute_fitness_features(net, topo);
  return out;
}

}  // namespace foldkit
