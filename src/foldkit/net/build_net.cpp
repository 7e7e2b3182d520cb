#include "foldkit/net/build_net.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

#include "foldkit/error.hpp"

namespace foldkit {

namespace {

Vec3 normal_of(const TriangleMesh& m, int f) {
  const auto& t = m.faces[f];
  return normalized(cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]));
}

// Local edge index of `edge` in face f.
int local_edge(const MeshTopology& topo, int f, int edge) { return topo.local_index(edge, f); }

// The mesh edge shared by two faces, or -1.
int shared_edge(const MeshTopology& topo, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (topo.neighbor(a, k) == b) return topo.face_edges[a][k];
  return -1;
}

}  // namespace

double signed_fold_angle(const TriangleMesh& mesh, int parent, int child) {
  // theta = atan2(e . (n_p x n_c), n_p . n_c), e the shared edge as ordered in the parent face.
  const auto& tp = mesh.faces[parent];
  const auto& tc = mesh.faces[child];
  int a = -1, b = -1;
  for (int k = 0; k < 3; ++k) {
    const int u = tp[k], v = tp[(k + 1) % 3];
    for (int j = 0; j < 3; ++j)
      if (tc[j] == v && tc[(j + 1) % 3] == u) a = u, b = v;
  }
  if (a < 0) return 0.0;
  const Vec3 e = normalized(mesh.vertices[b] - mesh.vertices[a]);
  const Vec3 np = normal_of(mesh, parent), nc = normal_of(mesh, child);
  return std::atan2(dot(e, cross(np, nc)), dot(np, nc));
}

std::vector<double> edge_fold_angles(const TriangleMesh& mesh, const MeshTopology& topo) {
  std::vector<double> angles(topo.num_edges(), 0.0);
  for (int e = 0; e < topo.num_edges(); ++e) {
    const MeshEdge& me = topo.edges[e];
    if (me.f0 >= 0 && me.f1 >= 0) angles[e] = signed_fold_angle(mesh, me.f0, me.f1);
  }
  return angles;
}

