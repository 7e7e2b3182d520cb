#include "foldkit/layout/layout_net.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>

#include "foldkit/error.hpp"
#include "foldkit/layout/assemble_pages.hpp"
#include "foldkit/layout/best_rotation.hpp"
#include "foldkit/layout/fold_order.hpp"
#include "foldkit/layout/make_glue_strips.hpp"
#include "foldkit/layout/pack_pages.hpp"
#include "foldkit/layout/place_glue_tabs.hpp"
#include "foldkit/layout/planned_fold_steps.hpp"
#include "foldkit/layout/print_box.hpp"
#include "foldkit/layout/seam_label.hpp"
#include "foldkit/layout/split_to_fit.hpp"
#include "foldkit/mesh/mesh_topology.hpp"

namespace foldkit {

const char* to_string(LayoutResult::Status s) {
  switch (s) {
    case LayoutResult::Status::Fits: return "fits";
    case LayoutResult::Status::Split: return "split";
  }
  return "?";
}

double model_extent(const TriangleMesh& mesh, int axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& v : mesh.vertices) {
    const double c = axis == 0 ? v.x : axis == 1 ? v.y : v.z;
    lo = std::min(lo, c), hi = std::max(hi, c);
  }
  return mesh.vertices.empty() ? 0.0 : hi - lo;
}

