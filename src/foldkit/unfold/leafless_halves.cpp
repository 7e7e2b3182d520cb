#include "foldkit/unfold/leafless_halves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foldkit/geometry/vec.hpp"

namespace foldkit {
namespace {

// The vertex of face f opposite its local edge k.
int opposite_vertex(const TriangleMesh& mesh, int f, int k) { return mesh.faces[f][(k + 2) % 3]; }

// Where face g's vertex opposite its shared edge (a, b) lands when g is unfolded about that
// edge from a face whose third vertex lies at `away` in the plane.
Vec2 unfold_apex(Vec2 pa, Vec2 pb, Vec2 away, double la, double lb) {
  const Vec2 ab = pb - pa;
  const double d = norm(ab);
  if (!(d > 0)) return pa;
  const Vec2 u = (1 / d) * ab, n{-u.y, u.x};
  const double x = (la * la - lb * lb + d * d) / (2 * d);
  const double y = std::sqrt(std::max(0.0, la * la - x * x));
  const double side = cross(u, away - pa) >= 0 ? 1 : -1;
  return pa + x * u + (-side * y) * n;
}

// One growth of the first half; its parent links, or empty when a vertex was stranded. Each
// step takes, of `tournament` random frontier steps, the one whose new vertex lands nearest
// the first face in the half's flat layout: the half grows as a round patch on the sheet
// rather than a sprawling coral, so it has a chance to fit a page.
std::vector<int> grow_half(const TriangleMesh& mesh, const MeshTopology& topo, std::mt19937_64& rng, int tournament,
                           std::vector<char>& in_half) {
  const int num_faces = static_cast<int>(mesh.faces.size());
  const int num_vertices = static_cast<int>(mesh.vertices.size());
  std::vector<int> parent(num_faces, -1);
  std::vector<char> vertex_in(num_vertices, 0);
  std::vector<Vec2> flat(num_vertices);
  in_half.assign(num_faces, 0);
  struct Step {
    int face, from;  // the face to glue on, the half's face across the shared edge
  };
  std::vector<Step> frontier;
  int vertices_in = 0;
  const auto push_neighbours = [&](int f) {
    for (int k = 0; k < 3; ++k) {
      const int g = topo.neighbor(f, k);
      if (!in_half[g]) frontier.push_back({g, f});
    }
  };
  // The step's shared edge in g (local index), or -1 when the step is no longer good: g is in
  // the half, or its third vertex is (then it would share more than the one edge).
  const auto shared_edge = [&](const Step& s) {
    if (in_half[s.face]) return -1;
    for (int k = 0; k < 3; ++k)
      if (topo.neighbor(s.face, k) == s.from) return vertex_in[opposite_vertex(mesh, s.face, k)] ? -1 : k;
    return -1;
  };
  const auto apex = [&](const Step& s, int k) {
    const int a = mesh.faces[s.face][k], b = mesh.faces[s.face][(k + 1) % 3], w = opposite_vertex(mesh, s.face, k);
    int c = -1;
    for (int i = 0; i < 3; ++i)
      if (mesh.faces[s.from][i] != a && mesh.faces[s.from][i] != b) c = mesh.faces[s.from][i];
    return unfold_apex(flat[a], flat[b], flat[c], norm(mesh.vertices[w] - mesh.vertices[a]),
                       norm(mesh.vertices[w] - mesh.vertices[b]));
  };
  const int first = static_cast<int>(rng() % num_faces);
  {
    const auto& t = mesh.faces[first];
    const Vec3 p0 = mesh.vertices[t[0]], p1 = mesh.vertices[t[1]], p2 = mesh.vertices[t[2]];
    const double l01 = norm(p1 - p0);
    flat[t[0]] = {0, 0};
    flat[t[1]] = {l01, 0};
    const double x = l01 > 0 ? dot(p2 - p0, p1 - p0) / l01 : 0;
    flat[t[2]] = {x, std::sqrt(std::max(0.0, squared_norm(p2 - p0) - x * x))};
    for (int v : t) vertex_in[v] = 1;
    vertices_in = 3;
    in_half[first] = 1;
    push_neighbours(first);
  }
  const Vec2 centre =
      (1.0 / 3) * (flat[mesh.faces[first][0]] + flat[mesh.faces[first][1]] + flat[mesh.faces[first][2]]);
  while (vertices_in < num_vertices) {
    int chosen = -1, chosen_edge = -1;
    Vec2 chosen_apex;
    double chosen_distance = std::numeric_limits<double>::infinity();
    for (int draw = 0; draw < tournament && !frontier.empty();) {
      const std::size_t i = rng() % frontier.size();
      const int k = shared_edge(frontier[i]);
      if (k < 0) {  // never good again: drop it
        frontier[i] = frontier.back();
        frontier.pop_back();
        continue;
      }
      ++draw;
      const Vec2 p = apex(frontier[i], k);
      const double distance = norm(p - centre);
      if (distance < chosen_distance)
        chosen_distance = distance, chosen = static_cast<int>(i), chosen_edge = k, chosen_apex = p;
    }
    if (chosen < 0) return {};
    const Step s = frontier[chosen];
    frontier[chosen] = frontier.back();
    frontier.pop_back();
    in_half[s.face] = 1;
    parent[s.face] = s.from;
    const int w = opposite_vertex(mesh, s.face, chosen_edge);
    vertex_in[w] = 1;
    flat[w] = chosen_apex;
    ++vertices_in;
    push_neighbours(s.face);
  }
  return parent;
}

}  // namespace

std::vector<int> leafless_halves(const TriangleMesh& mesh, const MeshTopology& topo, std::mt19937_64& rng,
                                 int tournament, int attempts) {
  const int num_faces = static_cast<int>(mesh.faces.size());
  const int num_vertices = static_cast<int>(mesh.vertices.size());
  // A sphere's triangulation has 2V - 4 faces; the half grown holds V - 2 of them.
  if (num_faces != 2 * num_vertices - 4 || num_faces < 4) return {};
  std::vector<char> in_half;
  for (int attempt = 0; attempt < attempts; ++attempt) {
    std::vector<int> parent = grow_half(mesh, topo, rng, tournament, in_half);
    if (parent.empty()) continue;
    // The other half: a breadth-first tree over its own faces, which must reach all of them
    // across exactly one edge each (it is a disk with every vertex on its rim).
    int root = -1;
    for (int f = 0; f < num_faces && root < 0; ++f)
      if (!in_half[f]) root = f;
    if (root < 0) continue;
    std::vector<char> seen(num_faces, 0);
    std::vector<int> queue{root};
    seen[root] = 1;
    int inner_edges = 0;
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const int f = queue[i];
      for (int k = 0; k < 3; ++k) {
        const int g = topo.neighbor(f, k);
        if (in_half[g]) continue;
        ++inner_edges;  // each inner edge of the half counted from both sides
        if (!seen[g]) seen[g] = 1, parent[g] = f, queue.push_back(g);
      }
    }
    const int other = num_faces - static_cast<int>(std::count(in_half.begin(), in_half.end(), 1));
    if (static_cast<int>(queue.size()) != other || inner_edges != 2 * (other - 1)) continue;
    return parent;
  }
  return {};
}

}  // namespace foldkit
