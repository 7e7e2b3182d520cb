// Components by shared edges (the labelling of analyze_mesh and split_components: faces joined
// through an undirected edge, labels in order of each component's first face), named by the
// majority group of their faces.
#include "foldkit/mesh/select_part.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <map>
#include <numeric>
#include <unordered_map>

#include "foldkit/error.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"

namespace foldkit {

namespace {

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Component label per face (0-based, in order of first face) and the number of components.
std::vector<int> component_labels(const TriangleMesh& m, int& count) {
  std::vector<int> parent(m.faces.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::unordered_map<std::uint64_t, int> first_face;  // undirected edge -> first face using it
  first_face.reserve(m.faces.size() * 2);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = m.faces[f][k], b = m.faces[f][(k + 1) % 3];
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      const std::uint64_t key =
          (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
      const auto [it, inserted] = first_face.emplace(key, f);
      if (!inserted) {
        const int ra = find_root(parent, it->second), rb = find_root(parent, f);
        if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
      }
    }
  std::vector<int> label(m.faces.size(), -1);
  std::unordered_map<int, int> root_label;
  count = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const int r = find_root(parent, f);
    const auto [it, inserted] = root_label.emplace(r, count);
    if (inserted) ++count;
    label[f] = it->second;
  }
  return label;
}

// The faces `faces` of `m` (ascending: file order) as a mesh of their own, every per-face
// attribute kept. `index` is scratch space of m.vertices.size() entries, all -1 (left so).
TriangleMesh sub_mesh(const TriangleMesh& m, const std::vector<int>& faces, std::vector<int>& index) {
  TriangleMesh out;
  out.name = m.name;
  out.textures = m.textures;
  out.warnings = m.warnings;
  const bool colors = m.face_colors.size() == m.faces.size();
  const bool source = m.source_face.size() == m.faces.size();
  const bool textured = m.has_texture();
  const bool groups = m.face_group.size() == m.faces.size();
  if (groups) out.group_names = m.group_names;
  for (int f : faces) {
    Face t = m.faces[f];
    for (int& v : t) {
      if (index[v] < 0) {
        index[v] = out.num_vertices();
        out.vertices.push_back(m.vertices[v]);
      }
      v = index[v];
    }
    out.faces.push_back(t);
    if (colors) out.face_colors.push_back(m.face_colors[f]);
    out.source_face.push_back(source ? m.source_face[f] : f);
    if (textured) {
      out.face_texture.push_back(m.face_texture[f]);
      out.face_uvs.push_back(m.face_uvs[f]);
    }
    if (groups) out.face_group.push_back(m.face_group[f]);
  }
  for (int f : faces)
    for (int v : m.faces[f]) index[v] = -1;
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::string with_commas(long long n) {
  std::string d = std::to_string(n < 0 ? -n : n), out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (i > 0 && (d.size() - i) % 3 == 0) out += ',';
    out += d[i];
  }
  return n < 0 ? "-" + out : out;
}

struct Parts {
  std::vector<std::vector<int>> faces;  // per part, ascending
  std::vector<PartInfo> info;           // per part
  std::vector<std::string> base;        // per part: the group name before any " #k" suffix
};

Parts compute_parts(const TriangleMesh& m) {
  Parts p;
  int count = 0;
  const std::vector<int> label = component_labels(m, count);
  p.faces.resize(count);
  for (int f = 0; f < m.num_faces(); ++f) p.faces[label[f]].push_back(f);
  p.info.resize(count);
  p.base.resize(count);
  const bool groups = m.face_group.size() == m.faces.size() && !m.group_names.empty();
  std::vector<std::map<int, int>> votes(count);  // group -> faces
  if (groups)
    for (int f = 0; f < m.num_faces(); ++f) ++votes[label[f]][m.face_group[f]];
  std::map<std::string, int> seen;  // lower-case name -> times used so far
  std::vector<int> scratch(m.vertices.size(), -1);
  for (int c = 0; c < count; ++c) {
    PartInfo& info = p.info[c];
    info.index = c + 1;
    const MeshReport r = analyze_mesh(sub_mesh(m, p.faces[c], scratch));
    info.faces = r.faces;
    info.closed = r.closed_manifold;
    info.area_mm2 = r.area_mm2;
    info.boundary_edges = r.boundary_edges;
    info.non_manifold_edges = r.non_manifold_edges;
    // The majority group; ties go to the group listed first in the file.
    int best = -1, best_votes = 0;
    for (const auto& [g, n] : votes[c])
      if (n > best_votes) best = g, best_votes = n;
    std::string name;
    if (best >= 0 && best < static_cast<int>(m.group_names.size())) name = trim(m.group_names[best]);
    if (name.empty()) name = "part " + std::to_string(c + 1);
    p.base[c] = name;
    const int n = ++seen[lower(name)];
    info.name = n == 1 ? name : name + " #" + std::to_string(n);
  }
  return p;
}

std::string part_list(const std::vector<PartInfo>& parts, std::size_t max_listed = 10) {
  std::string s;
  for (std::size_t i = 0; i < parts.size() && i < max_listed; ++i)
    s += (i ? ", " : "") + std::to_string(parts[i].index) + " '" + parts[i].name + "' (" + with_commas(parts[i].faces) +
         " faces)";
  if (parts.size() > max_listed) s += ", and " + std::to_string(parts.size() - max_listed) + " more";
  return s;
}

int largest(const std::vector<PartInfo>& parts) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(parts.size()); ++i)
    if (parts[i].area_mm2 > parts[best].area_mm2) best = i;
  return best;
}

}  // namespace

