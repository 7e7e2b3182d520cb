#include "foldkit/layout/place_glue_tabs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "foldkit/layout/glue_tab.hpp"

namespace foldkit {

namespace {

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
  for (const Vec2& p : pts)
    b.x0 = std::min(b.x0, p.x), b.y0 = std::min(b.y0, p.y), b.x1 = std::max(b.x1, p.x), b.y1 = std::max(b.y1, p.y);
  return b;
}

double max_tab_angle(const LayoutOptions& o) { return o.tab_max_angle_deg * M_PI / 180.0; }

SeamSide side_of(const Net& net, const MeshTopology& topo, const LayoutOptions& o, const LayoutResult& res, int e,
                 int face) {
  const TriangleMesh& mesh = net.mesh;
  const double max_angle = max_tab_angle(o);
  SeamSide sd;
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
  sd.max_h =
      sd.angle_a > 0 && sd.angle_b > 0 ? std::min(o.tab_width_mm, max_tab_height(len, sd.angle_a, sd.angle_b)) : 0;
  return sd;
}

struct Candidate {
  std::array<Vec2, 4> corners;
  double height;
  int side;      // 0: the side that allows the taller tab, 1: the other
  bool reduced;  // smaller than the full tab
  double area;
};

// A smaller-than-full tab on side `side`, its area from its base, top and height.
Candidate reduced_candidate(const std::array<Vec2, 4>& c, double h, int side) {
  return {c, h, side, true, 0.5 * h * (norm(c[3] - c[0]) + norm(c[2] - c[1]))};
}

// The greedy placement and its repair pass, with the tabs chosen so far.
class TabPlacer {
 public:
  TabPlacer(const std::vector<std::array<SeamSide, 2>>& sides, const LayoutOptions& o, const LayoutResult& res)
      : sides_(sides), o_(o), res_(res), chosen_(res.seams.size()), chosen_box_(res.seams.size()),
        faces_of_piece_(res.pieces.size()), tabbed_on_piece_(res.pieces.size()) {
    const int nf = static_cast<int>(res.face_points.size());
    for (int f = 0; f < nf; ++f) faces_of_piece_[res.face_piece[f]].push_back(f);
    face_box_.resize(nf);
    for (int f = 0; f < nf; ++f) face_box_[f] = box_of(res.face_points[f]);
  }

  bool try_tab(const Seam& s) {
    for (const Candidate& c : primary_candidates(s))
      if (is_free(s, c)) return choose(s, c), true;
    if (o_.fallback_tabs) {
      for (const Candidate& c : fallback_candidates(s))
        if (is_free(s, c)) return choose(s, c), true;
      for (const Candidate& c : steep_candidates(s))
        if (is_free(s, c)) return choose(s, c), true;
    }
    return false;
  }

  // A seam left without a tab where only one tab of an earlier seam is in the way takes that
  // place when the earlier seam finds another place for its tab.
  void repair(const Seam& s) {
    if (chosen_[s.index]) return;
    std::vector<Candidate> cands = primary_candidates(s);
    for (const Candidate& c : fallback_candidates(s)) cands.push_back(c);
    int tried = 0;
    for (const Candidate& c : cands) {
      std::vector<int> blocking;
      if (collisions(c.corners, piece_of_side(s, c.side), &blocking, 1) || blocking.size() != 1) continue;
      if (++tried > kRepairTries) break;
      const Seam& other = res_.seams[blocking[0]];
      const Candidate old = *chosen_[other.index];
      unchoose(other);
      choose(s, c);
      if (try_tab(other)) break;
      unchoose(s);
      choose(other, old);
    }
  }

  const std::optional<Candidate>& chosen(int seam) const { return chosen_[seam]; }

 private:
  std::vector<Candidate> primary_candidates(const Seam& s) const;
  std::vector<Candidate> fallback_candidates(const Seam& s) const;
  std::vector<Candidate> steep_candidates(const Seam& s) const;

  int piece_of_side(const Seam& s, int side) const { return res_.face_piece[sides_[s.index][side].face]; }

