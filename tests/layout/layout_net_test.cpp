// layout_net on real nets: tabs, labels, scale, splitting, fold order, page bounds.
#include "foldkit/layout/layout_net.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "foldkit/error.hpp"
#include "foldkit/layout/glue_tab.hpp"
#include "foldkit/layout/layout_to_json.hpp"
#include "foldkit/layout/pack_pages.hpp"
#include "foldkit/net/net_file.hpp"
#include "test_nets.hpp"

namespace foldkit {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using ETriangle = EK::Triangle_2;

ETriangle exact_triangle(Vec2 a, Vec2 b, Vec2 c) {
  return {EK::Point_2(a.x, a.y), EK::Point_2(b.x, b.y), EK::Point_2(c.x, c.y)};
}

// Interiors overlap when the exact intersection has positive area (a triangle or polygon);
// a point or a segment is mere contact.
bool exact_overlap(const ETriangle& a, const ETriangle& b) {
  const auto r = CGAL::intersection(a, b);
  if (!r) return false;
  if (const auto* t = boost::get<ETriangle>(&*r)) return t->area() != 0;
  if (const auto* v = boost::get<std::vector<EK::Point_2>>(&*r)) return v->size() >= 3;
  return false;
}

std::vector<ETriangle> fan(const std::vector<Vec2>& convex) {
  std::vector<ETriangle> out;
  for (std::size_t i = 1; i + 1 < convex.size(); ++i)
    out.push_back(exact_triangle(convex[0], convex[i], convex[i + 1]));
  return out;
}

// Independent of the layout code's own check (separating edges with exact predicates): exact
// triangle-triangle intersection constructions (Epeck). The tab is shrunk by 1 micrometre
// first, the contact tolerance documented in docs/layout.md (shared net corners are stored per
// face and may differ by rounding).
void expect_tabs_clear(const LayoutResult& L) {
  for (std::size_t t = 0; t < L.tabs.size(); ++t) {
    const GlueTab& tab = L.tabs[t];
    const auto probe = fan(inset_convex({tab.corners.begin(), tab.corners.end()}, 1e-3));
    for (std::size_t f = 0; f < L.face_points.size(); ++f) {
      if (L.face_page[f] != tab.page) continue;
      const auto& p = L.face_points[f];
      const ETriangle face = exact_triangle(p[0], p[1], p[2]);
      for (const auto& tri : probe)
        EXPECT_FALSE(exact_overlap(tri, face))
            << "tab " << t << " (face " << tab.face << ") overlaps face " << f << "; own check says "
            << convex_interiors_overlap(inset_convex({tab.corners.begin(), tab.corners.end()}, 1e-3),
                                        {p.begin(), p.end()});
    }
    for (std::size_t u = 0; u < L.tabs.size(); ++u) {
      if (u == t || L.tabs[u].page != tab.page) continue;
      const auto other = fan({L.tabs[u].corners.begin(), L.tabs[u].corners.end()});
      for (const auto& a : probe)
        for (const auto& b : other) EXPECT_FALSE(exact_overlap(a, b)) << "tab " << t << " overlaps tab " << u;
    }
  }
}

// The independent check itself can fail.
TEST(ExactOverlap, SeesOverlapAndContact) {
  const ETriangle a = exact_triangle({0, 0}, {1, 0}, {0, 1});
  EXPECT_FALSE(exact_overlap(a, exact_triangle({1, 0}, {1, 1}, {0, 1})));
  EXPECT_TRUE(exact_overlap(a, exact_triangle({0.5, 0.1}, {1, 1}, {0.1, 0.5})));
}

void expect_one_tab_per_seam_or_reported(const LayoutResult& L) {
  std::map<int, int> tabs_of_seam;
  for (const GlueTab& t : L.tabs) ++tabs_of_seam[t.seam];
  int untabbed = 0;
  for (const Seam& s : L.seams) {
    const int n = tabs_of_seam.count(s.index) ? tabs_of_seam[s.index] : 0;
    EXPECT_LE(n, 1) << "seam " << s.label;
    if (n == 0) {
      ++untabbed;
      EXPECT_EQ(s.tab, -1);
    } else {
      ASSERT_GE(s.tab, 0);
      EXPECT_EQ(L.tabs[s.tab].seam, s.index);
      EXPECT_TRUE(s.tab_on_face == s.faces[0] || s.tab_on_face == s.faces[1]);
    }
  }
  EXPECT_EQ(untabbed, L.untabbed_seams);
  int reported = 0;
  for (const auto& w : L.warnings) reported += w.find("has no glue tab") != std::string::npos;
  EXPECT_EQ(reported, untabbed);
}

void expect_tab_angles_within(const LayoutResult& L, const Net& net, double max_deg) {
  const MeshTopology topo = build_topology(net.mesh);
  for (const GlueTab& t : L.tabs) {
    const auto& c = t.corners;
    const Vec2 base = c[3] - c[0];
    const double ang_a = std::acos(dot(base, c[1] - c[0]) / (norm(base) * norm(c[1] - c[0])));
    const double ang_b = std::acos(dot(-1.0 * base, c[2] - c[3]) / (norm(base) * norm(c[2] - c[3])));
    // Below the corner angle of the face the tab is glued under, at the same mesh vertex.
    const Seam& s = L.seams[t.seam];
    const int other = s.faces[0] == t.face ? s.faces[1] : s.faces[0];
    const int k = topo.local_index(t.edge, t.face);
    const auto& tf = net.mesh.faces[t.face];
    const auto& of = net.mesh.faces[other];
    auto corner_of_other = [&](int v) {
      for (int i = 0; i < 3; ++i)
        if (of[i] == v) return corner_angle(net.flat[other], i);
      ADD_FAILURE() << "vertex not in the other face";
      return 0.0;
    };
    const Vec2 a = L.face_points[t.face][k], b = L.face_points[t.face][(k + 1) % 3];
    // At most max_deg; steeper (up to 80 degrees) only on a short seam, where even a
    // near-triangular tab (top 3 % of the edge) at the usual angles is lower than 1 mm.
    const double usual_a = std::min(max_deg * M_PI / 180, 0.8 * corner_of_other(tf[k]));
    const double usual_b = std::min(max_deg * M_PI / 180, 0.8 * corner_of_other(tf[(k + 1) % 3]));
    const bool short_seam = max_tab_height(norm(b - a), usual_a, usual_b, 0.03) < 1.0;
    const double limit = (short_seam ? 80 : max_deg) * M_PI / 180 + 1e-9;
    EXPECT_LE(ang_a, limit) << "tab of seam " << s.label;
    EXPECT_LE(ang_b, limit) << "tab of seam " << s.label;
    const bool full_length = norm(c[0] - a) < 1e-9 && norm(c[3] - b) < 1e-9;
    if (full_length) {
      EXPECT_LT(ang_a, corner_of_other(tf[k]));
      EXPECT_LT(ang_b, corner_of_other(tf[(k + 1) % 3]));
    } else {
      // A shorter tab on part of the edge: its base lies on the edge and its outer corners
      // inside the other face as it will be glued (the triangle over the edge with that face's
      // corner angles).
      const Vec2 u = (1.0 / norm(b - a)) * (b - a);
      for (int i : {0, 3}) EXPECT_LT(std::abs(cross(u, c[i] - a)), 1e-9);
      const Vec2 inside = L.face_points[t.face][(k + 2) % 3];
      for (int i : {1, 2}) {
        const double x = dot(c[i] - a, u), y = std::abs(cross(u, c[i] - a));
        EXPECT_LT(cross(u, c[i] - a) * cross(u, inside - a), 0);
        EXPECT_LT(std::atan2(y, x), corner_of_other(tf[k]));
        EXPECT_LT(std::atan2(y, norm(b - a) - x), corner_of_other(tf[(k + 1) % 3]));
      }
    }
    EXPECT_GT(norm(c[2] - c[1]), 0);
  }
}

void expect_labels_pair_up(const LayoutResult& L, const MeshTopology& topo) {
  std::map<int, std::vector<const LayoutLabel*>> by_seam;
  for (const LayoutPage& p : L.pages)
    for (const LayoutLabel& l : p.labels)
      if (l.role == LayoutLabel::Role::Seam) by_seam[l.seam].push_back(&l);
  EXPECT_EQ(by_seam.size(), L.seams.size());
  std::set<std::string> names;
  for (const Seam& s : L.seams) {
    const auto& v = by_seam[s.index];
    ASSERT_EQ(v.size(), 2u) << s.label;
    EXPECT_EQ(v[0]->text, s.label);
    EXPECT_EQ(v[1]->text, s.label);
    EXPECT_EQ(std::set<int>({v[0]->face, v[1]->face}), std::set<int>({s.faces[0], s.faces[1]}));
    EXPECT_TRUE(names.insert(s.label).second) << "label used twice: " << s.label;
    // The label centre lies inside its face, in the third next to its own edge (between the
    // edge and the centroid), so labels of one face do not collide.
    for (const LayoutLabel* l : v) {
      const auto& p = L.face_points[l->face];
      const int k = topo.local_index(s.edge, l->face);
      const std::array<Vec2, 3> t{p[k], p[(k + 1) % 3], (1.0 / 3.0) * (p[0] + p[1] + p[2])};
      const double o = cross(t[1] - t[0], t[2] - t[0]);
      for (int i = 0; i < 3; ++i) EXPECT_GT(cross(t[(i + 1) % 3] - t[i], l->pos - t[i]) * o, 0);
    }
  }
}

void expect_everything_on_the_page(const LayoutResult& L) {
  const double m = L.margin_mm;
  for (const LayoutPage& p : L.pages) {
    for (const LayoutPath& path : p.paths) {
      for (const Vec2& q : path.points) {
        EXPECT_GE(q.x, m - 1e-9);
        EXPECT_GE(q.y, m - 1e-9);
        EXPECT_LE(q.x, p.width_mm - m + 1e-9);
        EXPECT_LE(q.y, p.height_mm - m + 1e-9);
      }
    }
  }
}

// The printed net is congruent to the model at the layout's scale.
void expect_scale_honoured(const LayoutResult& L, const Net& net) {
  for (int f = 0; f < net.num_faces(); ++f)
    for (int i = 0; i < 3; ++i) {
      const Vec3 a = net.mesh.vertices[net.mesh.faces[f][i]], b = net.mesh.vertices[net.mesh.faces[f][(i + 1) % 3]];
      EXPECT_NEAR(norm(L.face_points[f][(i + 1) % 3] - L.face_points[f][i]), L.scale * norm(b - a), 1e-6);
    }
}

void expect_glue_order_grows(const LayoutResult& L, const Net& net) {
  std::set<int> closed_vertices;
  for (std::size_t i = 0; i < L.seams.size(); ++i) EXPECT_EQ(L.seams[i].order, static_cast<int>(i) + 1);
  const MeshTopology topo = build_topology(net.mesh);
  for (std::size_t i = 0; i < L.seams.size(); ++i) {
    const MeshEdge& e = topo.edges[L.seams[i].edge];
    // On a closed genus-0 mesh the cut edges form a spanning tree of the vertices, so every
    // seam after the first can close beside an already closed one.
    if (i > 0) {
      EXPECT_TRUE(closed_vertices.count(e.v0) || closed_vertices.count(e.v1)) << "seam " << i;
    }
    closed_vertices.insert(e.v0);
    closed_vertices.insert(e.v1);
  }
}

// Every item on a page (a piece with its tabs, a glue strip) keeps the blade gap from every
// other: grown by the gap's inscribed part, no polygon of one meets a polygon of another
// (exact constructions, Epeck).
void expect_items_apart(const LayoutResult& L, double gap_mm) {
  struct Poly {
    std::vector<Vec2> pts;
    int item, page;
    double x0, y0, x1, y1;
  };
  std::vector<Poly> polys;
  auto add = [&](std::vector<Vec2> pts, int item, int page) {
    Poly p{std::move(pts), item, page, 1e300, 1e300, -1e300, -1e300};
    for (const Vec2& q : p.pts)
      p.x0 = std::min(p.x0, q.x), p.y0 = std::min(p.y0, q.y), p.x1 = std::max(p.x1, q.x), p.y1 = std::max(p.y1, q.y);
    polys.push_back(std::move(p));
  };
  const int npieces = static_cast<int>(L.pieces.size());
  for (std::size_t f = 0; f < L.face_points.size(); ++f)
    add({L.face_points[f].begin(), L.face_points[f].end()}, L.face_piece[f], L.face_page[f]);
  for (const GlueTab& t : L.tabs) add({t.corners.begin(), t.corners.end()}, L.face_piece[t.face], t.page);
  for (std::size_t k = 0; k < L.strips.size(); ++k)
    add(L.strips[k].outline, npieces + static_cast<int>(k), L.strips[k].page);
  const double d = 0.999 * gap_mm * std::cos(M_PI / 8);
  int pairs = 0;
  for (std::size_t i = 0; i < polys.size(); ++i)
    for (std::size_t j = i + 1; j < polys.size(); ++j) {
      const Poly &a = polys[i], &b = polys[j];
      if (a.page != b.page || a.item == b.item) continue;
      if (a.x1 + gap_mm < b.x0 || b.x1 + gap_mm < a.x0 || a.y1 + gap_mm < b.y0 || b.y1 + gap_mm < a.y0) continue;
      ++pairs;
      const auto ga = fan(grow_convex(a.pts, d));
      bool meet = false;
      for (const auto& s : ga)
        for (const auto& t : fan(b.pts)) meet = meet || exact_overlap(s, t);
      EXPECT_FALSE(meet) << "items " << a.item << " and " << b.item << " on page " << a.page << " closer than "
                         << gap_mm << " mm";
    }
  (void)pairs;
}

// Nothing is left ungluable: every seam has a tab on the net or a glue strip, whose halves are
// tabs under the seam's two faces (side angles within 0.8 of their corners and 45 degrees),
// scored on the seam, and carry the seam's label; the counts match.
void expect_every_seam_glued(const LayoutResult& L, const Net& net) {
  int strips = 0;
  for (const Seam& s : L.seams) {
    if (s.tab >= 0) {
      EXPECT_EQ(s.strip, -1);
      continue;
    }
    ASSERT_GE(s.strip, 0) << "seam " << s.label << " has neither a tab nor a glue strip";
    ++strips;
    const GlueStrip& st = L.strips[s.strip];
    EXPECT_EQ(st.seam, s.index);
    EXPECT_EQ(st.edge, s.edge);
    ASSERT_EQ(st.outline.size(), 6u);
    // The fold is the seam's length at print size; the outline is convex and counter-clockwise
    // on paper (negative shoelace area, y down).
    const Vec2 a = st.fold[0], b = st.fold[1];
    const MeshTopology topo = build_topology(net.mesh);
    const MeshEdge& me = topo.edges[s.edge];
    EXPECT_NEAR(norm(b - a), L.scale * norm(net.mesh.vertices[me.v1] - net.mesh.vertices[me.v0]), 1e-6);
    double area = 0;
    for (std::size_t i = 0; i < 6; ++i) {
      const Vec2 p = st.outline[i], q = st.outline[(i + 1) % 6], r = st.outline[(i + 2) % 6];
      EXPECT_LE(cross(q - p, r - q), 1e-9) << "strip of seam " << s.label << " not convex";
      area += cross(p, q) / 2;
    }
    EXPECT_LT(area, 0);
    EXPECT_TRUE(norm(st.outline[0] - a) < 1e-9 && norm(st.outline[3] - b) < 1e-9);
    // Half i (outline corners 1, 2 for the first face, 4, 5 for the second) hides under face i.
    const Vec2 u = (1.0 / norm(b - a)) * (b - a);
    for (int half = 0; half < 2; ++half) {
      const int face = st.faces[half];
      auto corner = [&](int v) {
        for (int i = 0; i < 3; ++i)
          if (net.mesh.faces[face][i] == v) return corner_angle(net.flat[face], i);
        ADD_FAILURE();
        return 0.0;
      };
      const Vec2 top_a = st.outline[half == 0 ? 1 : 5], top_b = st.outline[half == 0 ? 2 : 4];
      const double ang_a = std::atan2(std::abs(cross(u, top_a - a)), dot(u, top_a - a));
      const double ang_b = std::atan2(std::abs(cross(u, top_b - b)), -dot(u, top_b - b));
      // 45 degrees, or up to 80 on a short seam where a 45-degree half would be under 1 mm.
      const double len = norm(b - a);
      const bool short_seam =
          max_tab_height(len, std::min(M_PI / 4, 0.8 * corner(me.v0)), std::min(M_PI / 4, 0.8 * corner(me.v1))) < 1.0;
      const double cap = short_seam ? 80 * M_PI / 180 : M_PI / 4;
      EXPECT_LE(ang_a, std::min(cap, 0.8 * corner(me.v0)) + 1e-9);
      EXPECT_LE(ang_b, std::min(cap, 0.8 * corner(me.v1)) + 1e-9);
      EXPECT_GT(std::abs(cross(u, top_a - a)), 0.5) << "a strip half lower than 0.5 mm";
    }
    // Labels: the seam's text on each half, inside the strip.
    int texts = 0;
    bool scored = false;
    for (const LayoutPage& p : L.pages) {
      if (p.index != st.page) continue;
      for (const LayoutLabel& l : p.labels)
        if (l.role == LayoutLabel::Role::Strip && l.seam == s.index) {
          ++texts;
          EXPECT_EQ(l.text, s.label);
          for (std::size_t i = 0; i < 6; ++i)
            EXPECT_LE(cross(st.outline[(i + 1) % 6] - st.outline[i], l.pos - st.outline[i]), 0);
        }
      for (const LayoutPath& path : p.paths)
        scored = scored || (path.op == PathOp::Score && path.strip == s.strip && path.points.size() == 2 &&
                            norm(path.points[0] - a) < 1e-9 && norm(path.points[1] - b) < 1e-9);
    }
    EXPECT_EQ(texts, 2) << "strip of seam " << s.label;
    EXPECT_TRUE(scored) << "strip of seam " << s.label << " has no fold line";
  }
  EXPECT_EQ(strips, L.glue_strips);
  EXPECT_EQ(static_cast<int>(L.strips.size()), L.glue_strips);
  EXPECT_EQ(L.glue_strips, L.untabbed_seams);
}

// A seam label whose other side is on another page says which: "p.N" after it.
void expect_page_refs(const LayoutResult& L, const MeshTopology& topo) {
  for (const LayoutPage& p : L.pages)
    for (const LayoutLabel& l : p.labels) {
      if (l.role != LayoutLabel::Role::Seam) continue;
      const Seam& s = L.seams[l.seam];
      const int other = topo.other_face(s.edge, l.face);
      std::string want;
      if (s.strip >= 0 && L.strips[s.strip].page != p.index)
        want = "strip p." + std::to_string(L.strips[s.strip].page + 1);
      else if (L.face_page[other] != p.index) want = "p." + std::to_string(L.face_page[other] + 1);
      std::string got;
      for (const LayoutLabel& r : p.labels)
        if (r.role == LayoutLabel::Role::PageRef && r.seam == l.seam && r.face == l.face) got = r.text;
      EXPECT_EQ(got, want) << "seam " << s.label << " on page " << p.index + 1;
    }
}

void expect_well_formed(const LayoutResult& L, const Net& net) {
  expect_one_tab_per_seam_or_reported(L);
  expect_tabs_clear(L);
  expect_tab_angles_within(L, net, 45);
  const MeshTopology topo = build_topology(net.mesh);
  expect_labels_pair_up(L, topo);
  expect_everything_on_the_page(L);
  expect_scale_honoured(L, net);
  EXPECT_EQ(static_cast<int>(L.seams.size()), topo.num_edges() - (net.num_faces() - static_cast<int>(L.pieces.size())));
  expect_items_apart(L, 2);
  expect_every_seam_glued(L, net);
  expect_page_refs(L, topo);
  // Every page's title names the pieces on it.
  for (const LayoutPage& p : L.pages)
    for (int piece : p.pieces) {
      EXPECT_EQ(L.pieces[piece].page, p.index);
      EXPECT_NE(p.title.find(std::to_string(piece + 1)), std::string::npos) << p.title;
    }
}

bool collides_independently(const LayoutResult& L, const std::array<Vec2, 4>& tab, int page) {
  const auto probe = fan(inset_convex({tab.begin(), tab.end()}, 1e-3));
  for (std::size_t f = 0; f < L.face_points.size(); ++f) {
    if (L.face_page[f] != page) continue;
    const auto& p = L.face_points[f];
    for (const auto& tri : probe)
      if (exact_overlap(tri, exact_triangle(p[0], p[1], p[2]))) return true;
  }
  for (const GlueTab& t : L.tabs) {
    if (t.page != page) continue;
    for (const auto& a : probe)
      for (const auto& b : fan({t.corners.begin(), t.corners.end()}))
        if (exact_overlap(a, b)) return true;
  }
  return false;
}

void expect_untabbed_justified(const LayoutResult& L, const Net& net) {
  const MeshTopology topo = build_topology(net.mesh);
  for (const Seam& s : L.seams) {
    if (s.tab >= 0) continue;
    for (int face : s.faces) {
      const int k = topo.local_index(s.edge, face);
      const auto& p = L.face_points[face];
      // The smallest tab the layout's rules allow: 1 mm, sides at 0.35 x min(45 deg, 0.8 x the
      // corner of the face it is glued under).
      const int other = s.faces[0] == face ? s.faces[1] : s.faces[0];
      auto side_angle = [&](int v) {
        for (int i = 0; i < 3; ++i)
          if (net.mesh.faces[other][i] == v) return 0.35 * std::min(M_PI / 4, 0.8 * corner_angle(net.flat[other], i));
        return 0.0;
      };
      const double a = side_angle(net.mesh.faces[face][k]), b = side_angle(net.mesh.faces[face][(k + 1) % 3]);
      if (max_tab_height(norm(p[(k + 1) % 3] - p[k]), a, b) < 1.0) continue;  // edge too short
      EXPECT_TRUE(
          collides_independently(L, tab_trapezoid(p[k], p[(k + 1) % 3], p[(k + 2) % 3], 1.0, a, b), L.face_page[face]))
          << "seam " << s.label << " left untabbed although a small tab fits on face " << face;
    }
  }
}

TEST(LayoutNet, CubeFitsOnePageWithTabsAndMountainFolds) {
  const Net net = test::bfs_net("classic/cube.off");
  const LayoutResult L = layout_net(net);
  EXPECT_EQ(L.status, LayoutResult::Status::Fits);
  ASSERT_EQ(L.pages.size(), 1u);
  expect_untabbed_justified(L, net);
  expect_well_formed(L, net);
  expect_glue_order_grows(L, net);
  EXPECT_EQ(L.untabbed_seams, 0);
  int mountain = 0, valley = 0, flat = 0, cut = 0;
  for (const LayoutPath& p : L.pages[0].paths) {
    if (p.op == PathOp::Cut) ++cut;
    if (p.op != PathOp::Score) continue;
    if (p.flat) ++flat;
    else if (p.kind == CreaseKind::Mountain) ++mountain;
    else ++valley;
  }
  EXPECT_EQ(cut, 1);
  EXPECT_EQ(valley, 0);  // a cube is convex: every crease folds the printed side out
  EXPECT_EQ(mountain + flat, net.num_faces() - 1);
  EXPECT_GT(flat, 0);  // the diagonals of the cube's square sides are flat creases
  // The cut outline visits every boundary side once, plus two corners per tab, and runs
  // counter-clockwise on paper (negative shoelace area in y-down coordinates).
  const auto& outline = L.pages[0].paths[0].points;
  EXPECT_EQ(outline.size(), 2 * L.seams.size() + 2 * L.tabs.size());
  double area = 0;
  for (std::size_t i = 0; i < outline.size(); ++i) area += cross(outline[i], outline[(i + 1) % outline.size()]);
  area /= 2;
  double faces_area = 0, tabs_area = 0;
  for (const auto& t : L.face_points) faces_area += std::abs(cross(t[1] - t[0], t[2] - t[0])) / 2;
  for (const GlueTab& t : L.tabs)
    for (int i = 0; i < 4; ++i) tabs_area += cross(t.corners[i], t.corners[(i + 1) % 4]) / 2;
  EXPECT_LT(area, 0);
  // A valid net: the outline encloses exactly the faces and the tabs.
  EXPECT_NEAR(-area, faces_area + std::abs(tabs_area), 1e-6 * faces_area);
}

TEST(LayoutNet, HideFlatCreases) {
  const Net net = test::bfs_net("classic/cube.off");
  LayoutOptions o;
  o.hide_flat_creases = true;
  const LayoutResult L = layout_net(net, o);
  for (const LayoutPath& p : L.pages[0].paths) EXPECT_FALSE(p.flat);
}

TEST(LayoutNet, OctahedronAndDfsNetsAreWellFormed) {
  for (TreeKind kind : {TreeKind::BreadthFirst, TreeKind::DepthFirst}) {
    const Net net = test::bfs_net("classic/octahedron.off", kind);
    const LayoutResult L = layout_net(net);
    expect_well_formed(L, net);
    expect_glue_order_grows(L, net);
  }
}

TEST(LayoutNet, Bunny128BfsNet) {
  const Net net = test::bfs_net("paper/bunny-128.off");
  const LayoutResult L = layout_net(net);
  expect_well_formed(L, net);
  expect_glue_order_grows(L, net);
  // A BFS net of the bunny overlaps itself (faces on faces), so some seams cannot have a tab;
  // each untabbed one must be justified: even a 1 mm tab with steep sides collides on both sides.
  expect_untabbed_justified(L, net);
  int valley = 0;
  for (const LayoutPath& p : L.pages[0].paths)
    valley += p.op == PathOp::Score && !p.flat && p.kind == CreaseKind::Valley;
  EXPECT_GT(valley, 0);  // the bunny is not convex
}

// Shorter and near-triangular tabs take seams that no full-length tab fits: never more
// untabbed seams than without them, fewer over a handful of random trees, and every tab still
// well formed (inside the face it is glued under, off every face and tab).
TEST(LayoutNet, FallbackTabsLeaveFewerSeamsUntabbed) {
  int with = 0, without = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Net net = test::bfs_net("paper/bunny-128.off", TreeKind::Random, seed);
    LayoutOptions o;
    const LayoutResult L = layout_net(net, o);
    o.fallback_tabs = false;
    const LayoutResult plain = layout_net(net, o);
    expect_well_formed(L, net);
    EXPECT_LE(L.untabbed_seams, plain.untabbed_seams) << "seed " << seed;
    EXPECT_GE(L.tabs_reduced, plain.tabs_reduced) << "seed " << seed;
    with += L.untabbed_seams;
    without += plain.untabbed_seams;
  }
  EXPECT_LT(with, without);
}

