// Repair is deliberately conservative: weld what coincides, drop what has no area or repeats a
// face, orient consistently where the surface allows it, turn closed shells outward. Anything
// else (holes, non-manifold edges) is reported, never guessed at: a paper net of a guessed
// surface would fold into something the user did not model.
#include "foldkit/mesh/prepare_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "foldkit/error.hpp"

namespace foldkit {

namespace {

struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// One use of an undirected edge by a face: forward when the face runs lo -> hi.
struct EdgeUse {
  int face;
  int local;  // local edge index k: faces[face][k] -> faces[face][(k+1)%3]
  bool forward;
};

using EdgeUses = std::unordered_map<std::uint64_t, std::vector<EdgeUse>>;

EdgeUses collect_edges(const TriangleMesh& m) {
  EdgeUses uses;
  uses.reserve(m.faces.size() * 2);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.faces[f][k], b = m.faces[f][(k + 1) % 3];
      if (a == b) continue;
      uses[edge_key(a, b)].push_back({f, k, a < b});
    }
  return uses;
}

// Face components through shared (undirected) edges; labels ordered by first face.
std::vector<int> face_components(const TriangleMesh& m, const EdgeUses& uses, int& count) {
  DisjointSets ds(m.faces.size());
  for (const auto& [key, list] : uses)
    for (std::size_t i = 1; i < list.size(); ++i) ds.unite(list[0].face, list[i].face);
  std::vector<int> label(m.faces.size(), -1);
  std::unordered_map<int, int> root_label;
  count = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const int r = ds.find(f);
    auto it = root_label.find(r);
    if (it == root_label.end()) it = root_label.emplace(r, count++).first;
    label[f] = it->second;
  }
  return label;
}

double triangle_area(const TriangleMesh& m, const Face& f) {
  return 0.5 * norm(cross(m.vertices[f[1]] - m.vertices[f[0]], m.vertices[f[2]] - m.vertices[f[0]]));
}

double signed_volume6(const TriangleMesh& m, const Face& f) {
  return dot(m.vertices[f[0]], cross(m.vertices[f[1]], m.vertices[f[2]]));
}

// Reverses a face's winding, its texture coordinates with it.
void flip_face(TriangleMesh& m, int f) {
  std::swap(m.faces[f][1], m.faces[f][2]);
  if (m.face_uvs.size() == m.faces.size()) std::swap(m.face_uvs[f][1], m.face_uvs[f][2]);
}

// Starts `out` with what is per mesh (name, textures, warnings), ready for per-face copies.
void copy_mesh_attributes(const TriangleMesh& from, TriangleMesh& out) {
  out.name = from.name;
  out.textures = from.textures;
  out.warnings = from.warnings;
}

// Appends face f's per-face data (colour, texture, UVs) from `from` to `out`.
void copy_face_attributes(const TriangleMesh& from, int f, TriangleMesh& out) {
  if (from.face_colors.size() == from.faces.size()) out.face_colors.push_back(from.face_colors[f]);
  if (from.has_texture()) {
    out.face_texture.push_back(from.face_texture[f]);
    out.face_uvs.push_back(from.face_uvs[f]);
  }
}

std::string edge_name(int a, int b) { return std::to_string(a) + "-" + std::to_string(b); }

// Makes neighbouring faces agree in winding wherever every edge has at most two faces; a
// component that cannot be oriented (Möbius-like) is left as it is and reported by analysis.
int orient_consistently(TriangleMesh& m) {
  const EdgeUses uses = collect_edges(m);
  for (const auto& [key, list] : uses)
    if (list.size() > 2) return 0;                                    // non-manifold: orientation is not well defined
  std::vector<std::vector<std::pair<int, int>>> adj(m.faces.size());  // (neighbour, edge same-direction?)
  for (const auto& [key, list] : uses)
    if (list.size() == 2) {
      const bool same = list[0].forward == list[1].forward;  // same direction: one must flip
      adj[list[0].face].push_back({list[1].face, same});
      adj[list[1].face].push_back({list[0].face, same});
    }
  std::vector<int> flip(m.faces.size(), -1);
  std::vector<int> stack;
  int flipped = 0;
  for (int s = 0; s < m.num_faces(); ++s) {
    if (flip[s] != -1) continue;
    std::vector<int> comp;
    flip[s] = 0;
    stack.push_back(s);
    bool ok = true;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      comp.push_back(f);
      for (auto [g, same] : adj[f]) {
        const int want = flip[f] ^ (same ? 1 : 0);
        if (flip[g] == -1) {
          flip[g] = want;
          stack.push_back(g);
        } else if (flip[g] != want) {
          ok = false;
        }
      }
    }
    if (!ok) {
      for (int f : comp) flip[f] = 2;  // leave untouched
      continue;
    }
    // Keep the majority's winding: flip the minority.
    const long long ones = std::count_if(comp.begin(), comp.end(), [&](int f) { return flip[f] == 1; });
    const int minority = 2 * ones > static_cast<long long>(comp.size()) ? 0 : 1;
    for (int f : comp)
      if (flip[f] == minority) {
        flip_face(m, f);
        ++flipped;
      }
  }
  return flipped;
}

}  // namespace

