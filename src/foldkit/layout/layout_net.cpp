#include "foldkit/layout/layout_net.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>

#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/layout/best_rotation.hpp"
#include "foldkit/layout/fold_order.hpp"
#include "foldkit/layout/glue_tab.hpp"
#include "foldkit/layout/net_outline.hpp"
#include "foldkit/layout/pack_pages.hpp"
#include "foldkit/layout/seam_label.hpp"
#include "foldkit/layout/print_box.hpp"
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

// For a net with a planned (step-by-step) folding (extras.plan from `foldkit plan`, status
// "planned"): each hinge face's 1-based step, creases numbered by the keyframe segment in which
// they turn the most (ties: plan order). Empty when there is no usable plan.
std::vector<int> planned_fold_steps(const Net& net) {
  const nlohmann::json extras = nlohmann::json::parse(net.extras_json.empty() ? "{}" : net.extras_json, nullptr, false);
  if (!extras.is_object() || !extras.contains("plan")) return {};
  const nlohmann::json& plan = extras["plan"];
  if (!plan.is_object() || plan.value("status", "") != "planned") return {};
  const auto faces_it = plan.find("hinge_faces"), frames_it = plan.find("keyframes");
  if (faces_it == plan.end() || frames_it == plan.end() || !faces_it->is_array() || !frames_it->is_array()) return {};
  std::vector<int> hinge_faces;
  std::vector<std::vector<double>> frames;
  for (const auto& f : *faces_it) {
    if (!f.is_number_integer()) return {};
    hinge_faces.push_back(f.get<int>());
  }
  for (const auto& k : *frames_it) {
    if (!k.is_array() || k.size() != hinge_faces.size()) return {};
    std::vector<double> v;
    for (const auto& a : k) {
      if (!a.is_number()) return {};
      v.push_back(a.get<double>());
    }
    frames.push_back(std::move(v));
  }
  if (frames.size() < 2) return {};
  std::vector<std::pair<int, int>> key;  // (segment of largest turn, plan index)
  for (int h = 0; h < static_cast<int>(hinge_faces.size()); ++h) {
    int best = 0;
    double most = -1;
    for (std::size_t k = 1; k < frames.size(); ++k) {
      const double turn = std::abs(frames[k][h] - frames[k - 1][h]);
      if (turn > most + 1e-12) most = turn, best = static_cast<int>(k);
    }
    key.push_back({best, h});
  }
  std::sort(key.begin(), key.end());
  std::vector<int> step(net.num_faces(), 0);
  for (int i = 0; i < static_cast<int>(key.size()); ++i) {
    const int f = hinge_faces[key[i].second];
    if (f >= 0 && f < net.num_faces()) step[f] = i + 1;
  }
  return step;
}

// Tabs are checked against a copy shrunk by this much (mm at print size): faces that share a
// corner in the net store it separately, and those copies differ by rounding (~1e-12 mm).
constexpr double kContactTolerance_mm = 1e-3;
// The flattest tab sides tried, as a fraction of the allowed side angle.
constexpr double kSteepestTabFraction = 0.35;
// Fallback tabs: the top of a near-triangular tab keeps this fraction of the edge; the side
// angles tried (fractions of the allowed angle, at each end independently); shorter tabs cover
// [i, j] / kSpanSteps of their edge (at least two steps).
constexpr double kTriangleTop = 0.03;
constexpr double kFallbackAngleFractions[] = {1.0, 0.6, 0.35, 0.15};
constexpr int kSpanSteps = 10;
// Repair pass: candidates tried per untabbed seam that only one earlier tab is in the way of.
constexpr int kRepairTries = 40;

struct Box2 {
  double x0, y0, x1, y1;
  bool overlaps(const Box2& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};
template <class Pts>
Box2 box_of(const Pts& pts) {
  Box2 b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
         -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Vec2& p : pts) b.x0 = std::min(b.x0, p.x), b.y0 = std::min(b.y0, p.y), b.x1 = std::max(b.x1, p.x), b.y1 = std::max(b.y1, p.y);
  return b;
}

std::string format_scale(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", s);
  return buf;
}

void check_cancel(const LayoutOptions& o) {
  if (o.cancel && o.cancel->cancelled()) throw UsageError("layout cancelled");
}

}  // namespace