std::vector<PartInfo> list_parts(const TriangleMesh& repaired) { return compute_parts(repaired).info; }

PartSelection select_part(const TriangleMesh& repaired, const std::string& selector) {
  const Parts p = compute_parts(repaired);
  const int n = static_cast<int>(p.info.size());
  PartSelection out;
  const std::string want = trim(selector);
  const std::string key = lower(want);
  std::vector<int> chosen;  // 0-based
  if (n == 0) {
    out.mesh = repaired;
    return out;
  }
  if (key.empty() || key == "default") {
    if (n == 1) {
      chosen = {0};
    } else {
      const int b = largest(p.info);
      chosen = {b};
      out.note = std::to_string(n) + " parts; folding the largest, '" + p.info[b].name + "' (" +
                 with_commas(p.info[b].faces) +
                 " faces); part all folds them together, a part's name or index picks one";
    }
  } else if (key == "all") {
    chosen.resize(n);
    std::iota(chosen.begin(), chosen.end(), 0);
  } else if (key == "largest") {
    chosen = {largest(p.info)};
  } else {
    long long index = 0;
    const auto r = std::from_chars(want.data(), want.data() + want.size(), index);
    const bool numeric = r.ec == std::errc() && r.ptr == want.data() + want.size();
    if (numeric) {
      if (index >= 1 && index <= n) chosen = {static_cast<int>(index - 1)};
    } else {
      // A group name first (every part of the group), then a part's full name ("cortex #2").
      for (int c = 0; c < n; ++c)
        if (lower(p.base[c]) == key) chosen.push_back(c);
      for (int c = 0; c < n && chosen.empty(); ++c)
        if (lower(p.info[c].name) == key) chosen = {c};
    }
    if (chosen.empty())
      throw UsageError("no part '" + want + "' in the model (" + std::to_string(n) + (n == 1 ? " part" : " parts") +
                       ": " + part_list(p.info) + "); use all, largest, an index or a name");
  }
  for (int c : chosen) out.chosen.push_back(c + 1);
  if (static_cast<int>(chosen.size()) == n) {
    out.mesh = repaired;
    return out;
  }
  std::vector<int> faces;
  for (int c : chosen) faces.insert(faces.end(), p.faces[c].begin(), p.faces[c].end());
  std::sort(faces.begin(), faces.end());
  std::vector<int> scratch(repaired.vertices.size(), -1);
  out.mesh = sub_mesh(repaired, faces, scratch);
  return out;
}

}  // namespace foldkit