void bounding_box(const TriangleMesh& m, Vec3& lo, Vec3& hi) {
  lo = {0, 0, 0}, hi = {0, 0, 0};
  bool first = true;
  for (const Face& f : m.faces)
    for (int v : f) {
      const Vec3 p = m.vertices[v];
      if (first) {
        lo = hi = p;
        first = false;
      }
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
}

namespace {

// Vertices in use, degenerate faces, bounding box, area and volume.
void measure(const TriangleMesh& mesh, MeshReport& r) {
  r.faces = mesh.num_faces();
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const Face& f : mesh.faces) {
    for (int v : f) used[v] = true;
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) ++r.degenerate_faces;
  }
  r.vertices = static_cast<int>(std::count(used.begin(), used.end(), true));
  bounding_box(mesh, r.bbox_min, r.bbox_max);
  double vol6 = 0;
  for (const Face& f : mesh.faces) {
    r.area_mm2 += triangle_area(mesh, f);
    vol6 += signed_volume6(mesh, f);
  }
  r.volume_mm3 = vol6 / 6.0;
}

// The first problem of each kind, in words (empty when there is none).
struct FirstProblems {
  std::string degenerate, boundary, non_manifold_edge, inconsistent, non_manifold_vertex;
};

// Counts boundary, non-manifold and inconsistently wound edges. Deterministic "first problem":
// edges are scanned in face order.
void scan_edges(const TriangleMesh& mesh, const EdgeUses& uses, MeshReport& r, FirstProblems& first) {
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Face& t = mesh.faces[f];
    if (first.degenerate.empty() && (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]))
      first.degenerate = "face " + std::to_string(f) + " repeats a vertex";
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a == b) continue;
      const auto& list = uses.at(edge_key(a, b));
      if (list[0].face != f || list[0].local != k) continue;  // count each edge once
      if (list.size() == 1) {
        if (r.boundary_edges++ == 0)
          first.boundary = "boundary edge " + edge_name(a, b) + " at face " + std::to_string(f) + " (a hole)";
      } else if (list.size() > 2) {
        if (r.non_manifold_edges++ == 0)
          first.non_manifold_edge = "non-manifold edge " + edge_name(a, b) + " shared by " +
                                    std::to_string(list.size()) + " faces (first face " + std::to_string(f) + ")";
      } else if (list[0].forward == list[1].forward) {
        if (r.inconsistent_edges++ == 0)
          first.inconsistent = "edge " + edge_name(a, b) + ": faces " + std::to_string(list[0].face) + " and " +
                               std::to_string(list[1].face) + " wind the same way (inconsistent orientation)";
      }
    }
  }
}

// Non-manifold vertices: the faces around a vertex must form one fan through manifold edges.
void scan_vertices(const TriangleMesh& mesh, const EdgeUses& uses, MeshReport& r, FirstProblems& first) {
  const int nc = mesh.num_faces() * 3;
  DisjointSets corners(static_cast<std::size_t>(nc));
  for (const auto& [key, list] : uses) {
    if (list.size() != 2) continue;
    for (int end = 0; end < 2; ++end) {
      const int v = end == 0 ? static_cast<int>(key >> 32) : static_cast<int>(key & 0xffffffffu);
      int c[2];
      for (int i = 0; i < 2; ++i) {
        const Face& t = mesh.faces[list[i].face];
        const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
        c[i] = list[i].face * 3 + k;
      }
      corners.unite(c[0], c[1]);
    }
  }
  std::unordered_map<int, std::set<int>> fans;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) fans[mesh.faces[f][k]].insert(corners.find(f * 3 + k));
  int first_v = -1;
  for (const auto& [v, roots] : fans)
    if (roots.size() > 1) {
      ++r.non_manifold_vertices;
      if (first_v < 0 || v < first_v) first_v = v;
    }
  // Open fans at boundary vertices are one fan each; only a vertex where fans meet counts.
  if (first_v >= 0)
    first.non_manifold_vertex =
        "vertex " + std::to_string(first_v) + " joins separate surface sheets (non-manifold vertex)";
}