LayoutResult layout_net(const Net& net, const LayoutOptions& o) {
  const TriangleMesh& mesh = net.mesh;
  const int nf = mesh.num_faces();
  if (nf == 0) throw InputError(o.net_name, "the net has no faces");
  if (static_cast<int>(net.parent.size()) != nf || static_cast<int>(net.flat.size()) != nf ||
      static_cast<int>(net.parent_edge.size()) != nf)
    throw InputError(o.net_name, "net arrays do not match the face count");
  if (!(o.margin_mm >= 0)) throw UsageError("--margin must be >= 0");
  if (!(o.tab_width_mm >= 0)) throw UsageError("--tab-width must be >= 0");
  if (!(o.rotation_step_deg > 0 && o.rotation_step_deg <= 180)) throw UsageError("rotation step must be in (0, 180]");
  const MeshTopology topo = build_topology(mesh, o.net_name);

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

  // Where the title band and the net go: inside the margins, and inside the registration
  // marks (clear of them) when there are marks; and the box each piece's faces must fit.
  const PrintBox print = print_box(o);
  res.content = print.content;
  std::optional<RegistrationMarks> marks;
  if (o.registration_marks) {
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
    const double l = m.left_mm, t = m.top_mm, r = l + m.width_mm, b = t + m.height_mm, q = m.square_mm,
                 k = m.bracket_mm;
    m.square = {Vec2{l, t}, Vec2{l + q, t}, Vec2{l + q, t + q}, Vec2{l, t + q}};
    m.brackets = {{{Vec2{r - k, t}, Vec2{r, t}, Vec2{r, t + k}},
                   {Vec2{l, b - k}, Vec2{l, b}, Vec2{l + k, b}},
                   {Vec2{r - k, b}, Vec2{r, b}, Vec2{r, b - k}}}};
    marks = m;
  }
  // Printable box for the net's faces: tabs may stick out of the outline by their width.
  const double box_w = print.width_mm;
  const double box_h = print.height_mm;

  auto points_of = [&](const std::vector<int>& faces) {
    std::vector<Vec2> pts;
    pts.reserve(3 * faces.size());
    for (int f : faces)
      for (const Vec2& p : net.flat[f]) pts.push_back(p);
    return pts;
  };
  auto faces_by_piece = [&](const std::vector<int>& parent) {
    // Pieces in the order of their root faces.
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
  };

  // 1. Scale.
  const std::vector<std::vector<int>> net_pieces = faces_by_piece(net.parent);
  res.pieces_in_net = static_cast<int>(net_pieces.size());
  report(o.progress, "layout", 0.0, "scaling");
  switch (o.size) {
    case LayoutOptions::Size::FitPage: {
      double s = std::numeric_limits<double>::infinity();
      for (const auto& piece : net_pieces)
        s = std::min(s, max_scale_rotation(points_of(piece), box_w, box_h, o.rotation_step_deg).scale);
      res.scale = s * (1 - 1e-9);  // stay inside the box despite rounding
      break;
    }
    case LayoutOptions::Size::Height:
    case LayoutOptions::Size::Width:
    case LayoutOptions::Size::Scale:
      res.scale = print_scale(mesh, o);
      break;
  }
  check_cancel(o);

  // 2. Split pieces that do not fit into subtrees that do.
  report(o.progress, "layout", 0.1, "splitting");
  auto fits = [&](const std::vector<int>& faces) {
    return fit_rotation(points_of(faces), res.scale, box_w, box_h, o.rotation_step_deg).fits;
  };
  int cuts = 0;
  res.parent = split_to_fit(net.parent, fits, &cuts);
  res.pieces_split = cuts;
  res.status = cuts > 0 ? LayoutResult::Status::Split : LayoutResult::Status::Fits;
  check_cancel(o);

  // Creases of the laid-out forest (a tree link whose crease was cut by the split is a seam).
  std::vector<bool> crease(topo.num_edges(), false);
  for (int f = 0; f < nf; ++f)
    if (res.parent[f] >= 0) crease[net.parent_edge[f]] = true;

  // 3. Each piece in its own frame: rotated for the smallest box that fits, scaled, y flipped
  // (the net's frame is y up, the page's y down; the picture is not mirrored), its faces' box
  // starting at (0, 0). Tabs and strips are made in this frame; packing then moves each piece
  // rigidly onto a page.
  const std::vector<std::vector<int>> pieces = faces_by_piece(res.parent);
  const int npieces = static_cast<int>(pieces.size());
  res.face_points.assign(nf, {});
  res.face_page.assign(nf, -1);
  res.face_piece.assign(nf, -1);
  for (int p = 0; p < npieces; ++p) {
    const RotationFit fit = fit_rotation(points_of(pieces[p]), res.scale, box_w, box_h, o.rotation_step_deg);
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

  // 4. Seams and their glue order.
  report(o.progress, "layout", 0.3, "seams");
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
  check_cancel(o);

  // 5. Glue tabs, greedily in glue order, each checked exactly against every face and every
  // tab already on its piece (pieces are packed apart later, with a gap).
  report(o.progress, "layout", 0.4, "glue tabs");
  const int nseams = static_cast<int>(res.seams.size());
  std::vector<std::vector<int>> faces_of_piece(npieces);
  for (int f = 0; f < nf; ++f) faces_of_piece[res.face_piece[f]].push_back(f);
  std::vector<Box2> face_box(nf);
  for (int f = 0; f < nf; ++f) face_box[f] = box_of(res.face_points[f]);
  const double max_angle = o.tab_max_angle_deg * M_PI / 180.0;

  struct Side {
    int face, k, other;
    double angle_a, angle_b, max_h;
    double region_a, region_b;  // angles of the glue region (tab_corner_fraction of the corners)
  };
  auto side_of = [&](int e, int face) {
    Side sd;
    sd.face = face;
    sd.k = topo.local_index(e, face);
    sd.other = topo.other_face(e, face);
    // The tab is glued under the other face: its side angles stay within that face's corner
    // angles at the same two mesh vertices.
    const int va = mesh.faces[face][sd.k], vb = mesh.faces[face][(sd.k + 1) % 3];
    auto angle_at = [&](int v) {
      for (int i = 0; i < 3; ++i)
        if (mesh.faces[sd.other][i] == v) return corner_angle(net.flat[sd.other], i);
      return 0.0;
    };
    sd.region_a = o.tab_corner_fraction * angle_at(va);
    sd.region_b = o.tab_corner_fraction * angle_at(vb);
    sd.angle_a = std::min(max_angle, sd.region_a);
    sd.angle_b = std::min(max_angle, sd.region_b);
    const auto& pts = res.face_points[face];
    const double len = norm(pts[(sd.k + 1) % 3] - pts[sd.k]);
    sd.max_h = sd.angle_a > 0 && sd.angle_b > 0 ? std::min(o.tab_width_mm, max_tab_height(len, sd.angle_a, sd.angle_b)) : 0;
    return sd;
  };

  struct Candidate {
    std::array<Vec2, 4> corners;
    double height;
    int side;      // 0: the side that allows the taller tab, 1: the other
    bool reduced;  // smaller than the full tab
    double area;
  };
  std::vector<std::array<Side, 2>> seam_sides(nseams);
  for (const Seam& s : res.seams) {
    std::array<Side, 2> sides = {side_of(s.edge, s.faces[0]), side_of(s.edge, s.faces[1])};
    if (sides[1].max_h > sides[0].max_h * (1 + 1e-9)) std::swap(sides[0], sides[1]);
    seam_sides[s.index] = sides;
  }
  // Full-length trapezoids, largest first: heights as fractions of the full tab, the last one
  // the smallest tab worth printing; flatter sides (smaller angles) keep clear of the
  // neighbours at the corners; each on the side that allows the taller tab first.
  auto primary_candidates = [&](const Seam& s) {
    std::vector<Candidate> out;
    const auto& sides = seam_sides[s.index];
    for (double frac : {1.0, 0.7, 0.45, 0.25, 0.0})
      for (double angle_frac : {1.0, 0.6, kSteepestTabFraction})
        for (int si = 0; si < 2; ++si) {
          const Side& sd = sides[si];
          const auto& pts = res.face_points[sd.face];
          const Vec2 a = pts[sd.k], b = pts[(sd.k + 1) % 3], inside = pts[(sd.k + 2) % 3];
          const double angle_a = sd.angle_a * angle_frac, angle_b = sd.angle_b * angle_frac;
          if (!(angle_a > 0 && angle_b > 0)) continue;
          // Flatter sides take less height before the tab's top closes up.
          const double wanted = frac > 0 ? sd.max_h * frac : o.min_tab_mm;
          const double h = std::min(wanted, max_tab_height(norm(b - a), angle_a, angle_b));
          if (h < o.min_tab_mm) continue;
          out.push_back({tab_trapezoid(a, b, inside, h, angle_a, angle_b), h, si, frac < 1 || angle_frac < 1, 0});
        }
    return out;
  };
  // Fallback tabs for seams where no full-length trapezoid is free (narrow wedges, notches of
  // the net): full-length tabs with one flat and one steep side, shorter tabs on part of the
  // edge, and near-triangular ones, largest area first. Their top corners stay in the glue
  // region of the face they are glued under.
  auto fallback_candidates = [&](const Seam& s) {
    std::vector<Candidate> out;
    const auto& sides = seam_sides[s.index];
    for (int si = 0; si < 2; ++si) {
      const Side& sd = sides[si];
      if (sd.region_a <= 0 || sd.region_b <= 0) continue;
      const auto& pts = res.face_points[sd.face];
      const Vec2 a = pts[sd.k], b = pts[(sd.k + 1) % 3], inside = pts[(sd.k + 2) % 3];
      const double len = norm(b - a);
      auto consider = [&](const std::array<Vec2, 4>& c, double h) {
        if (!inside_glue_region(a, b, inside, c[1], sd.region_a, sd.region_b) ||
            !inside_glue_region(a, b, inside, c[2], sd.region_a, sd.region_b))
          return;
        const double base = norm(c[3] - c[0]), top = norm(c[2] - c[1]);
        out.push_back({c, h, si, true, 0.5 * h * (base + top)});
      };
      for (double frac : {1.0, 0.7, 0.45, 0.25, 0.0}) {
        const double h_full = frac > 0 ? o.tab_width_mm * frac : o.min_tab_mm;
        // Near-triangular and lopsided: the whole edge, one or both sides flat.
        for (double fa : kFallbackAngleFractions)
          for (double fb : kFallbackAngleFractions) {
            const double aa = sd.angle_a * fa, ab = sd.angle_b * fb;
            if (!(aa > 0 && ab > 0)) continue;
            for (double top : {0.15, kTriangleTop}) {
              const double ht = std::min(h_full, max_tab_height(len, aa, ab, top));
              if (ht >= o.min_tab_mm) consider(tab_trapezoid(a, b, inside, ht, aa, ab), ht);
            }
          }
        // On part of the edge.
        for (int i0 = 0; i0 < kSpanSteps; ++i0)
          for (int i1 = i0 + 2; i1 <= kSpanSteps; ++i1) {
            const double s0 = static_cast<double>(i0) / kSpanSteps, s1 = static_cast<double>(i1) / kSpanSteps;
            if (s0 == 0 && s1 == 1) continue;  // the whole edge: above
            for (double side_angle : {max_angle, 0.6 * max_angle, 0.35 * max_angle}) {
              const double span = (s1 - s0) * len;
              const double h = std::min(h_full, max_tab_height(span, side_angle, side_angle));
              if (h < o.min_tab_mm) continue;
              consider(partial_tab(a, b, inside, s0, s1, h, side_angle), h);
            }
          }
      }
    }
    std::stable_sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) { return x.area > y.area; });
    return out;
  };

  // The tabs chosen so far, by seam, and the seams tabbed on each piece.
  std::vector<std::optional<Candidate>> chosen(nseams);
  std::vector<std::vector<int>> tabbed_on_piece(npieces);
  std::vector<Box2> chosen_box(nseams);
  auto piece_of_side = [&](const Seam& s, int side) { return res.face_piece[seam_sides[s.index][side].face]; };
  // Whether the tab overlaps a face of its piece (then *blocking is not filled) or which tabs it
  // overlaps; stops at the first face, or after `max_tabs` tabs.
  auto collisions = [&](const std::array<Vec2, 4>& tab, int piece, std::vector<int>* blocking, std::size_t max_tabs) {
    const std::vector<Vec2> probe = inset_convex({tab.begin(), tab.end()}, kContactTolerance_mm);
    const Box2 b = box_of(probe);
    for (int f : faces_of_piece[piece]) {
      if (!b.overlaps(face_box[f])) continue;
      const std::vector<Vec2> tri(res.face_points[f].begin(), res.face_points[f].end());
      if (convex_interiors_overlap(probe, tri)) return true;
    }
    for (int t : tabbed_on_piece[piece]) {
      if (!b.overlaps(chosen_box[t])) continue;
      const auto& q = chosen[t]->corners;
      if (convex_interiors_overlap(probe, {q.begin(), q.end()})) {
        if (!blocking) return true;
        blocking->push_back(t);
        if (blocking->size() > max_tabs) return true;
      }
    }
    return false;
  };
  auto is_free = [&](const Seam& s, const Candidate& c) {
    std::vector<int> blocking;
    return !collisions(c.corners, piece_of_side(s, c.side), &blocking, 0) && blocking.empty();
  };
  auto choose = [&](const Seam& s, const Candidate& c) {
    chosen[s.index] = c;
    chosen_box[s.index] = box_of(c.corners);
    tabbed_on_piece[piece_of_side(s, c.side)].push_back(s.index);
  };
  auto unchoose = [&](const Seam& s) {
    auto& v = tabbed_on_piece[piece_of_side(s, chosen[s.index]->side)];
    v.erase(std::find(v.begin(), v.end(), s.index));
    chosen[s.index].reset();
  };
  auto try_tab = [&](const Seam& s) {
    for (const Candidate& c : primary_candidates(s))
      if (is_free(s, c)) return choose(s, c), true;
    if (o.fallback_tabs)
      for (const Candidate& c : fallback_candidates(s))
        if (is_free(s, c)) return choose(s, c), true;
    return false;
  };
  if (o.tab_width_mm > 0) {
    for (const Seam& s : res.seams) try_tab(s);
    // Repair: a seam left without a tab where only one tab of an earlier seam is in the way
    // takes that place when the earlier seam finds another place for its tab.
    if (o.fallback_tabs)
      for (const Seam& s : res.seams) {
        if (chosen[s.index]) continue;
        std::vector<Candidate> cands = primary_candidates(s);
        for (const Candidate& c : fallback_candidates(s)) cands.push_back(c);
        int tried = 0;
        for (const Candidate& c : cands) {
          std::vector<int> blocking;
          if (collisions(c.corners, piece_of_side(s, c.side), &blocking, 1) || blocking.size() != 1) continue;
          if (++tried > kRepairTries) break;
          const Seam& other = res.seams[blocking[0]];
          const Candidate old = *chosen[other.index];
          unchoose(other);
          choose(s, c);
          if (try_tab(other)) break;
          unchoose(s);
          choose(other, old);
        }
      }
  }
  for (Seam& s : res.seams) {
    if (!chosen[s.index]) continue;
    const Candidate& c = *chosen[s.index];
    const Side& sd = seam_sides[s.index][c.side];
    GlueTab t;
    t.seam = s.index;
    t.face = sd.face;
    t.edge = s.edge;
    t.height_mm = c.height;
    t.corners = c.corners;
    s.tab = static_cast<int>(res.tabs.size());
    s.tab_on_face = sd.face;
    res.tabs.push_back(t);
    res.tabs_moved += c.side == 1;
    res.tabs_reduced += c.reduced;
  }
  check_cancel(o);

  // 5b. A glue strip for every seam still without a tab: a separate piece, each half a tab
  // under one of the seam's faces, its fold line on the seam.
  std::vector<std::vector<Vec2>> strip_apex;  // per strip: the apex of each half (labels)
  for (Seam& s : res.seams) {
    if (s.tab >= 0 || !o.glue_strips || o.tab_width_mm <= 0) continue;
    const MeshEdge& me = topo.edges[s.edge];
    auto half_angle = [&](int face, int v) {
      for (int i = 0; i < 3; ++i)
        if (mesh.faces[face][i] == v) return std::min(max_angle, o.tab_corner_fraction * corner_angle(net.flat[face], i));
      return 0.0;
    };
    const double a0 = half_angle(s.faces[0], me.v0), b0 = half_angle(s.faces[0], me.v1);
    const double a1 = half_angle(s.faces[1], me.v0), b1 = half_angle(s.faces[1], me.v1);
    if (!(a0 > 0 && b0 > 0 && a1 > 0 && b1 > 0)) continue;
    const double len = res.scale * norm(mesh.vertices[me.v1] - mesh.vertices[me.v0]);
    const StripShape shape = glue_strip_shape(len, a0, b0, a1, b1, o.tab_width_mm);
    // A strip whose halves are lower than the smallest tab worth printing would not hold
    // either (and a net printed that small has thousands of such seams to pack).
    if (std::min(shape.height0, shape.height1) < o.min_tab_mm) continue;
    GlueStrip strip;
    strip.seam = s.index;
    strip.edge = s.edge;
    strip.faces = s.faces;
    strip.height_mm = {shape.height0, shape.height1};
    // Page frame (y down): the half glued under the first face ends up below the fold.
    for (const Vec2& q : shape.outline) strip.outline.push_back({q.x, -q.y});
    strip.fold = {Vec2{0, 0}, Vec2{len, 0}};
    // Mountain or valley as the seam itself: the strip's printed side faces out, under the faces.
    const Vec3 p0 = mesh.vertices[me.v0], p1 = mesh.vertices[me.v1];
    int c1 = -1;
    for (int v : mesh.faces[s.faces[1]])
      if (v != me.v0 && v != me.v1) c1 = v;
    Vec3 n0{0, 0, 0};
    {
      const auto& f0 = mesh.faces[s.faces[0]];
      n0 = cross(mesh.vertices[f0[1]] - mesh.vertices[f0[0]], mesh.vertices[f0[2]] - mesh.vertices[f0[0]]);
    }
    strip.kind = c1 >= 0 && dot(n0, mesh.vertices[c1] - p0) > 0 ? CreaseKind::Valley : CreaseKind::Mountain;
    (void)p1;
    auto apex = [&](double ha, double hb, double sign) {
      const double h = len / (1 / std::tan(ha) + 1 / std::tan(hb));
      return Vec2{h / std::tan(ha), sign * h};
    };
    strip_apex.push_back({apex(a0, b0, 1), apex(a1, b1, -1)});
    s.strip = static_cast<int>(res.strips.size());
    res.strips.push_back(std::move(strip));
  }
  res.glue_strips = static_cast<int>(res.strips.size());
  check_cancel(o);

  // 6. Packing: pieces (faces and tabs) and strips onto the fewest pages, apart by the blade gap.
  report(o.progress, "layout", 0.55, "packing");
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
  for (const GlueTab& t : res.tabs) items[res.face_piece[t.face]].polygons.push_back({t.corners.begin(), t.corners.end()});
  for (int p = 0; p < npieces; ++p) items[p].own_page = o.one_piece_per_page;
  for (std::size_t k = 0; k < res.strips.size(); ++k) items[npieces + k].polygons.push_back(res.strips[k].outline);
  const PackResult packed = pack_items(items, po);
  const int npages = packed.pages;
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
  check_cancel(o);

  // 7. Pages: outlines with tabs, creases by kind (numbered by step for a planned net), labels.
  const std::vector<int> fold_steps = planned_fold_steps(net);
  res.planned = !fold_steps.empty();
  report(o.progress, "layout", 0.7, "pages");
  std::vector<int> seam_of_edge(topo.num_edges(), -1);
  for (const Seam& s : res.seams) seam_of_edge[s.edge] = s.index;
  constexpr double kOrderRatio = 0.7;  // the order number (and page note) is set smaller than the label
  // A glue strip: its outline (cut), its fold line (scored as the seam folds) and the seam's
  // label with its order number on each half, upright with the foot towards the fold.
  auto draw_strip = [&](LayoutPage& page, int k) {
    const GlueStrip& st = res.strips[k];
    const Seam& s = res.seams[st.seam];
    LayoutPath cut;
    cut.op = PathOp::Cut;
    cut.closed = true;
    cut.strip = k;
    cut.points = st.outline;
    page.paths.push_back(std::move(cut));
    LayoutPath score;
    score.op = PathOp::Score;
    score.kind = st.kind;
    score.strip = k;
    score.edge = st.edge;
    score.points = {st.fold[0], st.fold[1]};
    page.paths.push_back(std::move(score));
    const std::string order_text = letters ? std::to_string(s.order) : std::string();
    const double gap_em = order_text.empty() ? 0.0 : 0.25;
    const double width_em = text_width_em(s.label) + gap_em + kOrderRatio * text_width_em(order_text);
    for (int half = 0; half < 2; ++half) {
      // The label stays below the top of the half: cap line and gap within 90 % of its height.
      const double max_size = std::clamp((0.9 * st.height_mm[half] - 0.3) / (0.2 + kCapHeightEm), 0.5, o.max_label_mm);
      const LabelPlacement pl = place_label_along_edge(st.fold[0], st.fold[1], strip_apex[k][half], width_em,
                                                       std::min(o.min_label_mm, max_size), max_size);
      const double left_edge = -0.5 * width_em * pl.size_mm;
      LayoutLabel lab;
      lab.role = LayoutLabel::Role::Strip;
      lab.text = s.label;
      lab.size_mm = pl.size_mm;
      lab.angle_deg = pl.angle_deg;
      lab.pos = pl.center + (left_edge + 0.5 * text_width_em(s.label) * pl.size_mm) * pl.along;
      lab.underline = reads_differently_rotated(s.label);
      lab.seam = s.index;
      lab.face = -1;
      lab.strip = k;
      lab.fits = pl.fits;
      page.labels.push_back(lab);
      if (!order_text.empty()) {
        LayoutLabel num = lab;
        num.role = LayoutLabel::Role::StripOrder;
        num.text = order_text;
        num.size_mm = kOrderRatio * pl.size_mm;
        const double start = left_edge + (text_width_em(s.label) + gap_em) * pl.size_mm;
        num.pos = pl.center + (start + 0.5 * text_width_em(order_text) * num.size_mm) * pl.along;
        num.underline = reads_differently_rotated(order_text);
        page.labels.push_back(num);
      }
    }
  };
  auto draw_piece = [&](LayoutPage& page, int p, int pg) {
    const PlacedPiece& piece = res.pieces[p];

    LayoutPath cut;
    cut.op = PathOp::Cut;
    cut.closed = true;
    cut.piece = p;
    for (const BoundarySide& side : piece_boundary(topo, crease, piece.root)) {
      const auto& pts = res.face_points[side.face];
      cut.points.push_back(pts[side.k]);
      const Seam& s = res.seams[seam_of_edge[topo.face_edges[side.face][side.k]]];
      if (s.tab >= 0 && res.tabs[s.tab].face == side.face) {
        // A tab on part of the edge starts and ends inside it: those base corners are outline
        // corners too (collinear with the edge).
        const auto& c = res.tabs[s.tab].corners;
        const double eps = 1e-9;
        if (norm(c[0] - pts[side.k]) > eps) cut.points.push_back(c[0]);
        cut.points.push_back(c[1]);
        cut.points.push_back(c[2]);
        if (norm(c[3] - pts[(side.k + 1) % 3]) > eps) cut.points.push_back(c[3]);
      }
    }
    page.paths.push_back(std::move(cut));

    for (int f : piece.faces) {
      if (res.parent[f] < 0) continue;
      const double angle = net.fold_angle[f];
      const bool flat = std::abs(angle) < o.flat_crease_deg * M_PI / 180.0;
      if (flat && o.hide_flat_creases) continue;
      const int e = net.parent_edge[f];
      const int k = topo.local_index(e, f);
      LayoutPath score;
      score.op = PathOp::Score;
      score.kind = angle >= 0 ? CreaseKind::Mountain : CreaseKind::Valley;
      score.flat = flat;
      score.piece = p;
      score.edge = e;
      score.points = {res.face_points[f][k], res.face_points[f][(k + 1) % 3]};
      if (!fold_steps.empty() && fold_steps[f] > 0) {
        score.fold_step = fold_steps[f];
        // The step number sits on the child face's side of the crease, near its middle.
        const auto& pts = res.face_points[f];
        const Vec2 mid = 0.5 * (pts[k] + pts[(k + 1) % 3]);
        const Vec2 centroid = (1.0 / 3.0) * (pts[0] + pts[1] + pts[2]);
        const Vec2 to_c = centroid - mid;
        LayoutLabel step;
        step.role = LayoutLabel::Role::FoldStep;
        step.text = std::to_string(fold_steps[f]);
        step.size_mm = std::clamp(0.25 * norm(to_c), o.min_label_mm, 2.5);
        step.pos = mid + std::min(0.35, 1.2 * step.size_mm / std::max(norm(to_c), 1e-9)) * to_c;
        step.face = f;
        page.labels.push_back(step);
      }
      page.paths.push_back(std::move(score));
    }

    for (int f : piece.faces)
      for (int k = 0; k < 3; ++k) {
        const int e = topo.face_edges[f][k];
        if (crease[e]) continue;
        const Seam& s = res.seams[seam_of_edge[e]];
        const auto& pts = res.face_points[f];
        const std::string order_text = letters ? std::to_string(s.order) : std::string();
        // Where the other side is, when not on this page: "p.2"; for a seam closed with a glue
        // strip printed on another page: "strip p.2".
        const int other_page = res.face_page[topo.other_face(e, f)];
        std::string ref_text;
        if (s.strip >= 0 && res.strips[s.strip].page != pg)
          ref_text = "strip p." + std::to_string(res.strips[s.strip].page + 1);
        else if (other_page != pg)
          ref_text = "p." + std::to_string(other_page + 1);
        const double gap_em = order_text.empty() ? 0.0 : 0.25;
        const double ref_gap_em = ref_text.empty() ? 0.0 : 0.25;
        const double width_em = text_width_em(s.label) + gap_em + kOrderRatio * text_width_em(order_text) +
                                ref_gap_em + kOrderRatio * text_width_em(ref_text);
        // Each label keeps to the third of the face between its edge and the centroid, so the
        // labels of a face with two or three cut edges never run into each other.
        const Vec2 centroid = (1.0 / 3.0) * (pts[0] + pts[1] + pts[2]);
        const LabelPlacement pl = place_label_along_edge(pts[k], pts[(k + 1) % 3], centroid, width_em,
                                                         o.min_label_mm, o.max_label_mm);
        if (!pl.fits) ++res.labels_not_fitting;
        // Split the box: label on the left, order number on the right (in reading direction).
        const double left_edge = -0.5 * width_em * pl.size_mm;
        LayoutLabel lab;
        lab.role = LayoutLabel::Role::Seam;
        lab.text = s.label;
        lab.size_mm = pl.size_mm;
        lab.angle_deg = pl.angle_deg;
        lab.pos = pl.center + (left_edge + 0.5 * text_width_em(s.label) * pl.size_mm) * pl.along;
        lab.underline = reads_differently_rotated(s.label);
        lab.seam = s.index;
        lab.face = f;
        lab.fits = pl.fits;
        page.labels.push_back(lab);
        if (!order_text.empty()) {
          LayoutLabel num = lab;
          num.role = LayoutLabel::Role::Order;
          num.text = order_text;
          num.size_mm = kOrderRatio * pl.size_mm;
          const double start = left_edge + (text_width_em(s.label) + gap_em) * pl.size_mm;
          num.pos = pl.center + (start + 0.5 * text_width_em(order_text) * num.size_mm) * pl.along;
          // Same cap line as the label would be nicer; the box centre keeps it simple and inside.
          num.underline = reads_differently_rotated(order_text);
          page.labels.push_back(num);
        }
        if (!ref_text.empty()) {
          LayoutLabel ref = lab;
          ref.role = LayoutLabel::Role::PageRef;
          ref.text = ref_text;
          ref.underline = false;
          ref.size_mm = kOrderRatio * pl.size_mm;
          const double start = left_edge + (text_width_em(s.label) + gap_em) * pl.size_mm +
                               kOrderRatio * text_width_em(order_text) * pl.size_mm + ref_gap_em * pl.size_mm;
          ref.pos = pl.center + (start + 0.5 * text_width_em(ref_text) * ref.size_mm) * pl.along;
          page.labels.push_back(ref);
        }
      }

  };

  for (int pg = 0; pg < npages; ++pg) {
    LayoutPage page;
    page.index = pg;
    page.width_mm = o.paper.width_mm;
    page.height_mm = o.paper.height_mm;
    page.marks = marks;
    for (const PlacedPiece& piece : res.pieces)
      if (piece.page == pg) page.pieces.push_back(piece.index);
    for (int k = 0; k < static_cast<int>(res.strips.size()); ++k)
      if (res.strips[k].page == pg) page.strips.push_back(k);
    for (int p : page.pieces) draw_piece(page, p, pg);
    for (int k : page.strips) draw_strip(page, k);

    // Title: the pieces on this page (and the strips), so that a piece can be found.
    std::string title = (res.model.empty() ? std::string("model") : res.model);
    if (page.pieces.size() == 1)
      title += " - piece " + std::to_string(page.pieces[0] + 1) + "/" + std::to_string(npieces);
    else if (!page.pieces.empty()) {
      title += " - pieces ";
      for (std::size_t i = 0; i < page.pieces.size(); ++i)
        title += (i ? ", " : "") + std::to_string(page.pieces[i] + 1);
      title += " of " + std::to_string(npieces);
    }
    if (!page.strips.empty())
      title += " - " + std::to_string(page.strips.size()) + (page.strips.size() == 1 ? " glue strip" : " glue strips");
    title += " - scale " + format_scale(res.scale) + " mm/mm - page " + std::to_string(pg + 1) + "/" +
             std::to_string(npages);
    title += " - seed " + (res.seed ? std::to_string(*res.seed) : std::string("none"));
    page.title = title;
    res.pages.push_back(std::move(page));
  }
  if (res.status == LayoutResult::Status::Split)
    res.warnings.push_back("the net does not fit one page at this size: split into " +
                           std::to_string(npieces) + " pieces");
  if (res.labels_not_fitting > 0)
    res.warnings.push_back(std::to_string(res.labels_not_fitting) +
                           " labels do not fit their face at the minimum size");
  report(o.progress, "layout", 1.0, std::to_string(npages) + " pages");
  return res;
}

}  // namespace foldkit