namespace {

// Ctrl-C (options.stop.cancel) ends the layout with Cancelled: there is no partial layout worth returning.
void check_cancel(const LayoutOptions& o) {
  if (o.stop.cancelled()) throw Cancelled("layout");
}

void check_input(const Net& net, const LayoutOptions& o) {
  const int nf = net.mesh.num_faces();
  if (nf == 0) throw InputError(o.net_name, "the net has no faces");
  if (static_cast<int>(net.parent.size()) != nf || static_cast<int>(net.flat.size()) != nf ||
      static_cast<int>(net.parent_edge.size()) != nf)
    throw InputError(o.net_name, "net arrays do not match the face count");
  if (!(o.margin_mm >= 0)) throw UsageError("margin must be >= 0");
  if (!(o.tab_width_mm >= 0)) throw UsageError("tab width must be >= 0");
  if (!(o.rotation_step_deg > 0 && o.rotation_step_deg <= 180)) throw UsageError("rotation step must be in (0, 180]");
}

// What the layout copies from the net before any step: names, seed, paper, colours, textures.
LayoutResult start_result(const Net& net, const LayoutOptions& o) {
  const TriangleMesh& mesh = net.mesh;
  LayoutResult res;
  res.model = mesh.name;
  res.net = o.net_name;
  res.seed = net.seed;
  res.paper = o.paper;
  res.margin_mm = o.margin_mm;
  res.face_colors = mesh.face_colors;
  if (mesh.has_texture()) {
    res.textures = mesh.textures;
    res.face_texture = mesh.face_texture;
    res.face_uvs = mesh.face_uvs;
  }
  res.warnings = mesh.warnings;  // e.g. a texture in the net file that did not decode
  return res;
}

// The registration marks round the print box's mark rectangle (with registration_marks).
std::optional<RegistrationMarks> registration_marks(const PrintBox& print, const LayoutOptions& o) {
  if (!o.registration_marks) return std::nullopt;
  RegistrationMarks m;
  m.left_mm = print.marks.x0;
  m.top_mm = print.marks.y0;
  m.width_mm = print.marks.x1 - print.marks.x0;
  m.height_mm = print.marks.y1 - print.marks.y0;
  m.square_mm = o.marks_square_mm;
  m.bracket_mm = o.marks_bracket_mm;
  m.line_mm = o.marks_line_mm;
  if (!(m.width_mm > 2 * m.bracket_mm && m.height_mm > 2 * m.bracket_mm && m.square_mm > 0 && m.line_mm > 0 &&
        m.left_mm >= 0 && m.top_mm >= 0))
    throw UsageError("the registration marks do not fit the paper");
  const double l = m.left_mm, t = m.top_mm, r = l + m.width_mm, b = t + m.height_mm, q = m.square_mm, k = m.bracket_mm;
  m.square = {Vec2{l, t}, Vec2{l + q, t}, Vec2{l + q, t + q}, Vec2{l, t + q}};
  m.brackets = {{{Vec2{r - k, t}, Vec2{r, t}, Vec2{r, t + k}},
                 {Vec2{l, b - k}, Vec2{l, b}, Vec2{l + k, b}},
                 {Vec2{r - k, b}, Vec2{r, b}, Vec2{r, b - k}}}};
  return m;
}

std::vector<Vec2> points_of(const Net& net, const std::vector<int>& faces) {
  std::vector<Vec2> pts;
  pts.reserve(3 * faces.size());
  for (int f : faces)
    for (const Vec2& p : net.flat[f]) pts.push_back(p);
  return pts;
}

// The faces of each tree of the forest `parent`, pieces in the order of their root faces.
std::vector<std::vector<int>> faces_by_piece(const std::vector<int>& parent) {
  const int nf = static_cast<int>(parent.size());
  std::vector<int> root(nf, -1);
  for (int f = 0; f < nf; ++f) {
    int g = f, steps = 0;
    while (parent[g] >= 0 && steps++ <= nf) g = parent[g];
    root[f] = g;
  }
  std::vector<int> index(nf, -1);
  std::vector<std::vector<int>> pieces;
  for (int f = 0; f < nf; ++f)
    if (parent[f] < 0) index[f] = static_cast<int>(pieces.size()), pieces.emplace_back();
  for (int f = 0; f < nf; ++f) pieces[index[root[f]]].push_back(f);
  return pieces;
}

// 1. Printed mm per model mm: FitPage, the largest at which every piece of the net fits the box.
double layout_scale(const Net& net, const std::vector<std::vector<int>>& net_pieces, const PrintBox& print,
                    const LayoutOptions& o) {
  switch (o.size) {
    case LayoutOptions::Size::FitPage: {
      double s = std::numeric_limits<double>::infinity();
      for (const auto& piece : net_pieces)
        s = std::min(
            s, max_scale_rotation(points_of(net, piece), print.width_mm, print.height_mm, o.rotation_step_deg).scale);
      return s * (1 - 1e-9);  // stay inside the box despite rounding
    }
    case LayoutOptions::Size::Height:
    case LayoutOptions::Size::Width:
    case LayoutOptions::Size::Scale: break;
  }
  return print_scale(net.mesh, o);
}

// 2. Pieces that do not fit the box at this scale are split into subtrees that do.
void split_pieces(const Net& net, const PrintBox& print, const LayoutOptions& o, LayoutResult& res) {
  auto fits = [&](const std::vector<int>& faces) {
    return fit_rotation(points_of(net, faces), res.scale, print.width_mm, print.height_mm, o.rotation_step_deg).fits;
  };
  int cuts = 0;
  res.parent = split_to_fit(net.parent, fits, &cuts);
  res.pieces_split = cuts;
  res.status = cuts > 0 ? LayoutResult::Status::Split : LayoutResult::Status::Fits;
}

// Creases of the laid-out forest, by mesh edge (a tree link whose crease was cut by the split
// is a seam).
std::vector<bool> forest_creases(const Net& net, const MeshTopology& topo, const std::vector<int>& parent) {
  std::vector<bool> crease(topo.num_edges(), false);
  for (int f = 0; f < static_cast<int>(parent.size()); ++f)
    if (parent[f] >= 0) crease[net.parent_edge[f]] = true;
  return crease;
}

// 3. Each piece in its own frame: rotated for the smallest box that fits, scaled, y flipped
// (the net's frame is y up, the page's y down; the picture is not mirrored), its faces' box
// starting at (0, 0). Tabs and strips are made in this frame; packing then moves each piece
// rigidly onto a page.
void place_pieces(const Net& net, const PrintBox& print, const LayoutOptions& o, LayoutResult& res) {
  const int nf = net.mesh.num_faces();
  const std::vector<std::vector<int>> pieces = faces_by_piece(res.parent);
  res.face_points.assign(nf, {});
  res.face_page.assign(nf, -1);
  res.face_piece.assign(nf, -1);
  for (int p = 0; p < static_cast<int>(pieces.size()); ++p) {
    const RotationFit fit =
        fit_rotation(points_of(net, pieces[p]), res.scale, print.width_mm, print.height_mm, o.rotation_step_deg);
    const double a = fit.angle_deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
    double minx = std::numeric_limits<double>::infinity(), maxy = -minx;
    auto rot = [&](Vec2 q) { return Vec2{res.scale * (c * q.x - s * q.y), res.scale * (s * q.x + c * q.y)}; };
    for (int f : pieces[p])
      for (const Vec2& q : net.flat[f]) {
        const Vec2 r = rot(q);
        minx = std::min(minx, r.x), maxy = std::max(maxy, r.y);
      }
    for (int f : pieces[p]) {
      for (int i = 0; i < 3; ++i) {
        const Vec2 r = rot(net.flat[f][i]);
        res.face_points[f][i] = {r.x - minx, maxy - r.y};
      }
      res.face_piece[f] = p;
    }
    PlacedPiece placed;
    placed.index = p;
    placed.root = pieces[p].front();
    for (int f : pieces[p])
      if (res.parent[f] < 0) placed.root = f;
    placed.faces = pieces[p];
    placed.rotation_deg = fit.angle_deg;
    res.pieces.push_back(std::move(placed));
  }
}

// 4. The seams (every edge that is no crease), labelled and sorted in their glue order.
void order_seams(const MeshTopology& topo, const std::vector<bool>& crease, const LayoutOptions& o, LayoutResult& res) {
  const std::vector<int> depth = tree_depth(res.parent);
  std::vector<int> seam_edges;
  std::vector<SeamForOrder> for_order;
  for (int e = 0; e < topo.num_edges(); ++e)
    if (!crease[e]) {
      seam_edges.push_back(e);
      for_order.push_back({{topo.edges[e].f0, topo.edges[e].f1}, {topo.edges[e].v0, topo.edges[e].v1}});
    }
  const std::vector<int> order = glue_order(for_order, depth);
  const bool letters = o.labels == LabelStyle::Letters;
  for (int i = 0; i < static_cast<int>(order.size()); ++i) {
    const int e = seam_edges[order[i]];
    Seam s;
    s.index = i;
    s.label = seam_label_text(i, letters);
    s.edge = e;
    s.faces = {topo.edges[e].f0, topo.edges[e].f1};
    s.pages = {res.face_page[s.faces[0]], res.face_page[s.faces[1]]};
    s.order = i + 1;
    s.between_pieces = res.face_piece[s.faces[0]] != res.face_piece[s.faces[1]];
    res.seams.push_back(s);
  }
}

// 6. Packing: pieces (faces and tabs) and strips onto the fewest pages, apart by the blade gap;
// everything, the strips' label apexes too, moves from its own frame onto its page. Returns the
// number of pages.
int pack_onto_pages(const LayoutOptions& o, std::vector<std::vector<Vec2>>& strip_apex, LayoutResult& res) {
  const int nf = static_cast<int>(res.face_points.size());
  const int npieces = static_cast<int>(res.pieces.size());
  const Vec2 region_origin{res.content.x0, res.content.y0 + o.title_band_mm};
  PackOptions po;
  po.width = res.content.x1 - res.content.x0;
  po.height = res.content.y1 - res.content.y0 - o.title_band_mm;
  po.gap_mm = o.pack_gap_mm;
  po.rotation_step_deg = o.pack_rotation_step_deg;
  po.grid_mm = o.pack_grid_mm;
  std::vector<PackItem> items(npieces + res.strips.size());
  for (int f = 0; f < nf; ++f)
    items[res.face_piece[f]].polygons.push_back({res.face_points[f].begin(), res.face_points[f].end()});
  for (const GlueTab& t : res.tabs)
    items[res.face_piece[t.face]].polygons.push_back({t.corners.begin(), t.corners.end()});
  for (int p = 0; p < npieces; ++p) items[p].own_page = o.one_piece_per_page;
  for (std::size_t k = 0; k < res.strips.size(); ++k) items[npieces + k].polygons.push_back(res.strips[k].outline);
  const PackResult packed = pack_items(items, po);
  res.pages_lower_bound = packed.lower_bound;
  res.page_fill = packed.fill;
  auto to_page = [&](int item, Vec2 q) {
    const PackPlacement& pl = packed.placements[item];
    return rotate_deg(q, pl.rotation_deg) + pl.offset + region_origin;
  };
  for (int f = 0; f < nf; ++f) {
    const int p = res.face_piece[f];
    for (Vec2& q : res.face_points[f]) q = to_page(p, q);
    res.face_page[f] = packed.placements[p].page;
  }
  for (GlueTab& t : res.tabs) {
    const int p = res.face_piece[t.face];
    for (Vec2& q : t.corners) q = to_page(p, q);
    t.page = packed.placements[p].page;
  }
  for (PlacedPiece& piece : res.pieces) {
    const PackPlacement& pl = packed.placements[piece.index];
    piece.page = pl.page;
    // Turning clockwise on the y-down page is turning clockwise in the net's y-up frame too
    // (the flip is applied first): the net's counter-clockwise angle drops by as much.
    piece.rotation_deg = std::fmod(piece.rotation_deg - pl.rotation_deg + 720.0, 360.0);
  }
  for (std::size_t k = 0; k < res.strips.size(); ++k) {
    GlueStrip& st = res.strips[k];
    const int item = npieces + static_cast<int>(k);
    for (Vec2& q : st.outline) q = to_page(item, q);
    for (Vec2& q : st.fold) q = to_page(item, q);
    for (Vec2& q : strip_apex[k]) q = to_page(item, q);
    st.page = packed.placements[item].page;
  }
  return packed.pages;
}

// Each seam's pages, now that the pieces are on pages; a warning for every seam without a tab,
// saying why and where its glue strip is.
void record_seam_pages(const std::vector<std::array<SeamSide, 2>>& seam_sides, LayoutResult& res) {
  for (Seam& s : res.seams) {
    s.pages = {res.face_page[s.faces[0]], res.face_page[s.faces[1]]};
    if (s.tab >= 0) continue;
    ++res.untabbed_seams;
    // Most often the two sides of the seam meet at a corner of the net and close a narrow
    // slit, whose other side is the very face the tab would be glued under.
    std::string why = "none fits without overlapping";
    const auto& sides = seam_sides[s.index];
    if (res.face_piece[s.faces[0]] == res.face_piece[s.faces[1]]) {
      const auto& p0 = res.face_points[sides[0].face];
      const auto& p1 = res.face_points[sides[1].face];
      const Vec2 a0 = p0[sides[0].k], b0 = p0[(sides[0].k + 1) % 3];
      const Vec2 a1 = p1[sides[1].k], b1 = p1[(sides[1].k + 1) % 3];
      // The sides run opposite ways along the mesh edge: a0 and b1 are one mesh vertex.
      for (const auto& [apex, twin, u, v] : {std::tuple{a0, b1, b0, a1}, std::tuple{b0, a1, a0, b1}})
        if (norm(apex - twin) < 1e-6) {
          const double angle = std::atan2(std::abs(cross(u - apex, v - apex)), dot(u - apex, v - apex));
          char buf[96];
          std::snprintf(buf, sizeof buf, "its sides close a %.1f degree slit of the net", angle * 180 / M_PI);
          why = buf;
        }
    }
    res.warnings.push_back("seam " + s.label + " (edge " + std::to_string(s.edge) + ") has no glue tab: " + why +
                           (s.strip >= 0 ? " (a glue strip " + s.label + " is printed on page " +
                                               std::to_string(res.strips[s.strip].page + 1) + ")"
                                         : std::string(" (close it with tape)")));
  }
}

}  // namespace