// A cube printed with 2.4 mm edges: a 45-degree tab on its edges is under 1 mm tall, the smallest
// tab worth printing; steeper sides, still inside the face each tab is glued under, give every
// seam a tab. Without fallback tabs (which the steep ones are the last of) seams go untabbed.
TEST(LayoutNet, ShortSeamsTakeSteepTabs) {
  const Net net = test::bfs_net("classic/cube.off");
  LayoutOptions o;
  o.size = LayoutOptions::Size::Scale;
  o.size_value = 1.2;  // the cube's side is 2 model units: 2.4 mm
  const LayoutResult L = layout_net(net, o);
  // Labels do not fit 2.4 mm faces (they are reported as such); the tabs are what is checked.
  expect_one_tab_per_seam_or_reported(L);
  expect_tabs_clear(L);
  expect_tab_angles_within(L, net, 45);
  expect_every_seam_glued(L, net);
  EXPECT_EQ(L.untabbed_seams, 0);
  int steep = 0;
  for (const GlueTab& t : L.tabs) {
    const Vec2 base = t.corners[3] - t.corners[0], side = t.corners[1] - t.corners[0];
    steep += std::acos(dot(base, side) / (norm(base) * norm(side))) > M_PI / 4 + 1e-6;
  }
  EXPECT_GT(steep, 0);
  o.fallback_tabs = false;
  EXPECT_GT(layout_net(net, o).untabbed_seams, 0);
}

