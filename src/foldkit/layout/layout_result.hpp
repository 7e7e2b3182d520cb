// What the layout stage produces: pages with the pieces of a net placed on them, in page
// millimetres (origin top-left, y down, as in docs/layout-format.md), with cut outlines
// including glue tabs, crease lines by kind, seam labels and the glue (fold) order. Pure data:
// render/ draws it, layout_to_json() writes it, plotter/ cuts it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foldkit/geometry/vec.hpp"
#include "foldkit/layout/paper_size.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

enum class PathOp { Cut, Score, Draw };
enum class CreaseKind { Mountain, Valley };

struct LayoutPath {
  PathOp op = PathOp::Cut;
  CreaseKind kind = CreaseKind::Mountain;  // for Score
  bool flat = false;                       // Score only: crease flatter than LayoutOptions::flat_crease_deg
  bool closed = false;                     // last point joins the first
  int piece = -1;                          // piece it belongs to
  int edge = -1;                           // Score: the mesh edge of the crease
  int fold_step = 0;                       // Score, planned nets: 1-based order of the crease in the plan
  int strip = -1;                          // a glue strip's outline (Cut) or fold line (Score): index into strips
  std::vector<Vec2> points;                // page mm
};

struct LayoutLabel {
  // FoldStep: a crease's number in a planned fold; PageRef: where the other side of the seam
  // is when not on this page ("p.2", "strip p.2"); Strip, StripOrder: a glue strip's label and
  // its order number.
  enum class Role { Seam, Order, FoldStep, PageRef, Strip, StripOrder };
  Role role = Role::Seam;
  std::string text;
  Vec2 pos;                // centre of the text box, page mm
  double angle_deg = 0;    // baseline direction, from page +x towards +y (clockwise on paper)
  double size_mm = 3;      // font size (em) in mm
  bool underline = false;  // text reads as a different valid label when turned 180 degrees
  int seam = -1;
  int face = -1;     // face the label is printed in (-1 on a glue strip)
  int strip = -1;    // glue strip the label is printed on
  bool fits = true;  // false when even the minimum size does not fit inside the face
};

// A trapezoid on one side of a seam: corners[0] and corners[3] are the ends of the cut edge
// (the base), corners[1] and corners[2] the outer corners; page mm.
struct GlueTab {
  int seam = -1;
  int face = -1;  // face whose edge carries the tab
  int edge = -1;  // mesh edge
  int page = -1;
  double height_mm = 0;
  std::array<Vec2, 4> corners;
};

struct Seam {
  int index = -1;
  std::string label;
  int edge = -1;                     // mesh edge (MeshTopology index)
  std::array<int, 2> faces{-1, -1};  // f0, f1 of the edge
  std::array<int, 2> pages{-1, -1};  // page of each side
  int order = 0;                     // 1-based glue order
  int tab = -1;                      // index into LayoutResult::tabs, -1 when untabbed
  int strip = -1;                    // index into LayoutResult::strips (untabbed seams only)
  int tab_on_face = -1;
  bool between_pieces = false;  // the two sides lie on different pieces
};

// A seam that takes no tab on the net gets a glue strip: a separate small piece, each half a
// tab glued under one of the seam's faces, folded along the seam. Page mm.
struct GlueStrip {
  int seam = -1;
  int edge = -1;
  int page = -1;
  std::array<int, 2> faces{-1, -1};        // the seam's faces; half i is glued under faces[i]
  std::array<double, 2> height_mm{0, 0};   // height of each half
  std::vector<Vec2> outline;               // convex; counter-clockwise on paper
  std::array<Vec2, 2> fold;                // the fold line (the seam's length)
  CreaseKind kind = CreaseKind::Mountain;  // as the seam folds, seen on the printed side
};

struct PlacedPiece {
  int index = -1;
  int root = -1;  // root face (after splitting)
  std::vector<int> faces;
  int page = -1;
  double rotation_deg = 0;  // applied to the net's flat layout (counter-clockwise, y up)
};

// Silhouette-style print-and-cut registration marks: a filled square at the top-left corner of
// the mark rectangle and L-shaped brackets at its other three corners, printed with the sheet
// so the plotter's optical sensor can find the sheet (docs/plotters.md). Page mm.
struct RegistrationMarks {
  double left_mm = 15, top_mm = 20;        // outer corner of the square (top-left mark)
  double width_mm = 180, height_mm = 230;  // outer corner to outer corner
  double square_mm = 5, bracket_mm = 20, line_mm = 0.3;
  std::array<Vec2, 4> square;  // filled square, corners clockwise on paper
  // Polylines of line_mm width: top-right, bottom-left, bottom-right; each point[1] is the
  // bracket's outer corner.
  std::array<std::array<Vec2, 3>, 3> brackets;
};

// An axis-aligned rectangle on the page (mm).
struct PageRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct LayoutPage {
  int index = 0;
  double width_mm = 0, height_mm = 0;
  std::vector<int> pieces;
  std::vector<int> strips;  // glue strips on this page (indices into LayoutResult::strips)
  std::vector<LayoutPath> paths;
  std::vector<LayoutLabel> labels;
  std::string title;                       // model, piece, scale, page n/N, seed
  std::optional<RegistrationMarks> marks;  // with LayoutOptions::registration_marks
};

struct LayoutResult {
  enum class Status {
    Fits,   // every piece of the net fits a page as it is
    Split,  // pieces were split into subtrees to fit (see pieces_split)
  };
  Status status = Status::Fits;
  std::string model;
  std::string net;  // net file the layout came from
  std::optional<std::uint64_t> seed;
  double scale = 1;  // printed mm per model mm
  PaperSize paper;
  double margin_mm = 10;
  PageRect content;       // where the title band and the net go (inside margins and marks)
  int pieces_in_net = 0;  // pieces of the input net
  int pieces_split = 0;   // extra pieces made by splitting
  std::vector<PlacedPiece> pieces;
  std::vector<LayoutPage> pages;
  std::vector<Seam> seams;  // sorted by order
  std::vector<GlueTab> tabs;
  std::vector<GlueStrip> strips;
  std::vector<int> parent;                       // the net's tree after splitting (-1 at every piece root)
  std::vector<std::array<Vec2, 3>> face_points;  // each face's corners on its page (mm)
  std::vector<int> face_page;
  std::vector<int> face_piece;
  std::vector<Color> face_colors;  // copied from the mesh (may be empty)
  // Base-colour textures, copied from the mesh (empty, or face_texture and face_uvs per face).
  std::vector<std::shared_ptr<const Texture>> textures;
  std::vector<int> face_texture;
  std::vector<FaceUv> face_uvs;
  bool planned = false;       // creases numbered in the order of the net's planned steps
  int untabbed_seams = 0;     // seams without a tab on the net
  int glue_strips = 0;        // of those, how many have a glue strip (all, unless strips are off)
  int pages_lower_bound = 0;  // ceil(area of pieces, tabs and strips / printable area)
  double page_fill = 0;       // that area / (pages x printable area)
  int tabs_moved = 0;         // tabs on the other side of their seam than the one tried first
  int tabs_reduced = 0;       // tabs smaller than the full tab (lower, flatter, shorter or a triangle)
  int labels_not_fitting = 0;
  std::vector<std::string> warnings;
};

const char* to_string(LayoutResult::Status s);

}  // namespace foldkit
