// OpenMesh's readers fill an importer; ours keeps the file exactly as written (a polygon soup,
// no half-edge structure), so non-manifold or badly indexed files still reach validation and
// get a precise message instead of being silently patched by OpenMesh's ImporterT. Before the
// reader runs, a cheap pre-scan checks what the readers trust blindly (header counts against
// the file size, OBJ number syntax and index ranges), so hostile files cannot make them loop
// for billions of elements or index out of range.
#include "foldkit/mesh/load_polygon_file.hpp"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

#include "foldkit/error.hpp"
#include "foldkit/mesh/triangulate_polygon.hpp"

namespace foldkit {

namespace {

namespace OMIO = OpenMesh::IO;
using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// Thrown from inside the importer to stop a reader that would go on for too long.
struct ImportAbort {
  std::string message;
};

Color to_color(float r, float g, float b, float a) { return Color{r, g, b, a}; }

class SoupImporter : public OMIO::BaseImporter {
 public:
  SoupImporter(std::size_t max_vertices, std::size_t max_polygons)
      : max_vertices_(max_vertices), max_polygons_(max_polygons) {}

  std::vector<Vec3> points;
  std::vector<std::vector<int>> polygons;
  std::vector<std::optional<Color>> face_color;    // per polygon
  std::vector<std::optional<Color>> vertex_color;  // per vertex
  bool any_face_color = false, any_vertex_color = false;
  std::string first_error;

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return add_vertex(OpenMesh::Vec3d(p[0], p[1], p[2])); }
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override {
    if (points.size() >= max_vertices_) throw ImportAbort{"more than " + std::to_string(max_vertices_) + " vertices"};
    points.push_back({p[0], p[1], p[2]});
    vertex_color.emplace_back();
    return VertexHandle(static_cast<int>(points.size() - 1));
  }
  VertexHandle add_vertex() override { return add_vertex(OpenMesh::Vec3d(0, 0, 0)); }
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(const VHandles& idx) override {
    if (polygons.size() >= max_polygons_) throw ImportAbort{"more than " + std::to_string(max_polygons_) + " faces"};
    std::vector<int> poly;
    poly.reserve(idx.size());
    for (const VertexHandle& vh : idx) {
      if (vh.idx() < 0 || static_cast<std::size_t>(vh.idx()) >= points.size()) {
        if (first_error.empty())
          first_error = "face " + std::to_string(polygons.size() + 1) + " refers to vertex " +
                        std::to_string(vh.idx() + 1) + " but there are " + std::to_string(points.size()) + " vertices";
        poly.clear();
        break;
      }
      poly.push_back(vh.idx());
    }
    polygons.push_back(std::move(poly));  // empty when invalid: keeps face numbering
    face_color.emplace_back();
    return FaceHandle(static_cast<int>(polygons.size() - 1));
  }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override {
    if (valid_vertex(vh)) points[vh.idx()] = {p[0], p[1], p[2]};
  }
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(VertexHandle vh, const OpenMesh::Vec3uc& c) override {
    set_vcolor(vh, to_color(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, 1));
  }
  void set_color(VertexHandle vh, const OpenMesh::Vec4uc& c) override {
    set_vcolor(vh, to_color(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, c[3] / 255.f));
  }
  void set_color(VertexHandle vh, const OpenMesh::Vec3f& c) override { set_vcolor(vh, to_color(c[0], c[1], c[2], 1)); }
  void set_color(VertexHandle vh, const OpenMesh::Vec4f& c) override {
    set_vcolor(vh, to_color(c[0], c[1], c[2], c[3]));
  }
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle fh, const OpenMesh::Vec3uc& c) override {
    set_fcolor(fh, to_color(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, 1));
  }
  void set_color(FaceHandle fh, const OpenMesh::Vec4uc& c) override {
    set_fcolor(fh, to_color(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, c[3] / 255.f));
  }
  void set_color(FaceHandle fh, const OpenMesh::Vec3f& c) override { set_fcolor(fh, to_color(c[0], c[1], c[2], 1)); }
  void set_color(FaceHandle fh, const OpenMesh::Vec4f& c) override { set_fcolor(fh, to_color(c[0], c[1], c[2], c[3])); }
  void set_status(FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}
  bool is_triangle_mesh() const override { return false; }
  size_t n_vertices() const override { return points.size(); }
  size_t n_faces() const override { return polygons.size(); }
  size_t n_edges() const override { return 0; }