// A valid (non-overlapping) net with many small faces: the BFS net of the 320-face sphere.
TEST(LayoutNet, Sphere320BfsNet) {
  const Net net = test::bfs_net("classic/sphere.off");
  const LayoutResult L = layout_net(net);
  expect_well_formed(L, net);
  expect_glue_order_grows(L, net);
  expect_untabbed_justified(L, net);
  EXPECT_GT(L.tabs.size(), L.seams.size() / 2);
}

TEST(LayoutNet, HeightIsHonoured) {
  const Net net = test::bfs_net("classic/octahedron.off");
  LayoutOptions o;
  o.size = LayoutOptions::Size::Height;
  o.size_value = 60;
  const LayoutResult L = layout_net(net, o);
  EXPECT_NEAR(L.scale * model_extent(net.mesh, 1), 60, 1e-9);
  expect_scale_honoured(L, net);
  o.size = LayoutOptions::Size::Scale;
  o.size_value = 0.5;
  EXPECT_DOUBLE_EQ(layout_net(net, o).scale, 0.5);
}

TEST(LayoutNet, SplitsIntoSubtreesThatEachFit) {
  const Net net = test::bfs_net("paper/bunny-128.off");
  LayoutOptions fit;
  const double fit_scale = layout_net(net, fit).scale;
  LayoutOptions o;
  o.size = LayoutOptions::Size::Scale;
  o.size_value = 2.5 * fit_scale;
  const LayoutResult L = layout_net(net, o);
  EXPECT_EQ(L.status, LayoutResult::Status::Split);
  EXPECT_GT(L.pages.size(), 1u);
  EXPECT_EQ(L.pieces_split + L.pieces_in_net, static_cast<int>(L.pieces.size()));
  // Each piece is a subtree of the net: a single root, and every other face keeps its parent.
  for (const PlacedPiece& p : L.pieces) {
    int roots = 0;
    for (int f : p.faces) {
      if (L.parent[f] < 0) {
        ++roots;
      } else {
        EXPECT_EQ(L.parent[f], net.parent[f]);
        EXPECT_EQ(L.face_piece[L.parent[f]], p.index);
      }
    }
    EXPECT_EQ(roots, 1);
  }
  expect_well_formed(L, net);
  // Each tree link cut by the split became a seam between two pieces.
  std::set<int> seam_edges;
  for (const Seam& s : L.seams) {
    seam_edges.insert(s.edge);
    EXPECT_EQ(s.between_pieces, L.face_piece[s.faces[0]] != L.face_piece[s.faces[1]]);
  }
  int cut_links = 0;
  for (int f = 0; f < net.num_faces(); ++f)
    if (net.parent[f] >= 0 && L.parent[f] < 0) {
      ++cut_links;
      EXPECT_TRUE(seam_edges.count(net.parent_edge[f]));
    }
  EXPECT_EQ(cut_links, L.pieces_split);
}

