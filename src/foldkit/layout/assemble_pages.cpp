#include "foldkit/layout/assemble_pages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "foldkit/layout/net_outline.hpp"
#include "foldkit/layout/seam_label.hpp"

namespace foldkit {

namespace {

constexpr double kOrderRatio = 0.7;  // the order number (and page note) is set smaller than the label

std::string format_scale(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", s);
  return buf;
}

// A seam's label, then its order number and a page note (either may be empty), side by side in
// the box `pl` in reading direction. `lab` comes with its role, text and what it belongs to.
struct LabelRow {
  std::string order_text, ref_text;
  double gap_em = 0, ref_gap_em = 0;
};
void push_label_row(LayoutPage& page, LayoutLabel lab, LayoutLabel::Role order_role, const LabelPlacement& pl,
                    double width_em, const LabelRow& row) {
  // Split the box: label on the left, order number on the right (in reading direction).
  const double left_edge = -0.5 * width_em * pl.size_mm;
  lab.size_mm = pl.size_mm;
  lab.angle_deg = pl.angle_deg;
  lab.pos = pl.center + (left_edge + 0.5 * text_width_em(lab.text) * pl.size_mm) * pl.along;
  lab.underline = reads_differently_rotated(lab.text);
  lab.fits = pl.fits;
  page.labels.push_back(lab);
  if (!row.order_text.empty()) {
    LayoutLabel num = lab;
    num.role = order_role;
    num.text = row.order_text;
    num.size_mm = kOrderRatio * pl.size_mm;
    const double start = left_edge + (text_width_em(lab.text) + row.gap_em) * pl.size_mm;
    num.pos = pl.center + (start + 0.5 * text_width_em(row.order_text) * num.size_mm) * pl.along;
    // Same cap line as the label would be nicer; the box centre keeps it simple and inside.
    num.underline = reads_differently_rotated(row.order_text);
    page.labels.push_back(num);
  }
  if (!row.ref_text.empty()) {
    LayoutLabel ref = lab;
    ref.role = LayoutLabel::Role::PageRef;
    ref.text = row.ref_text;
    ref.underline = false;
    ref.size_mm = kOrderRatio * pl.size_mm;
    const double start = left_edge + (text_width_em(lab.text) + row.gap_em) * pl.size_mm +
                         kOrderRatio * text_width_em(row.order_text) * pl.size_mm + row.ref_gap_em * pl.size_mm;
    ref.pos = pl.center + (start + 0.5 * text_width_em(row.ref_text) * ref.size_mm) * pl.along;
    page.labels.push_back(ref);
  }
}

class PageAssembler {
 public:
  PageAssembler(const PageInputs& in, const LayoutOptions& o, LayoutResult& res)
      : in_(in), o_(o), res_(res), letters_(o.labels == LabelStyle::Letters), seam_of_edge_(in.topo.num_edges(), -1) {
    for (const Seam& s : res.seams) seam_of_edge_[s.edge] = s.index;
  }

  LayoutPage page(int pg, int npages) {
    LayoutPage page;
    page.index = pg;
    page.width_mm = o_.paper.width_mm;
    page.height_mm = o_.paper.height_mm;
    page.marks = in_.marks;
    for (const PlacedPiece& piece : res_.pieces)
      if (piece.page == pg) page.pieces.push_back(piece.index);
    for (int k = 0; k < static_cast<int>(res_.strips.size()); ++k)
      if (res_.strips[k].page == pg) page.strips.push_back(k);
    for (int p : page.pieces) {
      draw_outline(page, p);
      draw_creases(page, p);
      draw_seam_labels(page, p, pg);
    }
    for (int k : page.strips) draw_strip(page, k);
    page.title = title(page, pg, npages);
    return page;
  }

 private:
  // The piece's cut outline, round its boundary, with its glue tabs.
  void draw_outline(LayoutPage& page, int p) const {
    const PlacedPiece& piece = res_.pieces[p];
    LayoutPath cut;
    cut.op = PathOp::Cut;
    cut.closed = true;
    cut.piece = p;
    for (const BoundarySide& side : piece_boundary(in_.topo, in_.crease, piece.root)) {
      const auto& pts = res_.face_points[side.face];
      cut.points.push_back(pts[side.k]);
      const Seam& s = res_.seams[seam_of_edge_[in_.topo.face_edges[side.face][side.k]]];
      if (s.tab >= 0 && res_.tabs[s.tab].face == side.face) {
        // A tab on part of the edge starts and ends inside it: those base corners are outline
        // corners too (collinear with the edge).
        const auto& c = res_.tabs[s.tab].corners;
        const double eps = 1e-9;
        if (norm(c[0] - pts[side.k]) > eps) cut.points.push_back(c[0]);
        cut.points.push_back(c[1]);
        cut.points.push_back(c[2]);
        if (norm(c[3] - pts[(side.k + 1) % 3]) > eps) cut.points.push_back(c[3]);
      }
    }
    page.paths.push_back(std::move(cut));
  }

