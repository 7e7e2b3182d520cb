#include "foldkit/net/spanning_tree.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <numeric>
#include <random>

#include "foldkit/error.hpp"

namespace foldkit {

TreeKind tree_kind_from_string(const std::string& s) {
  if (s == "bfs") return TreeKind::BreadthFirst;
  if (s == "dfs") return TreeKind::DepthFirst;
  if (s == "random") return TreeKind::Random;
  if (s == "steepest-edge") return TreeKind::SteepestEdge;
  throw UsageError("unknown tree kind '" + s + "' (bfs, dfs, random, steepest-edge)");
}

namespace {

Vec3 face_centroid(const TriangleMesh& m, int f) {
  const auto& t = m.faces[f];
  return (1.0 / 3.0) * (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]);
}

// Adjacency list of the dual graph restricted to a set of tree edges, then parent links by BFS.
std::vector<int> orient_forest(const MeshTopology& topo, const std::vector<int>& tree_edges, int root) {
  const int nf = static_cast<int>(topo.face_edges.size());
  std::vector<std::vector<int>> adj(nf);
  for (int e : tree_edges) {
    adj[topo.edges[e].f0].push_back(topo.edges[e].f1);
    adj[topo.edges[e].f1].push_back(topo.edges[e].f0);
  }
  std::vector<int> parent(nf, -2);
  auto bfs_from = [&](int r) {
    parent[r] = -1;
    std::deque<int> q{r};
    while (!q.empty()) {
      int f = q.front();
      q.pop_front();
      for (int g : adj[f])
        if (parent[g] == -2) {
          parent[g] = f;
          q.push_back(g);
        }
    }
  };
  // The piece root of each component: `root` for its own component, else the tree centre.
  std::vector<int> comp(nf, -1);
  for (int s = 0; s < nf; ++s) {
    if (comp[s] >= 0) continue;
    std::vector<int> members{s};
    comp[s] = s;
    for (size_t i = 0; i < members.size(); ++i)
      for (int g : adj[members[i]])
        if (comp[g] < 0) {
          comp[g] = s;
          members.push_back(g);
        }
    int r = -1;
    if (root >= 0 && root < nf && comp[root] == s) r = root;
    if (r < 0) {
      // Tree centre: the middle of a longest path (two BFS sweeps).
      auto farthest = [&](int from, std::vector<int>& prev) {
        std::vector<int> dist(nf, -1);
        prev.assign(nf, -1);
        dist[from] = 0;
        std::deque<int> q{from};
        int last = from;
        while (!q.empty()) {
          int f = q.front();
          q.pop_front();
          last = f;
          for (int g : adj[f])
            if (dist[g] < 0) {
              dist[g] = dist[f] + 1;
              prev[g] = f;
              q.push_back(g);
            }
        }
        return std::make_pair(last, dist[last]);
      };
      std::vector<int> prev;
      auto [a, da] = farthest(s, prev);
      auto [b, db] = farthest(a, prev);
      r = b;
      for (int i = 0; i < db / 2; ++i) r = prev[r];
      (void)da;
    }
    bfs_from(r);
  }
  return parent;
}

}  // namespace

std::vector<int> tree_from_crease_edges(const MeshTopology& topo, const std::vector<int>& crease_edges, int root) {
  return orient_forest(topo, crease_edges, root);
}

std::vector<int> tree_from_edge_weights(const MeshTopology& topo, const std::vector<double>& weights, int root) {
  const int ne = topo.num_edges();
  if (static_cast<int>(weights.size()) != ne) throw UsageError("tree_from_edge_weights: one weight per edge needed");
  std::vector<int> order(ne);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return weights[a] < weights[b]; });
  const int nf = static_cast<int>(topo.face_edges.size());
  std::vector<int> uf(nf);
  std::iota(uf.begin(), uf.end(), 0);
  auto find = [&](int x) {
    while (uf[x] != x) x = uf[x] = uf[uf[x]];
    return x;
  };
  std::vector<int> tree;
  tree.reserve(nf);
  for (int e : order) {
    int a = find(topo.edges[e].f0), b = find(topo.edges[e].f1);
    if (a != b) {
      uf[a] = b;
      tree.push_back(e);
    }
  }
  return orient_forest(topo, tree, root);
}

std::vector<int> spanning_tree(const TriangleMesh& mesh, const MeshTopology& topo, const SpanningTreeOptions& options) {
  const int nf = mesh.num_faces();
  if (nf == 0) return {};
  int root = options.root;
  if (root < 0 || root >= nf) {
    // The face nearest the vertex centroid: for the BFS tree that is a reasonable centre.
    Vec3 c;
    for (const auto& v : mesh.vertices) c += v;
    c = (1.0 / std::max<size_t>(1, mesh.vertices.size())) * c;
    double best = std::numeric_limits<double>::infinity();
    root = 0;
    for (int f = 0; f < nf; ++f) {
      const double d = squared_norm(face_centroid(mesh, f) - c);
      if (d < best) best = d, root = f;
    }
  }
  std::mt19937_64 rng(options.seed);
  switch (options.kind) {
    case TreeKind::Random: {
      std::uniform_real_distribution<double> u(0, 1);
      std::vector<double> w(topo.num_edges());
      for (auto& x : w) x = u(rng);
      return tree_from_edge_weights(topo, w, root);
    }
    case TreeKind::SteepestEdge: {
      // Steepest-edge unfolding (Schlickenrieder 1997): every vertex but the highest in a
      // direction c cuts its incident edge that climbs most steeply towards c. The cut edges
      // form a spanning tree of the vertices, so on a genus-0 mesh the other edges form the
      // dual spanning tree. Weights (cut = 1, crease = 0) let the MST handle other genera.
      std::normal_distribution<double> g(0, 1);
      Vec3 dir = normalized(Vec3{g(rng), g(rng), g(rng)});
      std::vector<double> w(topo.num_edges(), 0.0);
      std::vector<int> best_edge(mesh.num_vertices(), -1);
      std::vector<double> best_slope(mesh.num_vertices(), 0.0);
      for (int e = 0; e < topo.num_edges(); ++e) {
        const int a = topo.edges[e].v0, b = topo.edges[e].v1;
        const Vec3 d = mesh.vertices[b] - mesh.vertices[a];
        const double len = norm(d);
        if (len <= 0) continue;
        const double slope = dot(d, dir) / len;  // climb from a to b
        if (slope > best_slope[a]) best_slope[a] = slope, best_edge[a] = e;
        if (-slope > best_slope[b]) best_slope[b] = -slope, best_edge[b] = e;
      }
      for (int v = 0; v < mesh.num_vertices(); ++v)
        if (best_edge[v] >= 0) w[best_edge[v]] = 1.0;
      return tree_from_edge_weights(topo, w, root);
    }
    case TreeKind::BreadthFirst:
    case TreeKind::DepthFirst: {
      std::vector<int> parent(nf, -2);
      std::vector<int> tree;
      auto grow = [&](int r) {
        parent[r] = -1;
        std::deque<int> work{r};
        while (!work.empty()) {
          int f;
          if (options.kind == TreeKind::BreadthFirst) {
            f = work.front();
            work.pop_front();
          } else {
            f = work.back();
            work.pop_back();
          }
          for (int k = 0; k < 3; ++k) {
            int g = topo.neighbor(f, k);
            if (parent[g] == -2) {
              parent[g] = f;
              work.push_back(g);
            }
          }
        }
      };
      grow(root);
      for (int f = 0; f < nf; ++f)
        if (parent[f] == -2) grow(f);
      return parent;
    }
  }
  return {};
}

}  // namespace foldkit