TEST(LayoutNet, RotationImprovesOrKeepsTheScale) {
  for (const char* model : {"classic/cube.off", "classic/octahedron.off", "paper/bunny-128.off"}) {
    const Net net = test::bfs_net(model);
    LayoutOptions only0;
    only0.rotation_step_deg = 180;
    LayoutOptions rotated;
    EXPECT_GE(layout_net(net, rotated).scale, layout_net(net, only0).scale * (1 - 1e-9)) << model;
  }
}

TEST(LayoutNet, RefusesImpossibleSizes) {
  const Net net = test::bfs_net("classic/cube.off");
  LayoutOptions o;
  o.size = LayoutOptions::Size::Height;
  o.size_value = 5000;  // a cube side of 5 m
  EXPECT_THROW(layout_net(net, o), UsageError);
  o.size_value = -1;
  EXPECT_THROW(layout_net(net, o), UsageError);
}

TEST(LayoutToJson, FollowsTheLayoutFormat) {
  const Net net = test::bfs_net("classic/octahedron.off");
  LayoutOptions o;
  o.net_name = "octahedron.net.json";
  const LayoutResult L = layout_net(net, o);
  const auto j = nlohmann::json::parse(layout_to_json(L));
  EXPECT_EQ(j["format"], "foldkit-layout");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["net"], "octahedron.net.json");
  EXPECT_DOUBLE_EQ(j["scale"].get<double>(), L.scale);
  EXPECT_EQ(j["paper"]["name"], "A4");
  ASSERT_EQ(j["pages"].size(), L.pages.size());
  int cut = 0, score = 0;
  for (const auto& page : j["pages"]) {
    for (const auto& p : page["paths"]) {
      const std::string op = p["op"];
      cut += op == "cut";
      score += op == "score";
      if (op == "score") {
        EXPECT_TRUE(p["kind"] == "mountain" || p["kind"] == "valley");
      }
      for (const auto& q : p["points"]) {
        EXPECT_GE(q[0].get<double>(), 0);
        EXPECT_LE(q[0].get<double>(), page["width_mm"].get<double>());
        EXPECT_GE(q[1].get<double>(), 0);
        EXPECT_LE(q[1].get<double>(), page["height_mm"].get<double>());
      }
    }
    EXPECT_EQ(page["labels"].size(), L.pages[page["index"].get<int>()].labels.size());
  }
  EXPECT_EQ(cut, 1);
  EXPECT_EQ(score, net.num_faces() - 1);
  ASSERT_EQ(j["seams"].size(), L.seams.size());
  for (std::size_t i = 0; i < L.seams.size(); ++i) {
    EXPECT_EQ(j["seams"][i]["order"], static_cast<int>(i) + 1);
    EXPECT_EQ(j["seams"][i]["label"], L.seams[i].label);
  }
  EXPECT_EQ(j["seed"], 1);
}

}  // namespace
}  // namespace foldkit