namespace {

// Children of each face in one array (child_start[p] .. child_start[p + 1]): a search builds
// thousands of nets, and a vector per face was most of build_net's allocations.
struct ChildLists {
  std::vector<int> start, list;
};

// Checks the parent links and sets the net's crease edges and fold angles; returns the roots and
// counts each face's children into children.start (offset by one, not yet summed).
std::vector<int> link_parents(const TriangleMesh& mesh, const MeshTopology& topo, const std::vector<int>& parent,
                              const std::vector<double>* fold_angles, Net& net, ChildLists& children) {
  const int nf = mesh.num_faces();
  std::vector<int> roots;
  for (int f = 0; f < nf; ++f) {
    const int p = parent[f];
    if (p < 0) {
      if (p != -1) throw InputError("", "parent of face " + std::to_string(f) + " is " + std::to_string(p));
      roots.push_back(f);
      continue;
    }
    if (p >= nf) throw InputError("", "parent of face " + std::to_string(f) + " out of range");
    const int e = shared_edge(topo, f, p);
    if (e < 0)
      throw InputError("", "face " + std::to_string(f) + " and its parent " + std::to_string(p) + " share no edge");
    net.parent_edge[f] = e;
    net.fold_angle[f] = fold_angles ? (*fold_angles)[e] : signed_fold_angle(mesh, p, f);
    ++children.start[p + 1];
  }
  return roots;
}

// Sums the counts of link_parents into offsets and fills the children in face order.
void fill_child_lists(const std::vector<int>& parent, ChildLists& children) {
  const int nf = static_cast<int>(parent.size());
  std::vector<int>& child_start = children.start;
  for (int f = 0; f < nf; ++f) child_start[f + 1] += child_start[f];
  children.list.resize(child_start[nf]);
  std::vector<int> fill(child_start.begin(), child_start.end() - 1);
  for (int f = 0; f < nf; ++f)
    if (parent[f] >= 0) children.list[fill[parent[f]]++] = f;
}

// Root frame: u along its first edge, v = n x u, so the flat triangle stays counter-clockwise.
void place_root(const TriangleMesh& mesh, int r, Net& net) {
  const auto& t = mesh.faces[r];
  const Vec3 p0 = mesh.vertices[t[0]];
  const Vec3 u = normalized(mesh.vertices[t[1]] - p0);
  const Vec3 v = cross(normal_of(mesh, r), u);
  for (int k = 0; k < 3; ++k) {
    const Vec3 d = mesh.vertices[t[k]] - p0;
    net.flat[r][k] = Vec2{dot(d, u), dot(d, v)};
  }
}

// Unfolds child c of the placed face p across their shared edge e.
inline void place_child(const TriangleMesh& mesh, const MeshTopology& topo, int p, int c, int e,
                        std::vector<FlatTriangle>& flat) {
  const int kp = local_edge(topo, p, e), kc = local_edge(topo, c, e);
  const int a = mesh.faces[p][kp], b = mesh.faces[p][(kp + 1) % 3];
  const int rv = mesh.faces[c][(kc + 2) % 3];
  const Vec2 A = flat[p][kp], B = flat[p][(kp + 1) % 3];
  const Vec3 ab = mesh.vertices[b] - mesh.vertices[a];
  const Vec3 ar = mesh.vertices[rv] - mesh.vertices[a];
  const double len3 = norm(ab);
  const double along = dot(ar, ab) / len3;
  const double perp = norm(ar - (along / len3) * ab);
  const Vec2 e2 = (1.0 / norm(B - A)) * (B - A);
  const Vec2 right{e2.y, -e2.x};  // the child lies right of a->b: left of its own b->a
  flat[c][kc] = B;
  flat[c][(kc + 1) % 3] = A;
  flat[c][(kc + 2) % 3] = A + along * e2 + perp * right;
}

// Places the faces below the placed root piece[0], breadth first, appending them to `piece`.
void unfold_piece(const TriangleMesh& mesh, const MeshTopology& topo, const ChildLists& children, Net& net,
                  std::vector<char>& placed, std::vector<int>& piece) {
  for (size_t i = 0; i < piece.size(); ++i) {
    const int p = piece[i];
    for (int i_c = children.start[p]; i_c < children.start[p + 1]; ++i_c) {
      const int c = children.list[i_c];
      if (placed[c]) throw InputError("", "parent links form a cycle at face " + std::to_string(c));
      place_child(mesh, topo, p, c, net.parent_edge[c], net.flat);
      placed[c] = 1;
      piece.push_back(c);
    }
  }
}

// Each face's piece root, the walks up memoised.
std::vector<int> roots_of(const std::vector<int>& parent) {
  const int nf = static_cast<int>(parent.size());
  std::vector<int> root(nf, -1), path;
  for (int f = 0; f < nf; ++f) {
    int g = f;
    path.clear();
    while (root[g] < 0 && parent[g] >= 0) path.push_back(g), g = parent[g];
    if (root[g] < 0) root[g] = g;
    for (int h : path) root[h] = root[g];
  }
  return root;
}

// shift_pieces for a forest of one tree (a search's net): the same operations on the same
// values (the piece's box starts at x = 0 + 0, y = 0), without the walks to the root.
std::vector<FlatTriangle> shift_one_piece(const std::vector<FlatTriangle>& unshifted) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double minx = kInf, miny = kInf;
  for (const FlatTriangle& t : unshifted)
    for (const Vec2& q : t) minx = std::min(minx, q.x), miny = std::min(miny, q.y);
  const double shift_x = 0;  // the first piece's, as shift_pieces adds it
  std::vector<FlatTriangle> flat(unshifted.size());
  for (size_t f = 0; f < unshifted.size(); ++f)
    for (int k = 0; k < 3; ++k) flat[f][k] = Vec2{unshifted[f][k].x - minx + shift_x, unshifted[f][k].y - miny};
  return flat;
}

