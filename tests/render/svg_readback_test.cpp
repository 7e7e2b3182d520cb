// Reads the SVG sheets back and checks them against the net, not against the layout's own
// bookkeeping: the cut outline of each piece is the piece's outer boundary (the sides of its
// faces that are not creases of the laid-out tree) plus one excursion per glue tab; every seam
// has one tab and two equal labels, in the two faces of its edge; no tab overlaps a face or
// another tab (exact, CGAL Epeck); the groups are `print`, `score`, `cut`, in mm, without
// transforms.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "foldkit/io/atomic_file.hpp"
#include "foldkit/layout/layout_net.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/render/render_layout.hpp"
#include "test_nets.hpp"

namespace foldkit {
namespace {

namespace fs = std::filesystem;
using EK = CGAL::Exact_predicates_exact_constructions_kernel;

struct SvgPath {
  std::map<std::string, std::string> attrs;
  std::vector<std::vector<Vec2>> subpaths;  // M/L/C points (curves: end points only)
  bool closed = false;
};

std::vector<SvgPath> paths_of_group(const std::string& svg, const std::string& id) {
  const std::string open = "<g id=\"" + id + "\"";
  const auto at = svg.find(open);
  EXPECT_NE(at, std::string::npos) << "no group " << id;
  if (at == std::string::npos) return {};
  const auto end = svg.find("</g>", at);
  const std::string body = svg.substr(at, end - at);
  std::vector<SvgPath> out;
  // Scanned by hand, not with std::regex: libstdc++'s regex recurses once per character, so
  // "<path([^>]*)/>" over a long d attribute overflowed the stack (found by the ASan build).
  const auto npos = std::string::npos;
  for (auto start = body.find("<path"); start != npos; start = body.find("<path", start + 1)) {
    const auto gt = body.find('>', start);
    if (gt == npos) break;
    if (body[gt - 1] != '/') continue;  // only self-closing <path .../> elements
    SvgPath p;
    const std::string a = body.substr(start + 5, gt - 1 - (start + 5));
    // name="value" pairs; the name is the run of [a-z-] before ="
    for (auto eq = a.find("=\""); eq != npos; eq = a.find("=\"", eq)) {
      auto name = eq;
      while (name > 0 && ((a[name - 1] >= 'a' && a[name - 1] <= 'z') || a[name - 1] == '-')) --name;
      const auto close = a.find('"', eq + 2);
      if (close == npos) break;
      if (name < eq) p.attrs[a.substr(name, eq - name)] = a.substr(eq + 2, close - eq - 2);
      eq = close + 1;
    }
    std::istringstream d(p.attrs["d"]);
    std::string tok;
    char cmd = 0;
    std::vector<double> nums;
    auto flush = [&] {
      if (cmd == 'M') p.subpaths.emplace_back();
      // Curves (glyphs) keep their end points only.
      const std::size_t step = cmd == 'C' ? 6 : 2;
      for (std::size_t i = 0; i + step <= nums.size(); i += step)
        p.subpaths.back().push_back({nums[i + step - 2], nums[i + step - 1]});
      nums.clear();
    };
    while (d >> tok) {
      if (std::isalpha(static_cast<unsigned char>(tok[0]))) {
        if (cmd) flush();
        cmd = tok[0];
        if (cmd == 'Z') p.closed = true;
        tok = tok.substr(1);
        if (tok.empty()) continue;
      }
      nums.push_back(std::stod(tok));
    }
    if (cmd) flush();
    out.push_back(std::move(p));
  }
  return out;
}

bool near(Vec2 a, Vec2 b, double tol = 2e-4) { return norm(a - b) <= tol; }

// Distance of p from the segment a-b, and where along it (0..1).
double segment_distance(Vec2 p, Vec2 a, Vec2 b, double* along = nullptr) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  if (along) *along = t;
  return norm(p - (a + t * d));
}

// Convex polygon shrunk towards its centroid by `d` mm (to ignore the SVG's 1e-4 mm rounding
// where a tab meets its own edge).
std::vector<EK::Point_2> shrunk(const std::vector<Vec2>& poly, double d) {
  Vec2 c{0, 0};
  for (const Vec2& p : poly) c = c + p;
  c = (1.0 / poly.size()) * c;
  std::vector<EK::Point_2> out;
  for (const Vec2& p : poly) {
    const double len = norm(p - c);
    const Vec2 q = len > d ? p + (d / len) * (c - p) : c;
    out.push_back({q.x, q.y});
  }
  return out;
}

bool interiors_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  const auto pa = shrunk(a, 1e-3), pb = shrunk(b, 1e-3);
  // Fan triangles of the two convex polygons; any closed intersection of the shrunk sets
  // means the interiors overlap.
  for (std::size_t i = 1; i + 1 < pa.size(); ++i)
    for (std::size_t j = 1; j + 1 < pb.size(); ++j) {
      const EK::Triangle_2 ta(pa[0], pa[i], pa[i + 1]), tb(pb[0], pb[j], pb[j + 1]);
      if (ta.is_degenerate() || tb.is_degenerate()) continue;
      if (CGAL::do_intersect(ta, tb)) return true;
    }
  return false;
}