namespace foldkit {
namespace {

// A planned net (extras.plan from `foldkit plan`): creases are numbered in the order of the
// keyframe segment in which each turns most; a plan that is only the straight line (or none)
// numbers nothing.
TEST(LayoutNet, PlannedNetNumbersCreasesInPlanOrder) {
  Net net = test::bfs_net("classic/octahedron.off");
  std::vector<int> hinges;
  for (int f = 0; f < net.num_faces(); ++f)
    if (net.parent[f] >= 0) hinges.push_back(f);
  ASSERT_EQ(hinges.size(), 7u);
  // Keyframes: hinge h turns during segment (h * 3) % 7 + 1 (a shuffled, known order).
  const int n = static_cast<int>(hinges.size());
  std::vector<std::vector<double>> frames(n + 1, std::vector<double>(n, 0.0));
  std::vector<int> segment(n);
  for (int h = 0; h < n; ++h) segment[h] = (h * 3) % n + 1;
  for (int k = 1; k <= n; ++k)
    for (int h = 0; h < n; ++h) frames[k][h] = segment[h] <= k ? net.fold_angle[hinges[h]] : 0.0;
  nlohmann::json plan = {{"status", "planned"}, {"hinge_faces", hinges}, {"keyframes", frames}};
  net.extras_json = nlohmann::json{{"plan", plan}}.dump();
  const LayoutResult L = layout_net(net);
  EXPECT_TRUE(L.planned);
  std::map<int, int> step_of_face;
  for (const LayoutLabel& l : L.pages[0].labels)
    if (l.role == LayoutLabel::Role::FoldStep) step_of_face[l.face] = std::stoi(l.text);
  ASSERT_EQ(step_of_face.size(), hinges.size());
  for (int h = 0; h < n; ++h) EXPECT_EQ(step_of_face[hinges[h]], segment[h]) << "hinge " << h;
  int numbered = 0;
  for (const LayoutPath& p : L.pages[0].paths) numbered += p.op == PathOp::Score && p.fold_step > 0;
  EXPECT_EQ(numbered, n);

  plan["status"] = "straight-line";
  net.extras_json = nlohmann::json{{"plan", plan}}.dump();
  const LayoutResult straight = layout_net(net);
  EXPECT_FALSE(straight.planned);
  for (const LayoutLabel& l : straight.pages[0].labels) EXPECT_NE(l.role, LayoutLabel::Role::FoldStep);
}

}  // namespace
}  // namespace foldkit