LayoutResult layout_net(const Net& net, const LayoutOptions& o) {
  check_input(net, o);
  const MeshTopology topo = build_topology(net.mesh, o.net_name);
  LayoutResult res = start_result(net, o);

  // Where the title band and the net go: inside the margins, and inside the registration
  // marks (clear of them) when there are marks; and the box each piece's faces must fit.
  const PrintBox print = print_box(o);
  res.content = print.content;
  const std::optional<RegistrationMarks> marks = registration_marks(print, o);

  const std::vector<std::vector<int>> net_pieces = faces_by_piece(net.parent);
  res.pieces_in_net = static_cast<int>(net_pieces.size());
  report(o.progress, "layout", 0.0, "scaling");
  res.scale = layout_scale(net, net_pieces, print, o);
  check_cancel(o);

  report(o.progress, "layout", 0.1, "splitting");
  split_pieces(net, print, o, res);
  check_cancel(o);
  const std::vector<bool> crease = forest_creases(net, topo, res.parent);
  place_pieces(net, print, o, res);

  report(o.progress, "layout", 0.3, "seams");
  order_seams(topo, crease, o, res);
  check_cancel(o);

  report(o.progress, "layout", 0.4, "glue tabs");
  const std::vector<std::array<SeamSide, 2>> sides = seam_sides(net, topo, o, res);
  place_glue_tabs(sides, o, res);
  check_cancel(o);
  std::vector<std::vector<Vec2>> strip_apex = make_glue_strips(net, topo, o, res);
  check_cancel(o);

  report(o.progress, "layout", 0.55, "packing");
  const int npages = pack_onto_pages(o, strip_apex, res);
  record_seam_pages(sides, res);
  check_cancel(o);

  const std::vector<int> fold_steps = planned_fold_steps(net);
  res.planned = !fold_steps.empty();
  report(o.progress, "layout", 0.7, "pages");
  assemble_pages({net, topo, crease, strip_apex, fold_steps, marks}, npages, o, res);

  if (res.status == LayoutResult::Status::Split)
    res.warnings.push_back("the net does not fit one page at this size: split into " +
                           std::to_string(res.pieces.size()) + " pieces");
  if (res.labels_not_fitting > 0)
    res.warnings.push_back(std::to_string(res.labels_not_fitting) +
                           " labels do not fit their face at the minimum size");
  report(o.progress, "layout", 1.0, std::to_string(npages) + " pages");
  return res;
}

}  // namespace foldkit