  // Whether the tab overlaps a face of its piece (then *blocking is not filled) or which tabs it
  // overlaps; stops at the first face, or after `max_tabs` tabs.
  bool collisions(const std::array<Vec2, 4>& tab, int piece, std::vector<int>* blocking, std::size_t max_tabs) const {
    const std::vector<Vec2> probe = inset_convex({tab.begin(), tab.end()}, kContactTolerance_mm);
    const Box2 b = box_of(probe);
    for (int f : faces_of_piece_[piece]) {
      if (!b.overlaps(face_box_[f])) continue;
      const std::vector<Vec2> tri(res_.face_points[f].begin(), res_.face_points[f].end());
      if (convex_interiors_overlap(probe, tri)) return true;
    }
    for (int t : tabbed_on_piece_[piece]) {
      if (!b.overlaps(chosen_box_[t])) continue;
      const auto& q = chosen_[t]->corners;
      if (convex_interiors_overlap(probe, {q.begin(), q.end()})) {
        if (!blocking) return true;
        blocking->push_back(t);
        if (blocking->size() > max_tabs) return true;
      }
    }
    return false;
  }
  bool is_free(const Seam& s, const Candidate& c) const {
    std::vector<int> blocking;
    return !collisions(c.corners, piece_of_side(s, c.side), &blocking, 0) && blocking.empty();
  }
  void choose(const Seam& s, const Candidate& c) {
    chosen_[s.index] = c;
    chosen_box_[s.index] = box_of(c.corners);
    tabbed_on_piece_[piece_of_side(s, c.side)].push_back(s.index);
  }
  void unchoose(const Seam& s) {
    auto& v = tabbed_on_piece_[piece_of_side(s, chosen_[s.index]->side)];
    v.erase(std::find(v.begin(), v.end(), s.index));
    chosen_[s.index].reset();
  }

  const std::vector<std::array<SeamSide, 2>>& sides_;
  const LayoutOptions& o_;
  const LayoutResult& res_;
  std::vector<std::optional<Candidate>> chosen_;  // by seam
  std::vector<Box2> chosen_box_;                  // by seam
  std::vector<std::vector<int>> faces_of_piece_;
  std::vector<Box2> face_box_;
  std::vector<std::vector<int>> tabbed_on_piece_;  // seams tabbed on each piece
};

// Full-length trapezoids, largest first: heights as fractions of the full tab, the last one
// the smallest tab worth printing; flatter sides (smaller angles) keep clear of the
// neighbours at the corners; each on the side that allows the taller tab first.
std::vector<Candidate> TabPlacer::primary_candidates(const Seam& s) const {
  std::vector<Candidate> out;
  const auto& sides = sides_[s.index];
  for (double frac : {1.0, 0.7, 0.45, 0.25, 0.0})
    for (double angle_frac : {1.0, 0.6, kSteepestTabFraction})
      for (int si = 0; si < 2; ++si) {
        const SeamSide& sd = sides[si];
        const auto& pts = res_.face_points[sd.face];
        const Vec2 a = pts[sd.k], b = pts[(sd.k + 1) % 3], inside = pts[(sd.k + 2) % 3];
        const double angle_a = sd.angle_a * angle_frac, angle_b = sd.angle_b * angle_frac;
        if (!(angle_a > 0 && angle_b > 0)) continue;
        // Flatter sides take less height before the tab's top closes up.
        const double wanted = frac > 0 ? sd.max_h * frac : o_.min_tab_mm;
        const double h = std::min(wanted, max_tab_height(norm(b - a), angle_a, angle_b));
        if (h < o_.min_tab_mm) continue;
        out.push_back({tab_trapezoid(a, b, inside, h, angle_a, angle_b), h, si, frac < 1 || angle_frac < 1, 0});
      }
  return out;
}

// Fallback tabs for seams where no full-length trapezoid is free (narrow wedges, notches of
// the net): full-length tabs with one flat and one steep side, shorter tabs on part of the
// edge, and near-triangular ones, largest area first. Their top corners stay in the glue
// region of the face they are glued under.
std::vector<Candidate> TabPlacer::fallback_candidates(const Seam& s) const {
  std::vector<Candidate> out;
  const double max_angle = max_tab_angle(o_);
  const auto& sides = sides_[s.index];
  for (int si = 0; si < 2; ++si) {
    const SeamSide& sd = sides[si];
    if (sd.region_a <= 0 || sd.region_b <= 0) continue;
    const auto& pts = res_.face_points[sd.face];
    const Vec2 a = pts[sd.k], b = pts[(sd.k + 1) % 3], inside = pts[(sd.k + 2) % 3];
    const double len = norm(b - a);
    auto consider = [&](const std::array<Vec2, 4>& c, double h) {
      if (!inside_glue_region(a, b, inside, c[1], sd.region_a, sd.region_b) ||
          !inside_glue_region(a, b, inside, c[2], sd.region_a, sd.region_b))
        return;
      out.push_back(reduced_candidate(c, h, si));
    };
    for (double frac : {1.0, 0.7, 0.45, 0.25, 0.0}) {
      const double h_full = frac > 0 ? o_.tab_width_mm * frac : o_.min_tab_mm;
      // Near-triangular and lopsided: the whole edge, one or both sides flat.
      for (double fa : kFallbackAngleFractions)
        for (double fb : kFallbackAngleFractions) {
          const double aa = sd.angle_a * fa, ab = sd.angle_b * fb;
          if (!(aa > 0 && ab > 0)) continue;
          for (double top : {0.15, kTriangleTop}) {
            const double ht = std::min(h_full, max_tab_height(len, aa, ab, top));
            if (ht >= o_.min_tab_mm) consider(tab_trapezoid(a, b, inside, ht, aa, ab), ht);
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
            if (h < o_.min_tab_mm) continue;
            consider(partial_tab(a, b, inside, s0, s1, h, side_angle), h);
          }
        }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) { return x.area > y.area; });
  return out;
}

// Whole-edge tabs with sides steeper than tab_max_angle_deg (up to kShortSeamSideAngle, within the
// glue region), largest first, on short seams only: where even the near-triangular tab at the
// usual angles is lower than min_tab_mm. Tried after the fallbacks, so no seam that had a tab
// changes.
std::vector<Candidate> TabPlacer::steep_candidates(const Seam& s) const {
  std::vector<Candidate> out;
  for (int si = 0; si < 2; ++si) {
    const SeamSide& sd = sides_[s.index][si];
    const double aa = std::min(kShortSeamSideAngle, sd.region_a), ab = std::min(kShortSeamSideAngle, sd.region_b);
    if (!(aa > sd.angle_a || ab > sd.angle_b) || !(aa > 0 && ab > 0)) continue;  // nothing steeper than tried
    const auto& pts = res_.face_points[sd.face];
    const Vec2 a = pts[sd.k], b = pts[(sd.k + 1) % 3], inside = pts[(sd.k + 2) % 3];
    const double len = norm(b - a);
    // Only short seams: where the near-triangular tab at the usual angles is lower than min_tab_mm.
    if (max_tab_height(len, sd.angle_a, sd.angle_b, kTriangleTop) >= o_.min_tab_mm) continue;
    for (double frac : {1.0, 0.7, 0.45, 0.25, 0.0})
      for (double top : {0.15, kTriangleTop}) {
        const double wanted = frac > 0 ? o_.tab_width_mm * frac : o_.min_tab_mm;
        const double h = std::min(wanted, max_tab_height(len, aa, ab, top));
        if (h < o_.min_tab_mm) continue;
        out.push_back(reduced_candidate(tab_trapezoid(a, b, inside, h, aa, ab), h, si));
      }
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) { return x.area > y.area; });
  return out;
}

}  // namespace