namespace foldkit {
namespace {

Net kidney_unfold_net() {
  return read_net_file(std::string(FOLDKIT_TEST_DATA) + "/layout/kidney-unfold-seed1.net.json");
}

// A net from `foldkit unfold` (kidney, seed 1): its untabbed seams are slits, and each gets a
// glue strip; everything else stays well formed.
TEST(LayoutNet, SlitsOfAnUnfoldNetGetGlueStrips) {
  const Net net = kidney_unfold_net();
  LayoutOptions o;
  o.size = LayoutOptions::Size::Scale;
  o.size_value = 0.9266;  // 100 mm, as in docs/benchmarks.md
  const LayoutResult L = layout_net(net, o);
  expect_well_formed(L, net);
  expect_untabbed_justified(L, net);
  EXPECT_GT(L.untabbed_seams, 0);
  EXPECT_EQ(L.glue_strips, L.untabbed_seams);
  const auto j = nlohmann::json::parse(layout_to_json(L));
  EXPECT_EQ(j["glue_strips"], L.glue_strips);
  EXPECT_EQ(j["strips"].size(), L.strips.size());
  int strip_cuts = 0;
  for (const auto& page : j["pages"])
    for (const auto& p : page["paths"]) strip_cuts += p["op"] == "cut" && p.contains("strip");
  EXPECT_EQ(strip_cuts, L.glue_strips);
  o.glue_strips = false;
  const LayoutResult none = layout_net(net, o);
  EXPECT_EQ(none.glue_strips, 0);
  EXPECT_EQ(none.untabbed_seams, L.untabbed_seams);
}

// Packing: pieces of a split net share pages, never overlap (exact, 2 mm apart), and take no
// more pages than one piece per page; --one-piece-per-page keeps a page per piece, in order.
TEST(LayoutNet, PackingSharesPagesAndNeverNeedsMore) {
  // The kidney at 3 mm/mm splits into 8 pieces, of which some share a page; the bunny's BFS
  // net at 2.5 x its one-page scale splits into pieces that each fill most of a page.
  for (const auto& [net, scale, must_share] :
       {std::tuple{kidney_unfold_net(), 3.0, true}, std::tuple{test::bfs_net("paper/bunny-128.off"), 0.0, false}}) {
    LayoutOptions o;
    if (scale > 0) {
      o.size = LayoutOptions::Size::Scale;
      o.size_value = scale;
    } else {
      o.size = LayoutOptions::Size::Scale;
      o.size_value = 2.5 * layout_net(net).scale;
    }
    const LayoutResult packed = layout_net(net, o);
    o.one_piece_per_page = true;
    const LayoutResult single = layout_net(net, o);
    expect_well_formed(packed, net);
    expect_well_formed(single, net);
    ASSERT_GT(packed.pieces.size(), 2u);
    EXPECT_LE(packed.pages.size(), single.pages.size());
    if (must_share) {
      EXPECT_LT(packed.pages.size(), packed.pieces.size());
    }
    EXPECT_GE(static_cast<int>(packed.pages.size()), packed.pages_lower_bound);
    for (const PlacedPiece& p : single.pieces) EXPECT_EQ(p.page, p.index);
    for (const LayoutPage& p : single.pages) EXPECT_LE(p.pieces.size(), 1u);
    bool shared = false;
    for (const LayoutPage& p : packed.pages) shared = shared || p.pieces.size() > 1;
    EXPECT_EQ(shared, packed.pages.size() < packed.pieces.size());
    // The same tabs either way: packing moves whole pieces.
    EXPECT_EQ(packed.tabs.size(), single.tabs.size());
    EXPECT_EQ(packed.untabbed_seams, single.untabbed_seams);
  }
}

}  // namespace
}  // namespace foldkit