 private:
  bool valid_vertex(VertexHandle vh) const {
    return vh.idx() >= 0 && static_cast<std::size_t>(vh.idx()) < points.size();
  }
  void set_vcolor(VertexHandle vh, Color c) {
    if (!valid_vertex(vh)) return;
    vertex_color[vh.idx()] = c;
    any_vertex_color = true;
  }
  void set_fcolor(FaceHandle fh, Color c) {
    if (fh.idx() < 0 || static_cast<std::size_t>(fh.idx()) >= face_color.size()) return;
    face_color[fh.idx()] = c;
    any_face_color = true;
  }
  std::size_t max_vertices_, max_polygons_;
};

// ---- pre-scans -------------------------------------------------------------------------

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_ws(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

bool parse_double(std::string_view t, double& out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

bool parse_long(std::string_view t, long long& out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

// The named parts of an OBJ file ("o NAME", "g NAME..."), which OpenMesh does not report: the
// group of every "f" line, in file order.
struct ObjGroups {
  std::vector<std::string> names;
  std::vector<int> face_group;  // per "f" line: index into names
  bool named = false;           // the file has at least one o/g line with a name
};

// OBJ: OpenMesh parses numbers with operator>> and stops silently at garbage ("3.1+e2" reads as
// 3.1), and trusts face indices; both are checked here, line by line. The same pass collects
// the groups: a face belongs to the last "g" names (joined by a space) since the last "o", else
// to the last "o" name, else to "default" (the OBJ default group).
void prescan_obj(const std::string& bytes, const std::string& where, const LoadOptions& opt, ObjGroups& groups) {
  long long nv = 0, nvt = 0, nvn = 0, nf = 0;
  std::string object, group;
  std::map<std::string, int> group_index;
  size_t line_no = 0, pos = 0;
  while (pos < bytes.size()) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    std::string_view line(bytes.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    const auto tok = split_ws(line);
    if (tok.empty()) continue;
    const auto at = [&](const std::string& what) {
      return InputError(where, "line " + std::to_string(line_no) + ": " + what);
    };
    if (tok[0] == "v" || tok[0] == "vt" || tok[0] == "vn") {
      const size_t need = tok[0] == "vt" ? 1 : 3;
      if (tok.size() < need + 1) throw at("'" + std::string(tok[0]) + "' line has too few numbers");
      for (size_t i = 1; i < tok.size(); ++i) {
        double d;
        if (!parse_double(tok[i], d)) throw at("malformed number '" + std::string(tok[i].substr(0, 40)) + "'");
        if (tok[0] == "v" && i <= 3 && !std::isfinite(d))
          throw at("vertex coordinate is not finite ('" + std::string(tok[i].substr(0, 40)) + "')");
      }
      if (tok[0] == "v") {
        if (++nv > opt.max_vertices) throw at("more than " + std::to_string(opt.max_vertices) + " vertices");
      } else if (tok[0] == "vt") {
        ++nvt;
      } else {
        ++nvn;
      }
    } else if (tok[0] == "o" || tok[0] == "g") {
      std::string name;
      for (size_t i = 1; i < tok.size(); ++i) {
        if (i > 1) name += ' ';
        name += tok[i];
      }
      if (name.size() > 200) name = name.substr(0, 200);
      if (tok[0] == "o") object = name, group.clear();
      else group = name;
      if (!name.empty()) groups.named = true;
    } else if (tok[0] == "f") {
      if (tok.size() < 4) throw at("face needs at least 3 corners");
      if (++nf > opt.max_faces) throw at("more than " + std::to_string(opt.max_faces) + " faces");
      const std::string& name = !group.empty() ? group : !object.empty() ? object : std::string("default");
      auto [it, inserted] = group_index.emplace(name, static_cast<int>(groups.names.size()));
      if (inserted) groups.names.push_back(name);
      groups.face_group.push_back(it->second);
      for (size_t i = 1; i < tok.size(); ++i) {
        // v, v/vt, v//vn, v/vt/vn
        std::string_view c = tok[i];
        const long long counts[3] = {nv, nvt, nvn};
        for (int part = 0; part < 3 && !c.empty(); ++part) {
          const auto slash = c.find('/');
          const std::string_view num = c.substr(0, slash);
          c = slash == std::string_view::npos ? std::string_view() : c.substr(slash + 1);
          if (num.empty()) {
            if (part == 0) throw at("face corner '" + std::string(tok[i].substr(0, 40)) + "' has no vertex index");
            continue;
          }
          long long idx;
          if (!parse_long(num, idx)) throw at("malformed index '" + std::string(tok[i].substr(0, 40)) + "'");
          static const char* names[3] = {"vertex", "texture coordinate", "normal"};
          if (idx == 0 || idx > counts[part] || -idx > counts[part])
            throw at(std::string(names[part]) + " index " + std::to_string(idx) + " out of range (" +
                     std::to_string(counts[part]) + " defined so far)");
        }
      }
    }
  }
}

using OffLines = std::vector<std::pair<int, std::vector<std::string_view>>>;

// The OFF file's non-empty lines, comments cut, as (line number, tokens).
OffLines off_lines(const std::string& bytes) {
  OffLines lines;
  size_t pos = 0;
  int no = 0;
  while (pos < bytes.size()) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    std::string_view line(bytes.data() + pos, end - pos);
    pos = end + 1;
    ++no;
    const auto hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    auto tok = split_ws(line);
    if (!tok.empty()) lines.emplace_back(no, std::move(tok));
  }
  return lines;
}

// The vertex and face counts of the OFF header, once the keyword line, the counts line and the
// number of data lines after them are known to be sound. The data start at lines[2].
std::pair<long long, long long> check_off_header(const OffLines& lines, const std::string& bytes,
                                                 const std::string& where, const LoadOptions& opt) {
  if (lines.empty()) throw InputError(where, "not an OFF file (empty)");
  std::vector<std::string_view> head = lines[0].second;
  const std::string magic(head[0]);
  // The file must start with the keyword itself: OpenMesh looks for "OFF" anywhere in the first
  // line and then misreads garbage before it (fuzz_polygon hang).
  const bool known = magic == "OFF" || magic == "COFF" || magic == "NOFF" || magic == "CNOFF" || magic == "STOFF" ||
                     magic == "STCOFF" || magic == "STNOFF" || magic == "STCNOFF" || magic == "4OFF" || magic == "nOFF";
  if (!known || bytes.compare(0, magic.size(), magic) != 0) throw InputError(where, "not an OFF file (no OFF header)");
  if (magic.find('4') != std::string::npos || magic.find('n') != std::string::npos)
    throw InputError(where, "OFF variant '" + magic + "' (4D or n-dimensional) is not supported");
  head.erase(head.begin());
  if (!head.empty() && head[0] == "BINARY")
    throw InputError(where, "binary OFF is not supported (use ASCII OFF, PLY or STL)");
  // OpenMesh expects the counts on their own line ("OFF 0 0" on one line made it loop, found
  // by fuzz_polygon), all three of them.
  if (!head.empty()) throw InputError(where, "OFF header: the counts must be on the line after 'OFF'");
  if (lines.size() < 2) throw InputError(where, "OFF header: missing vertex/face counts");
  head = lines[1].second;
  const size_t next = 2;
  long long nv, nf, ne;
  if (head.size() != 3 || !parse_long(head[0], nv) || !parse_long(head[1], nf) || !parse_long(head[2], ne) || nv < 0 ||
      nf < 0 || ne < 0)
    throw InputError(where, "OFF header: bad counts line (expected 'vertices faces edges')");
  if (nv < 3 || nf < 1) throw InputError(where, "OFF file has no faces");
  if (nv > opt.max_vertices || nf > opt.max_faces)
    throw InputError(where, "OFF header claims " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                " faces, above the limits");
  if (static_cast<long long>(lines.size() - next) < nv + nf)
    throw InputError(where, "OFF header claims " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                " faces but the file has only " + std::to_string(lines.size() - next) +
                                " data lines (truncated?)");
  if (static_cast<long long>(lines.size() - next) > nv + nf)
    throw InputError(where, "line " + std::to_string(lines[next + nv + nf].first) +
                                ": data after the last face (counts in the header are wrong?)");
  return {nv, nf};
}

// The nv vertex lines from lines[first]: at least 3 coordinates, all numbers.
void check_off_vertices(const OffLines& lines, size_t first, long long nv, const std::string& where) {
  for (long long i = 0; i < nv; ++i) {
    const auto& [no, tok] = lines[first + i];
    if (tok.size() < 3) throw InputError(where, "line " + std::to_string(no) + ": vertex needs 3 coordinates");
    for (size_t k = 0; k < tok.size(); ++k) {
      double d;
      if (!parse_double(tok[k], d))
        throw InputError(
            where, "line " + std::to_string(no) + ": malformed number '" + std::string(tok[k].substr(0, 40)) + "'");
    }
  }
}

// The nf face lines from lines[first]: a size of 3..65536, that many indices below nv, then at
// most a colour.
void check_off_faces(const OffLines& lines, size_t first, long long nf, long long nv, const std::string& where) {
  for (long long i = 0; i < nf; ++i) {
    const auto& [no, tok] = lines[first + i];
    long long n;
    // Faces of fewer than 3 corners made OpenMesh's reader spin (fuzz_polygon); they are no
    // polygons anyway.
    if (!parse_long(tok[0], n) || n < 3 || n > 65536)
      throw InputError(where,
                       "line " + std::to_string(no) + ": bad face size '" + std::string(tok[0].substr(0, 40)) + "'");
    if (static_cast<long long>(tok.size()) < n + 1)
      throw InputError(where,
                       "line " + std::to_string(no) + ": face lists fewer than " + std::to_string(n) + " vertices");
    for (long long k = 1; k <= n; ++k) {
      long long idx;
      if (!parse_long(tok[k], idx) || idx < 0 || idx >= nv)
        throw InputError(where, "line " + std::to_string(no) + ": vertex index '" + std::string(tok[k].substr(0, 40)) +
                                    "' out of range (" + std::to_string(nv) + " vertices)");
    }
    // After the indices only a colour (RGB or RGBA) may follow: OpenMesh reads faces as a token
    // stream, so stray values would shift every later face (fuzz_polygon hang).
    const size_t extra = tok.size() - static_cast<size_t>(n) - 1;
    if (extra != 0 && extra != 3 && extra != 4)
      throw InputError(where, "line " + std::to_string(no) + ": " + std::to_string(extra) +
                                  " values after the face's indices (only an RGB or RGBA colour may follow)");
    for (size_t k = n + 1; k < tok.size(); ++k) {
      double d;
      if (!parse_double(tok[k], d))
        throw InputError(where, "line " + std::to_string(no) + ": malformed colour value '" +
                                    std::string(tok[k].substr(0, 40)) + "'");
    }
  }
}

// OFF: header "OFF" (maybe with ST/C/N prefixes), then "nv nf ne", then nv vertex lines and
// nf face lines "n i1 .. in [colour]". OpenMesh's reader loops over whatever counts it reads
// (a face size of "-2" made it spin for 2^32 rounds, found by fuzz_polygon), so the whole body
// is checked here line by line: counts, face sizes, indices and coordinates.
void prescan_off(const std::string& bytes, const std::string& where, const LoadOptions& opt) {
  const OffLines lines = off_lines(bytes);
  const auto [nv, nf] = check_off_header(lines, bytes, where, opt);
  check_off_vertices(lines, 2, nv, where);
  check_off_faces(lines, 2 + nv, nf, nv, where);
}

// PLY: OpenMesh's header parser trusts the header's shape (a "property" before any "element"
// crashed it, found by fuzz_polygon), so the header is checked line by line here, and the
// element counts against the file size.
bool ply_scalar_type(std::string_view t) {
  static const char* types[] = {"char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
                                "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  for (const char* k : types)
    if (t == k) return true;
  return false;
}

bool plain_name(std::string_view t) {
  return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

void prescan_ply(const std::string& bytes, const std::string& where, const LoadOptions& opt) {
  if (bytes.compare(0, 4, "ply\n") != 0 && bytes.compare(0, 5, "ply\r\n") != 0)
    throw InputError(where, "not a PLY file (no 'ply' header line)");
  // "end_header" must be a line of its own: OpenMesh spun on "end_header\0..." (fuzz_polygon).
  const auto end = bytes.find("\nend_header");
  if (end == std::string::npos) throw InputError(where, "PLY header has no end_header line");
  const std::size_t after = end + 11;
  if (!(bytes.compare(after, 1, "\n") == 0 || bytes.compare(after, 2, "\r\n") == 0))
    throw InputError(where, "PLY header: end_header must end its line");
  std::istringstream in(bytes.substr(0, end));
  std::string line;
  long long total = 0;
  int line_no = 0;
  bool have_element = false, have_format = false;
  while (std::getline(in, line)) {
    ++line_no;
    const auto tok = split_ws(line);
    const auto bad = [&](const std::string& what) {
      return InputError(where, "PLY header line " + std::to_string(line_no) + ": " + what);
    };
    if (tok.empty()) continue;
    if (line_no == 1) continue;  // "ply"
    if (tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "format") {
      // OpenMesh parses the version as a number and spun on "glt1.0" (found by fuzz_polygon).
      if (tok.size() != 3 || tok[2] != "1.0" ||
          (tok[1] != "ascii" && tok[1] != "binary_little_endian" && tok[1] != "binary_big_endian"))
        throw bad("unknown format '" + std::string(trim(line)).substr(0, 60) + "'");
      have_format = true;
    } else if (tok[0] == "element") {
      long long n;
      if (tok.size() != 3 || !plain_name(tok[1]) || !parse_long(tok[2], n) || n < 0)
        throw bad("bad element line '" + std::string(trim(line)).substr(0, 60) + "'");
      if ((tok[1] == "vertex" && n > opt.max_vertices) || (tok[1] == "face" && n > opt.max_faces))
        throw InputError(
            where, "PLY header claims " + std::to_string(n) + " " + std::string(tok[1]) + " elements, above the limit");
      total += n;
      if (total > static_cast<long long>(bytes.size()))
        throw InputError(where, "PLY header claims more elements than the file can hold (truncated?)");
      have_element = true;
    } else if (tok[0] == "property") {
      if (!have_element) throw bad("property before any element");
      const bool list = tok.size() == 5 && tok[1] == "list" && ply_scalar_type(tok[2]) && ply_scalar_type(tok[3]) &&
                        plain_name(tok[4]);
      const bool scalar = tok.size() == 3 && ply_scalar_type(tok[1]) && plain_name(tok[2]);
      if (!list && !scalar) throw bad("bad property line '" + std::string(trim(line)).substr(0, 60) + "'");
    } else {
      throw bad("unknown keyword '" + std::string(tok[0]).substr(0, 40) + "'");
    }
  }
  if (!have_format) throw InputError(where, "PLY header has no format line");
}

// STL: binary when the size matches 84 + 50 n exactly, ASCII when it starts with "solid".
bool stl_is_binary(const std::string& bytes, const std::string& where) {
  if (bytes.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84 + 50ull * n == bytes.size()) return true;
  }
  if (bytes.compare(0, 5, "solid") == 0 && bytes.find("facet") != std::string::npos) return false;
  if (bytes.size() < 84) throw InputError(where, "STL file is truncated (" + std::to_string(bytes.size()) + " bytes)");
  std::uint32_t n;
  std::memcpy(&n, bytes.data() + 80, 4);
  throw InputError(where, "binary STL header says " + std::to_string(n) + " triangles (" +
                              std::to_string(84 + 50ull * n) + " bytes) but the file has " +
                              std::to_string(bytes.size()) + " bytes");
}

// OpenMesh reports through omerr/omlog/omout; the library never prints, so they are switched
// off while a reader runs. (Redirecting them with connect/disconnect is not an option:
// OpenMesh's disconnect leaks the target wrapper, which LeakSanitizer flags on every load.)
class SilencedOpenMeshLog {
 public:
  SilencedOpenMeshLog() {
    for (int i = 0; i < 3; ++i) {
      was_enabled_[i] = streams()[i]->is_enabled();
      streams()[i]->disable();
    }
  }
  ~SilencedOpenMeshLog() {
    for (int i = 0; i < 3; ++i)
      if (was_enabled_[i]) streams()[i]->enable();
  }

 private:
  static std::array<OpenMesh::mostream*, 3> streams() { return {&omerr(), &omlog(), &omout()}; }
  bool was_enabled_[3] = {true, true, true};
};

std::mutex& openmesh_mutex() {
  static std::mutex m;  // the readers and their log streams are process-wide singletons
  return m;
}

// Checks the file where OpenMesh's reader would trust it (and collects the OBJ groups), and
// returns the reader options the format needs.
OMIO::Options prescan(const std::string& bytes, const std::string& format, const std::string& where,
                      const LoadOptions& options, ObjGroups& groups) {
  OMIO::Options opt;
  if (format == "obj") {
    prescan_obj(bytes, where, options, groups);
  } else if (format == "off") {
    prescan_off(bytes, where, options);
  } else if (format == "ply") {
    prescan_ply(bytes, where, options);
    // OpenMesh's PLY reader reads colour properties only when asked to.
    opt += OMIO::Options::VertexColor;
    opt += OMIO::Options::FaceColor;
  } else if (format == "stl") {
    if (stl_is_binary(bytes, where)) opt += OMIO::Options::Binary;
  } else {
    throw InputError(where, "unknown mesh format '" + format + "'");
  }
  return opt;
}

// Runs OpenMesh's reader into `importer`, its exceptions and failures turned into InputErrors.
// `opt` is a copy: the reader writes back the options it found in the file, which nothing reads.
void read_with_openmesh(const std::string& bytes, const std::string& format, const std::string& where,
                        OMIO::Options opt, SoupImporter& importer) {
  bool ok = false;
  {
    std::lock_guard<std::mutex> lock(openmesh_mutex());
    SilencedOpenMeshLog silence;
    std::istringstream in(bytes, std::ios::in | std::ios::binary);
    try {
      ok = OMIO::IOManager().read(in, format, importer, opt);
    } catch (const ImportAbort& a) {
      throw InputError(where, a.message);
    } catch (const std::bad_alloc&) {
      throw InputError(where, "out of memory while reading (absurd counts?)");
    } catch (const std::exception& e) {
      throw InputError(where, std::string("reader failed: ") + e.what());
    }
  }
  if (!importer.first_error.empty()) throw InputError(where, importer.first_error);
  if (!ok) throw InputError(where, "OpenMesh could not read this " + format + " file (malformed or truncated)");
}

// The colour of triangle `t` of polygon `p`: the polygon's own, else the average of its
// coloured corners (white when none is).
Color triangle_color(const SoupImporter& importer, std::size_t p, const Face& t) {
  Color c;
  if (importer.face_color[p]) {
    c = *importer.face_color[p];
  } else {
    Color sum{0, 0, 0, 0};
    int n = 0;
    for (int v : t)
      if (importer.vertex_color[v]) {
        const Color& vc = *importer.vertex_color[v];
        sum.r += vc.r, sum.g += vc.g, sum.b += vc.b, sum.a += vc.a, ++n;
      }
    if (n > 0) c = Color{sum.r / n, sum.g / n, sum.b / n, sum.a / n};
  }
  return c;
}

// The triangle mesh of the polygon soup OpenMesh read: each polygon triangulated, with its
// source polygon, OBJ group and colour.
TriangleMesh mesh_from_soup(SoupImporter& importer, const ObjGroups& groups, const std::string& where,
                            const LoadOptions& options) {
  TriangleMesh mesh;
  mesh.vertices = std::move(importer.points);
  bool polygons_split = false;
  const bool colors = importer.any_face_color || importer.any_vertex_color;
  // OpenMesh reads every "f" line as one polygon (ours keeps invalid ones as empty polygons), so
  // the pre-scan's groups line up with the polygons; if they ever do not, the parts stay unnamed.
  const bool grouped = groups.named && groups.face_group.size() == importer.polygons.size();
  if (groups.named && !grouped)
    mesh.warnings.push_back("the OBJ groups could not be matched to the faces OpenMesh read; parts are unnamed");
  if (grouped) mesh.group_names = groups.names;
  for (std::size_t p = 0; p < importer.polygons.size(); ++p) {
    const auto& poly = importer.polygons[p];
    if (poly.size() < 3) continue;  // the reader passed a point or a line: nothing to fold
    const auto tris = triangulate_polygon(mesh.vertices, poly);
    if (tris.size() != 1) polygons_split = true;
    for (const Face& t : tris) {
      mesh.faces.push_back(t);
      mesh.source_face.push_back(static_cast<int>(p));
      if (grouped) mesh.face_group.push_back(groups.face_group[p]);
      if (colors) mesh.face_colors.push_back(triangle_color(importer, p, t));
    }
    if (static_cast<long long>(mesh.faces.size()) > options.max_faces)
      throw InputError(where, "more than " + std::to_string(options.max_faces) + " triangles");
  }
  // One triangle per file face, none skipped: the identity map is implied.
  if (!polygons_split && mesh.faces.size() == importer.polygons.size()) mesh.source_face.clear();
  return mesh;
}

}  // namespace

TriangleMesh load_polygon_file(const std::string& bytes, const std::string& format, const std::string& where,
                               const LoadOptions& options) {
  if (bytes.empty()) throw InputError(where, "file is empty");
  ObjGroups groups;
  const OMIO::Options opt = prescan(bytes, format, where, options, groups);
  SoupImporter importer(static_cast<std::size_t>(options.max_vertices), static_cast<std::size_t>(options.max_faces));
  read_with_openmesh(bytes, format, where, opt, importer);
  return mesh_from_soup(importer, groups, where, options);
}

}  // namespace foldkit