  // The piece's creases, mountain or valley, and for a planned net each crease's step number.
  void draw_creases(LayoutPage& page, int p) const {
    const std::vector<int>& fold_steps = in_.fold_steps;
    for (int f : res_.pieces[p].faces) {
      if (res_.parent[f] < 0) continue;
      const double angle = in_.net.fold_angle[f];
      const bool flat = std::abs(angle) < o_.flat_crease_deg * M_PI / 180.0;
      if (flat && o_.hide_flat_creases) continue;
      const int e = in_.net.parent_edge[f];
      const int k = in_.topo.local_index(e, f);
      LayoutPath score;
      score.op = PathOp::Score;
      score.kind = angle >= 0 ? CreaseKind::Mountain : CreaseKind::Valley;
      score.flat = flat;
      score.piece = p;
      score.edge = e;
      score.points = {res_.face_points[f][k], res_.face_points[f][(k + 1) % 3]};
      if (!fold_steps.empty() && fold_steps[f] > 0) {
        score.fold_step = fold_steps[f];
        // The step number sits on the child face's side of the crease, near its middle.
        const auto& pts = res_.face_points[f];
        const Vec2 mid = 0.5 * (pts[k] + pts[(k + 1) % 3]);
        const Vec2 centroid = (1.0 / 3.0) * (pts[0] + pts[1] + pts[2]);
        const Vec2 to_c = centroid - mid;
        LayoutLabel step;
        step.role = LayoutLabel::Role::FoldStep;
        step.text = std::to_string(fold_steps[f]);
        step.size_mm = std::clamp(0.25 * norm(to_c), o_.min_label_mm, 2.5);
        step.pos = mid + std::min(0.35, 1.2 * step.size_mm / std::max(norm(to_c), 1e-9)) * to_c;
        step.face = f;
        page.labels.push_back(step);
      }
      page.paths.push_back(std::move(score));
    }
  }

  // A label on each cut edge of the piece's faces, inside the face.
  void draw_seam_labels(LayoutPage& page, int p, int pg) {
    for (int f : res_.pieces[p].faces)
      for (int k = 0; k < 3; ++k) {
        const int e = in_.topo.face_edges[f][k];
        if (in_.crease[e]) continue;
        const Seam& s = res_.seams[seam_of_edge_[e]];
        const auto& pts = res_.face_points[f];
        LabelRow row;
        row.order_text = letters_ ? std::to_string(s.order) : std::string();
        // Where the other side is, when not on this page: "p.2"; for a seam closed with a glue
        // strip printed on another page: "strip p.2".
        const int other_page = res_.face_page[in_.topo.other_face(e, f)];
        if (s.strip >= 0 && res_.strips[s.strip].page != pg)
          row.ref_text = "strip p." + std::to_string(res_.strips[s.strip].page + 1);
        else if (other_page != pg) row.ref_text = "p." + std::to_string(other_page + 1);
        row.gap_em = row.order_text.empty() ? 0.0 : 0.25;
        row.ref_gap_em = row.ref_text.empty() ? 0.0 : 0.25;
        const double width_em = text_width_em(s.label) + row.gap_em + kOrderRatio * text_width_em(row.order_text) +
                                row.ref_gap_em + kOrderRatio * text_width_em(row.ref_text);
        // Each label keeps to the third of the face between its edge and the centroid, so the
        // labels of a face with two or three cut edges never run into each other.
        const Vec2 centroid = (1.0 / 3.0) * (pts[0] + pts[1] + pts[2]);
        const LabelPlacement pl =
            place_label_along_edge(pts[k], pts[(k + 1) % 3], centroid, width_em, o_.min_label_mm, o_.max_label_mm);
        if (!pl.fits) ++res_.labels_not_fitting;
        LayoutLabel lab;
        lab.role = LayoutLabel::Role::Seam;
        lab.text = s.label;
        lab.seam = s.index;
        lab.face = f;
        push_label_row(page, lab, LayoutLabel::Role::Order, pl, width_em, row);
      }
  }

  // A glue strip: its outline (cut), its fold line (scored as the seam folds) and the seam's
  // label with its order number on each half, upright with the foot towards the fold.
  void draw_strip(LayoutPage& page, int k) const {
    const GlueStrip& st = res_.strips[k];
    const Seam& s = res_.seams[st.seam];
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
    LabelRow row;
    row.order_text = letters_ ? std::to_string(s.order) : std::string();
    row.gap_em = row.order_text.empty() ? 0.0 : 0.25;
    const double width_em = text_width_em(s.label) + row.gap_em + kOrderRatio * text_width_em(row.order_text);
    for (int half = 0; half < 2; ++half) {
      // The label stays below the top of the half: cap line and gap within 90 % of its height.
      const double max_size = std::clamp((0.9 * st.height_mm[half] - 0.3) / (0.2 + kCapHeightEm), 0.5, o_.max_label_mm);
      const LabelPlacement pl = place_label_along_edge(st.fold[0], st.fold[1], in_.strip_apex[k][half], width_em,
                                                       std::min(o_.min_label_mm, max_size), max_size);
      LayoutLabel lab;
      lab.role = LayoutLabel::Role::Strip;
      lab.text = s.label;
      lab.seam = s.index;
      lab.face = -1;
      lab.strip = k;
      push_label_row(page, lab, LayoutLabel::Role::StripOrder, pl, width_em, row);
    }
  }

  // The pieces on this page (and the strips), so that a piece can be found.
  std::string title(const LayoutPage& page, int pg, int npages) const {
    const int npieces = static_cast<int>(res_.pieces.size());
    std::string title = (res_.model.empty() ? std::string("model") : res_.model);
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
    title += " - scale " + format_scale(res_.scale) + " mm/mm - page " + std::to_string(pg + 1) + "/" +
             std::to_string(npages);
    title += " - seed " + (res_.seed ? std::to_string(*res_.seed) : std::string("none"));
    return title;
  }

  const PageInputs& in_;
  const LayoutOptions& o_;
  LayoutResult& res_;
  const bool letters_;
  std::vector<int> seam_of_edge_;
};

}  // namespace

void assemble_pages(const PageInputs& in, int pages, const LayoutOptions& options, LayoutResult& result) {
  PageAssembler assembler(in, options, result);
  for (int pg = 0; pg < pages; ++pg) result.pages.push_back(assembler.page(pg, pages));
}

}  // namespace foldkit