std::vector<std::array<SeamSide, 2>> seam_sides(const Net& net, const MeshTopology& topo, const LayoutOptions& options,
                                                const LayoutResult& result) {
  std::vector<std::array<SeamSide, 2>> out(result.seams.size());
  for (const Seam& s : result.seams) {
    std::array<SeamSide, 2> sides = {side_of(net, topo, options, result, s.edge, s.faces[0]),
                                     side_of(net, topo, options, result, s.edge, s.faces[1])};
    if (sides[1].max_h > sides[0].max_h * (1 + 1e-9)) std::swap(sides[0], sides[1]);
    out[s.index] = sides;
  }
  return out;
}

void place_glue_tabs(const std::vector<std::array<SeamSide, 2>>& sides, const LayoutOptions& options,
                     LayoutResult& result) {
  TabPlacer placer(sides, options, result);
  if (options.tab_width_mm > 0) {
    for (const Seam& s : result.seams) placer.try_tab(s);
    if (options.fallback_tabs)
      for (const Seam& s : result.seams) placer.repair(s);
  }
  for (Seam& s : result.seams) {
    if (!placer.chosen(s.index)) continue;
    const Candidate& c = *placer.chosen(s.index);
    const SeamSide& sd = sides[s.index][c.side];
    GlueTab t;
    t.seam = s.index;
    t.face = sd.face;
    t.edge = s.edge;
    t.height_mm = c.height;
    t.corners = c.corners;
    s.tab = static_cast<int>(result.tabs.size());
    s.tab_on_face = sd.face;
    result.tabs.push_back(t);
    result.tabs_moved += c.side == 1;
    result.tabs_reduced += c.reduced;
  }
}

}  // namespace foldkit