struct Readback {
  int seams = 0, tabs = 0, untabbed = 0;
};

// One side of a face that is on a piece's boundary.
struct BoundarySideRef {
  int face, k, edge;
  Vec2 a, b;
};

Readback check_svg_against_net(const Net& net, const LayoutOptions& lo, const std::string& name) {
  const LayoutResult L = layout_net(net, lo);
  const fs::path dir = fs::temp_directory_path() / ("foldkit-svg-readback-" + std::to_string(::getpid()) + "-" + name);
  fs::create_directories(dir);
  RenderOptions ro;
  ro.color_faces = true;
  const auto files = render_layout(L, ro, (dir / "sheet.svg").string());
  EXPECT_EQ(files.size(), L.pages.size());

  const MeshTopology topo = build_topology(net.mesh, name);
  std::vector<bool> crease(topo.num_edges(), false);
  for (int f = 0; f < net.num_faces(); ++f)
    if (L.parent[f] >= 0) crease[net.parent_edge[f]] = true;
  int seam_edges = 0;
  for (int e = 0; e < topo.num_edges(); ++e) seam_edges += !crease[e];

  std::map<int, int> tabs_per_edge;     // mesh edge -> tabs found in the cut outlines
  std::vector<std::vector<Vec2>> tabs;  // every tab polygon, with its page
  std::vector<int> tab_page;
  std::map<int, std::vector<std::pair<std::string, int>>> labels_of_seam;  // seam -> (text, face)
  std::vector<std::vector<Vec2>> strips;                                   // glue strip outlines, with their page
  std::vector<int> strip_page, strip_seam_of_cut;                          // ... and the strip index of the cut
  std::map<int, std::vector<std::string>> strip_labels;                    // seam -> texts printed on its strip
  for (std::size_t pg = 0; pg < files.size(); ++pg) {
    const std::string svg = read_file(files[pg]);
    EXPECT_EQ(svg.find("transform"), std::string::npos) << "a transform in " << files[pg];
    EXPECT_NE(svg.find("width=\"" + std::to_string(static_cast<int>(L.paper.width_mm)) + "mm\""), std::string::npos);
    EXPECT_NE(svg.find("viewBox=\"0 0 "), std::string::npos);

    // Boundary sides of every face on this page, from the net and the laid-out tree.
    std::vector<BoundarySideRef> sides;
    for (int f = 0; f < net.num_faces(); ++f) {
      if (L.face_page[f] != static_cast<int>(pg)) continue;
      for (int k = 0; k < 3; ++k) {
        const int e = topo.face_edges[f][k];
        if (!crease[e]) sides.push_back({f, k, e, L.face_points[f][k], L.face_points[f][(k + 1) % 3]});
      }
    }
    std::vector<int> side_seen(sides.size(), 0);

    const std::vector<SvgPath> cuts = paths_of_group(svg, "cut");
    for (const SvgPath& cut : cuts) {
      EXPECT_TRUE(cut.closed);
      if (cut.attrs.count("data-strip")) {
        // A glue strip: a separate convex outline, read back below.
        EXPECT_EQ(cut.subpaths.size(), 1u);
        if (cut.subpaths.size() == 1) {
          strips.push_back(cut.subpaths[0]);
          strip_page.push_back(static_cast<int>(pg));
          strip_seam_of_cut.push_back(std::stoi(cut.attrs.at("data-strip")));
        }
        continue;
      }
      EXPECT_EQ(cut.subpaths.size(), 1u);
      if (cut.subpaths.size() != 1) continue;
      const std::vector<Vec2>& poly = cut.subpaths[0];
      // Corners of the outline that are face corners, in order; what lies between two of them
      // is either nothing (a plain boundary side) or one glue tab.
      std::vector<int> corner_at;
      for (int i = 0; i < static_cast<int>(poly.size()); ++i)
        for (const auto& s : sides)
          if (near(poly[i], s.a)) {
            corner_at.push_back(i);
            break;
          }
      EXPECT_GE(corner_at.size(), 3u);
      for (std::size_t c = 0; c < corner_at.size(); ++c) {
        const int i0 = corner_at[c], i1 = corner_at[(c + 1) % corner_at.size()];
        const Vec2 p = poly[i0], q = poly[i1];
        int side = -1;
        for (int s = 0; s < static_cast<int>(sides.size()); ++s)
          if (near(sides[s].a, p) && near(sides[s].b, q)) side = s;
        EXPECT_GE(side, 0) << name << ": outline step (" << p.x << ", " << p.y << ") -> (" << q.x << ", " << q.y
                           << ") is no boundary side of a face";
        if (side < 0) continue;
        ++side_seen[side];
        std::vector<Vec2> between;
        for (int i = (i0 + 1) % static_cast<int>(poly.size()); i != i1; i = (i + 1) % static_cast<int>(poly.size()))
          between.push_back(poly[i]);
        if (between.empty()) continue;
        // A tab: two outer corners off the edge, with base corners on the edge when it covers
        // only part of it.
        std::vector<Vec2> tab;
        std::vector<Vec2> off;
        for (const Vec2& v : between) (segment_distance(v, p, q) < 2e-4 ? tab : off).push_back(v);
        EXPECT_EQ(off.size(), 2u) << name << ": excursion of " << between.size() << " points";
        EXPECT_LE(tab.size(), 2u);
        std::vector<Vec2> quad;
        quad.push_back(
            between.size() == 4 || (between.size() == 3 && segment_distance(between[0], p, q) < 2e-4) ? between[0] : p);
        for (const Vec2& v : off) quad.push_back(v);
        quad.push_back(segment_distance(between.back(), p, q) < 2e-4 ? between.back() : q);
        // The outer corners lie on the far side of the edge from the face's third corner.
        const Vec2 inside = L.face_points[sides[side].face][(sides[side].k + 2) % 3];
        for (const Vec2& v : off) EXPECT_LT(cross(q - p, v - p) * cross(q - p, inside - p), 0) << name;
        tabs.push_back(quad);
        tab_page.push_back(static_cast<int>(pg));
        ++tabs_per_edge[sides[side].edge];
      }
    }
    for (std::size_t s = 0; s < sides.size(); ++s)
      EXPECT_EQ(side_seen[s], 1) << name << ": boundary side of face " << sides[s].face << " appears " << side_seen[s]
                                 << " times in the cut outlines";

    for (const SvgPath& p : paths_of_group(svg, "print")) {
      if (p.attrs.count("data-role") && p.attrs.at("data-role") == "strip")
        strip_labels[std::stoi(p.attrs.at("data-seam"))].push_back(p.attrs.at("data-text"));
      if (p.attrs.count("data-role") == 0 || p.attrs.at("data-role") != "seam") continue;
      const int face = std::stoi(p.attrs.at("data-face"));
      labels_of_seam[std::stoi(p.attrs.at("data-seam"))].push_back({p.attrs.at("data-text"), face});
      // The glyphs sit inside their face: their points' centroid is inside its triangle.
      Vec2 c{0, 0};
      int n = 0;
      for (const auto& sp : p.subpaths)
        for (const Vec2& v : sp) c = c + v, ++n;
      c = (1.0 / n) * c;
      const auto& t = L.face_points[face];
      const double s0 = cross(t[1] - t[0], c - t[0]), s1 = cross(t[2] - t[1], c - t[1]),
                   s2 = cross(t[0] - t[2], c - t[2]);
      EXPECT_TRUE((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0))
          << name << ": label " << p.attrs.at("data-text") << " outside face " << face;
    }
    // Creases are on the score layer, and only there.
    int creases_here = 0;
    for (int f = 0; f < net.num_faces(); ++f)
      creases_here += L.face_page[f] == static_cast<int>(pg) && L.parent[f] >= 0;
    int score_paths = 0;
    for (const SvgPath& p : paths_of_group(svg, "score")) score_paths += p.attrs.count("data-strip") == 0;
    EXPECT_EQ(score_paths, creases_here) << name;
  }

  // Every seam: at most one tab (exactly one unless reported untabbed), two equal labels in the
  // two faces of its edge, and the labels of different seams differ.
  Readback r;
  r.seams = seam_edges;
  for (const auto& [e, n] : tabs_per_edge) {
    EXPECT_FALSE(crease[e]);
    EXPECT_EQ(n, 1) << name << ": edge " << e << " has " << n << " tabs";
  }
  r.tabs = static_cast<int>(tabs.size());
  r.untabbed = seam_edges - static_cast<int>(tabs_per_edge.size());
  EXPECT_EQ(r.untabbed, L.untabbed_seams) << name;
  EXPECT_EQ(static_cast<int>(labels_of_seam.size()), seam_edges) << name;
  std::set<std::string> texts;
  for (const auto& [seam, labels] : labels_of_seam) {
    EXPECT_EQ(labels.size(), 2u) << name << ": seam " << seam;
    if (labels.size() != 2) continue;
    EXPECT_EQ(labels[0].first, labels[1].first);
    texts.insert(labels[0].first);
    bool share_a_cut_edge = false;
    for (int k = 0; k < 3; ++k) {
      const int e = topo.face_edges[labels[0].second][k];
      share_a_cut_edge |= !crease[e] && topo.other_face(e, labels[0].second) == labels[1].second;
    }
    EXPECT_TRUE(share_a_cut_edge) << name << ": labels " << labels[0].first << " in faces " << labels[0].second
                                  << " and " << labels[1].second;
  }
  EXPECT_EQ(static_cast<int>(texts.size()), seam_edges);

  // No tab overlaps a face or another tab (exact).
  for (std::size_t t = 0; t < tabs.size(); ++t) {
    for (int f = 0; f < net.num_faces(); ++f) {
      if (L.face_page[f] != tab_page[t]) continue;
      const auto& tri = L.face_points[f];
      EXPECT_FALSE(interiors_overlap(tabs[t], {tri.begin(), tri.end()}))
          << name << ": tab " << t << " overlaps face " << f;
    }
    for (std::size_t u = t + 1; u < tabs.size(); ++u) {
      if (tab_page[u] != tab_page[t]) continue;
      EXPECT_FALSE(interiors_overlap(tabs[t], tabs[u])) << name << ": tabs " << t << ", " << u;
    }
  }
  // Every seam without a tab has a glue strip (a separate convex outline) with the seam's label
  // on both halves; strips overlap no face, tab or other strip (exact).
  EXPECT_EQ(static_cast<int>(strips.size()), L.glue_strips) << name;
  EXPECT_EQ(L.glue_strips, r.untabbed) << name;
  for (const Seam& s : L.seams) {
    if (s.tab >= 0) continue;
    EXPECT_EQ(strip_labels[s.index], std::vector<std::string>(2, s.label)) << name << ": strip of seam " << s.label;
  }
  for (std::size_t k = 0; k < strips.size(); ++k) {
    for (int f = 0; f < net.num_faces(); ++f) {
      if (L.face_page[f] != strip_page[k]) continue;
      const auto& tri = L.face_points[f];
      EXPECT_FALSE(interiors_overlap(strips[k], {tri.begin(), tri.end()}))
          << name << ": strip " << k << " on face " << f;
    }
    for (std::size_t t = 0; t < tabs.size(); ++t)
      if (tab_page[t] == strip_page[k]) {
        EXPECT_FALSE(interiors_overlap(strips[k], tabs[t])) << name << ": strip on tab";
      }
    for (std::size_t u = k + 1; u < strips.size(); ++u)
      if (strip_page[u] == strip_page[k]) {
        EXPECT_FALSE(interiors_overlap(strips[k], strips[u])) << name << ": strips";
      }
  }
  fs::remove_all(dir);
  return r;
}