// Places the pieces side by side along +x in the order of their roots (face order), each moved
// so that its box starts at the previous piece's end plus the gap, at y = 0. build_net and
// relayout_after_swap both end here, so their layouts agree to the bit.
std::vector<FlatTriangle> shift_pieces(const std::vector<int>& parent, const std::vector<FlatTriangle>& unshifted,
                                       double piece_gap_mm) {
  const int nf = static_cast<int>(parent.size());
  if (std::count_if(parent.begin(), parent.end(), [](int p) { return p < 0; }) == 1) return shift_one_piece(unshifted);
  const std::vector<int> root = roots_of(parent);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  struct Extent {
    double minx = kInf, maxx = -kInf, miny = kInf, shift_x = 0;
  };
  std::vector<Extent> extent(nf);  // by root
  for (int f = 0; f < nf; ++f) {
    Extent& x = extent[root[f]];
    for (const Vec2& q : unshifted[f])
      x.minx = std::min(x.minx, q.x), x.maxx = std::max(x.maxx, q.x), x.miny = std::min(x.miny, q.y);
  }
  double next_x = 0;
  for (int r = 0; r < nf; ++r)
    if (parent[r] < 0) {
      extent[r].shift_x = next_x;
      next_x += (extent[r].maxx - extent[r].minx) + piece_gap_mm;
    }
  std::vector<FlatTriangle> flat(nf);
  for (int f = 0; f < nf; ++f) {
    const Extent& x = extent[root[f]];
    for (int k = 0; k < 3; ++k) flat[f][k] = Vec2{unshifted[f][k].x - x.minx + x.shift_x, unshifted[f][k].y - x.miny};
  }
  return flat;
}

}  // namespace

Net build_net(const TriangleMesh& mesh, const MeshTopology& topo, const std::vector<int>& parent, double piece_gap_mm,
              const std::vector<double>* fold_angles, std::vector<FlatTriangle>* unshifted) {
  const int nf = mesh.num_faces();
  if (static_cast<int>(parent.size()) != nf)
    throw InputError(
        "", "parent list has " + std::to_string(parent.size()) + " entries for " + std::to_string(nf) + " faces");
  Net net;
  net.mesh = mesh;
  net.parent = parent;
  net.parent_edge.assign(nf, -1);
  net.fold_angle.assign(nf, 0.0);
  net.flat.assign(nf, FlatTriangle{});

  ChildLists children;
  children.start.assign(nf + 1, 0);
  const std::vector<int> roots = link_parents(mesh, topo, parent, fold_angles, net, children);
  fill_child_lists(parent, children);

  std::vector<char> placed(nf, 0);
  for (int r : roots) {
    place_root(mesh, r, net);
    placed[r] = 1;
    std::vector<int> piece{r};
    unfold_piece(mesh, topo, children, net, placed, piece);
  }
  for (int f = 0; f < nf; ++f)
    if (!placed[f]) throw InputError("", "parent links form a cycle through face " + std::to_string(f));
  // A piece is unfolded from its own faces only, so the pieces are shifted apart afterwards.
  if (unshifted) *unshifted = net.flat;
  net.flat = shift_pieces(parent, net.flat, piece_gap_mm);
  return net;
}

std::vector<FlatTriangle> relayout_after_swap(const TriangleMesh& mesh, const MeshTopology& topo,
                                              const std::vector<int>& parent, const std::vector<int>& side,
                                              std::vector<FlatTriangle>& unshifted, double piece_gap_mm) {
  const int nf = mesh.num_faces();
  if (static_cast<int>(parent.size()) != nf || static_cast<int>(side.size()) != nf ||
      static_cast<int>(unshifted.size()) != nf)
    throw InputError("", "relayout_after_swap: parent, side and layout must have one entry per face");
  // The moved faces, each after its parent: walk up to a face already placed (or of the other
  // side, which keeps its corners) and place the walk top down.
  std::vector<char> fresh(nf, 0);
  std::vector<int> path;
  for (int f = 0; f < nf; ++f) {
    path.clear();
    for (int g = f; g >= 0 && side[g] == 1 && !fresh[g]; g = parent[g]) {
      if (parent[g] < 0 || static_cast<int>(path.size()) >= nf)
        throw InputError("", "relayout_after_swap: side 1 holds a root or a cycle");
      path.push_back(g);
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      const int c = *it, e = shared_edge(topo, c, parent[c]);
      if (e < 0) throw InputError("", "face " + std::to_string(c) + " and its parent share no edge");
      place_child(mesh, topo, parent[c], c, e, unshifted);
      fresh[c] = 1;
    }
  }
  return shift_pieces(parent, unshifted, piece_gap_mm);
}

std::vector<bool> crease_mask(const Net& net, const MeshTopology& topo) {
  std::vector<bool> crease(topo.num_edges(), false);
  for (int e : net.parent_edge)
    if (e >= 0) crease[e] = true;
  return crease;
}

}  // namespace foldkit