// Components, their face counts and genus (after the edge and vertex scans: genus needs to
// know whether the whole mesh is a closed manifold).
void count_components(const TriangleMesh& mesh, const EdgeUses& uses, MeshReport& r) {
  int ncomp = 0;
  const std::vector<int> label = face_components(mesh, uses, ncomp);
  r.components = ncomp;
  r.component_faces.assign(ncomp, 0);
  std::vector<std::set<int>> comp_vertices(ncomp);
  std::vector<int> comp_edges(ncomp, 0);
  std::vector<bool> comp_closed(ncomp, true);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    ++r.component_faces[label[f]];
    for (int v : mesh.faces[f]) comp_vertices[label[f]].insert(v);
  }
  for (const auto& [key, list] : uses) {
    const int c = label[list[0].face];
    ++comp_edges[c];
    if (list.size() != 2 || list[0].forward == list[1].forward) comp_closed[c] = false;
  }
  r.closed_manifold = r.faces > 0 && r.boundary_edges == 0 && r.non_manifold_edges == 0 && r.inconsistent_edges == 0 &&
                      r.non_manifold_vertices == 0 && r.degenerate_faces == 0;
  r.genus = r.closed_manifold ? 0 : -1;
  for (int c = 0; c < ncomp; ++c) {
    const int chi = static_cast<int>(comp_vertices[c].size()) - comp_edges[c] + r.component_faces[c];
    const int g = comp_closed[c] && r.closed_manifold ? (2 - chi) / 2 : -1;
    r.component_genus.push_back(g);
    if (r.closed_manifold) r.genus += g;
  }
}

// Weld: hash vertices into cells of size tol and merge with any earlier vertex within tol in
// the 27 neighbouring cells. Vertices keep the position of the first one seen. Returns each
// used vertex's representative (-1 for unused vertices).
std::vector<int> weld_vertices(const TriangleMesh& mesh, Vec3 lo, double tol, int& welded) {
  const int nv = mesh.num_vertices();
  std::vector<bool> used(nv, false);
  for (const Face& f : mesh.faces)
    for (int v : f) used[v] = true;
  std::vector<int> rep(nv, -1);
  welded = 0;
  const double cell = tol > 0 ? tol : 1.0;
  struct CellKey {
    long long x, y, z;
    bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct CellHash {
    std::size_t operator()(const CellKey& k) const {
      return std::hash<long long>()(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
  };
  std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
  grid.reserve(static_cast<std::size_t>(nv));
  auto cell_of = [&](const Vec3& p) {
    return CellKey{static_cast<long long>(std::floor((p.x - lo.x) / cell)),
                   static_cast<long long>(std::floor((p.y - lo.y) / cell)),
                   static_cast<long long>(std::floor((p.z - lo.z) / cell))};
  };
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    const Vec3 p = mesh.vertices[v];
    const CellKey c = cell_of(p);
    int found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx)
      for (long long dy = -1; dy <= 1 && found < 0; ++dy)
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find(CellKey{c.x + dx, c.y + dy, c.z + dz});
          if (it == grid.end()) continue;
          for (int w : it->second)
            if (squared_norm(mesh.vertices[w] - p) <= tol * tol) {
              found = w;
              break;
            }
        }
    if (found >= 0) {
      rep[v] = found;
      ++welded;
    } else {
      rep[v] = v;
      grid[c].push_back(v);
    }
  }
  return rep;
}

// Faces remapped to the welded vertices, without repeated-vertex, zero-area and duplicate (same
// cyclic order) faces; vertices renumbered in order of first use, per-face data kept.
TriangleMesh rebuild_faces(const TriangleMesh& mesh, const std::vector<int>& rep, double min_area, int& dropped) {
  TriangleMesh out;
  copy_mesh_attributes(mesh, out);
  const bool has_groups = mesh.face_group.size() == mesh.faces.size();
  if (has_groups) out.group_names = mesh.group_names;
  std::vector<int> new_index(mesh.num_vertices(), -1);
  std::set<std::array<int, 3>> seen;
  dropped = 0;
  const bool has_source = mesh.source_face.size() == mesh.faces.size();
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Face t{rep[mesh.faces[f][0]], rep[mesh.faces[f][1]], rep[mesh.faces[f][2]]};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++dropped;
      continue;
    }
    const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    if (!(0.5 * norm(cross(b - a, c - a)) > min_area)) {
      ++dropped;
      continue;
    }
    // Canonical rotation so the same face in the same winding is found once.
    std::array<int, 3> key = t;
    std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
    if (!seen.insert(key).second) {
      ++dropped;
      continue;
    }
    for (int& v : t) {
      if (new_index[v] < 0) {
        new_index[v] = out.num_vertices();
        out.vertices.push_back(mesh.vertices[v]);
      }
      v = new_index[v];
    }
    out.faces.push_back(t);
    copy_face_attributes(mesh, f, out);
    if (has_groups) out.face_group.push_back(mesh.face_group[f]);
    out.source_face.push_back(has_source ? mesh.source_face[f] : f);
  }
  return out;
}