TEST(SvgReadback, OctahedronEverySeamTabbed) {
  const Readback r = check_svg_against_net(test::bfs_net("classic/octahedron.off"), {}, "octahedron");
  EXPECT_EQ(r.seams, 5);
  EXPECT_EQ(r.tabs, 5);
}

TEST(SvgReadback, StarDepthFirstNet) {
  // This net's flat layout overlaps itself, so some seams have no room for a tab at all.
  const Readback r = check_svg_against_net(test::bfs_net("classic/star.off", TreeKind::DepthFirst), {}, "star");
  EXPECT_EQ(r.seams, 13);
  EXPECT_EQ(r.tabs + r.untabbed, r.seams);
  EXPECT_GT(r.tabs, 0);
}

TEST(SvgReadback, SplitSphereOnSeveralPagesWithMarks) {
  LayoutOptions o;
  o.size = LayoutOptions::Size::Height;
  o.size_value = 150;
  o.registration_marks = true;
  const Readback r = check_svg_against_net(test::bfs_net("classic/sphere.off"), o, "sphere");
  EXPECT_GT(r.tabs, 0);
}

TEST(SvgReadback, RegistrationMarksArePrintedAndTheNetKeepsClear) {
  LayoutOptions o;
  o.registration_marks = true;
  const LayoutResult L = layout_net(test::bfs_net("classic/octahedron.off"), o);
  const fs::path dir = fs::temp_directory_path() / ("foldkit-svg-marks-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto files = render_layout(L, {}, (dir / "m.svg").string());
  const std::string svg = read_file(files[0]);
  int squares = 0, brackets = 0;
  for (const SvgPath& p : paths_of_group(svg, "print")) {
    const auto it = p.attrs.find("data-registration");
    if (it == p.attrs.end()) continue;
    if (it->second == "square") {
      ++squares;
      ASSERT_EQ(p.subpaths.size(), 1u);
      EXPECT_TRUE(near(p.subpaths[0][0], {15, 20}));
      EXPECT_TRUE(near(p.subpaths[0][2], {20, 25}));
    } else {
      ++brackets;
      EXPECT_EQ(p.attrs.at("stroke-width"), "0.3");
    }
  }
  EXPECT_EQ(squares, 1);
  EXPECT_EQ(brackets, 3);
  for (const SvgPath& p : paths_of_group(svg, "cut")) EXPECT_TRUE(p.attrs.count("data-registration") == 0);
  // Every cut point stays 7 mm inside the mark rectangle (A4: 15..195 x 20..250).
  for (const SvgPath& p : paths_of_group(svg, "cut"))
    for (const Vec2& v : p.subpaths[0]) {
      EXPECT_GE(v.x, 15 + 7 - 1e-9);
      EXPECT_LE(v.x, 195 - 7 + 1e-9);
      EXPECT_GE(v.y, 20 + 7 - 1e-9);
      EXPECT_LE(v.y, 250 - 7 + 1e-9);
    }
  fs::remove_all(dir);
}

TEST(SvgReadback, Bunny128ShortTabsStillCheckOut) {
  // A BFS net overlaps itself in places, so some seams stay untabbed; every tab placed, the
  // shorter fallback ones included, must still pass the checks.
  const Readback r = check_svg_against_net(test::bfs_net("paper/bunny-128.off", TreeKind::SteepestEdge), {}, "bunny");
  EXPECT_GT(r.tabs, r.seams / 2);
}

}  // namespace
}  // namespace foldkit