// Closed, consistently oriented components with negative volume are inside out: turns them.
// Returns how many were turned.
int turn_shells_outward(TriangleMesh& out) {
  int flipped_components = 0;
  const EdgeUses uses = collect_edges(out);
  int ncomp = 0;
  const std::vector<int> label = face_components(out, uses, ncomp);
  std::vector<bool> closed(ncomp, true);
  for (const auto& [key, list] : uses)
    if (list.size() != 2 || list[0].forward == list[1].forward) closed[label[list[0].face]] = false;
  std::vector<double> vol(ncomp, 0.0);
  for (int f = 0; f < out.num_faces(); ++f) vol[label[f]] += signed_volume6(out, out.faces[f]);
  for (int c = 0; c < ncomp; ++c)
    if (closed[c] && vol[c] < 0) ++flipped_components;
  if (flipped_components > 0)
    for (int f = 0; f < out.num_faces(); ++f)
      if (closed[label[f]] && vol[label[f]] < 0) flip_face(out, f);
  return flipped_components;
}

}  // namespace

MeshReport analyze_mesh(const TriangleMesh& mesh) {
  MeshReport r;
  measure(mesh, r);
  const EdgeUses uses = collect_edges(mesh);
  r.edges = static_cast<int>(uses.size());
  FirstProblems first;
  scan_edges(mesh, uses, r, first);
  scan_vertices(mesh, uses, r, first);
  count_components(mesh, uses, r);
  for (const std::string* m :
       {&first.degenerate, &first.boundary, &first.non_manifold_edge, &first.inconsistent, &first.non_manifold_vertex})
    if (!m->empty()) {
      r.first_problem = *m;
      break;
    }
  return r;
}

TriangleMesh repair_mesh(const TriangleMesh& mesh, const RepairOptions& options, MeshReport* report) {
  Vec3 lo, hi;
  bounding_box(mesh, lo, hi);
  const double diag = norm(hi - lo);
  int welded = 0, dropped = 0;
  const std::vector<int> rep = weld_vertices(mesh, lo, options.weld_tolerance_relative * diag, welded);
  TriangleMesh out = rebuild_faces(mesh, rep, options.min_area_relative * diag * diag, dropped);
  const int reoriented = orient_consistently(out);
  const int flipped_components = turn_shells_outward(out);
  if (report) {
    *report = analyze_mesh(out);
    report->welded_vertices = welded;
    report->dropped_faces = dropped;
    report->reoriented_faces = reoriented;
    report->flipped_components = flipped_components;
  }
  return out;
}

TriangleMesh prepare_closed_mesh(const TriangleMesh& mesh, const std::string& where, const RepairOptions& options) {
  MeshReport r;
  TriangleMesh out = repair_mesh(mesh, options, &r);
  if (r.faces == 0) throw InputError(where, "no faces left after dropping degenerate triangles");
  if (!r.closed_manifold) {
    std::string counts;
    auto add = [&](int n, const std::string& what) {
      if (n == 0) return;
      if (!counts.empty()) counts += ", ";
      counts += std::to_string(n) + " " + what;
    };
    add(r.boundary_edges, "boundary edges");
    add(r.non_manifold_edges, "non-manifold edges");
    add(r.inconsistent_edges, "inconsistently wound edges");
    add(r.non_manifold_vertices, "non-manifold vertices");
    add(r.degenerate_faces, "degenerate faces");
    throw InputError(where, "mesh is not a closed 2-manifold (" + counts + "); first: " + r.first_problem);
  }
  return out;
}

std::vector<TriangleMesh> split_components(const TriangleMesh& mesh) {
  const EdgeUses uses = collect_edges(mesh);
  int ncomp = 0;
  const std::vector<int> label = face_components(mesh, uses, ncomp);
  std::vector<TriangleMesh> parts(ncomp);
  std::vector<std::unordered_map<int, int>> remap(ncomp);
  const bool has_source = mesh.source_face.size() == mesh.faces.size();
  const bool has_groups = mesh.face_group.size() == mesh.faces.size();
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const int c = label[f];
    TriangleMesh& part = parts[c];
    Face t;
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = remap[c].emplace(mesh.faces[f][k], part.num_vertices());
      if (inserted) part.vertices.push_back(mesh.vertices[mesh.faces[f][k]]);
      t[k] = it->second;
    }
    part.faces.push_back(t);
    copy_face_attributes(mesh, f, part);
    if (has_groups) part.face_group.push_back(mesh.face_group[f]);
    part.source_face.push_back(has_source ? mesh.source_face[f] : f);
  }
  for (int c = 0; c < ncomp; ++c) {
    copy_mesh_attributes(mesh, parts[c]);
    if (has_groups) parts[c].group_names = mesh.group_names;
    parts[c].name = ncomp == 1 ? mesh.name : mesh.name + "-" + std::to_string(c + 1);
  }
  return parts;
}

}  // namespace foldkit
