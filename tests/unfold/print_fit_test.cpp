// Nets searched for the page they will be printed on (UnfoldOptions::print): every piece fits the
// layout's print box, the net stays certified, and searching with the page in mind needs no more
// pieces than laying out a net found without it and splitting it afterwards.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "foldkit/layout/best_rotation.hpp"
#include "foldkit/layout/layout_net.hpp"
#include "foldkit/layout/print_box.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/unfold/unfold.hpp"

namespace foldkit {
namespace {

TriangleMesh bunny128() {
  const std::string path = std::string(FOLDKIT_SHARED_MODELS) + "/paper/bunny-128.off";
  if (!std::filesystem::exists(path)) return {};
  return prepare_closed_mesh(load_mesh(path), path);
}

// The layout's A4 at `height_mm` tall: the scale and the box unfold is given.
LayoutOptions a4_at(double height_mm) {
  LayoutOptions lo;
  lo.size = LayoutOptions::Size::Height;
  lo.size_value = height_mm;
  return lo;
}

// One worker, no compactness polishing, and widening and fitting ended by their move counts
// (their clocks set far off): the nets depend on the seed only, not on the machine's speed
// (the sanitized build is several times slower).
UnfoldOptions fitted(const TriangleMesh& mesh, const LayoutOptions& lo, std::uint64_t seed) {
  UnfoldOptions o;
  o.seed = seed;
  o.jobs = 1;
  o.stop.seconds = 300;
  o.polish_seconds = 0;
  o.slit_seconds = 300;
  o.print.fit_seconds = 300;
  o.print.fit_attempts = 100;
  o.print.scale = print_scale(mesh, lo);
  const PrintBox box = print_box(lo);
  o.print.box_width_mm = box.width_mm;
  o.print.box_height_mm = box.height_mm;
  return o;
}

void expect_every_piece_fits(const UnfoldResult& r, const UnfoldOptions& o) {
  const std::vector<int> piece = r.net.piece_of_face();
  for (int p = 0; p < static_cast<int>(r.net.roots().size()); ++p) {
    std::vector<Vec2> pts;
    for (int f = 0; f < r.net.num_faces(); ++f)
      if (piece[f] == p)
        for (const Vec2& q : r.net.flat[f]) pts.push_back(q);
    EXPECT_TRUE(fit_rotation(pts, o.print.scale, o.print.box_width_mm, o.print.box_height_mm).fits) << "piece " << p;
  }
}

TEST(PrintFit, SlitsAreJudgedByATabOfTheGivenHeightOnPaper) {
  const TriangleMesh mesh = bunny128();
  if (mesh.num_faces() == 0) GTEST_SKIP() << "bunny-128 not present";
  UnfoldOptions o = fitted(mesh, a4_at(120), 1);
  // A tab taller than any wedge has room for makes every leaf narrow; a tiny one only the leaves
  // whose wedge is closed (no defect).
  o.print.slit_tab_mm = 1e6;
  o.slit_seconds = 0;
  o.print.fit_seconds = 0;  // only the slit count matters here
  const UnfoldResult tall = unfold_mesh(mesh, o);
  ASSERT_EQ(tall.status, Outcome::Found);
  o.print.slit_tab_mm = 1e-9;
  const UnfoldResult tiny = unfold_mesh(mesh, o);
  ASSERT_EQ(tiny.status, Outcome::Found);
  EXPECT_GT(tall.narrow_slits, 0);
  EXPECT_LT(tiny.narrow_slits, tall.narrow_slits);
}

TEST(PrintFit, EveryPieceFitsThePageAndTheNetStaysCertified) {
  const TriangleMesh mesh = bunny128();
  if (mesh.num_faces() == 0) GTEST_SKIP() << "bunny-128 not present";
  for (double height : {120.0, 200.0}) {
    const LayoutOptions lo = a4_at(height);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const UnfoldOptions o = fitted(mesh, lo, seed);
      const UnfoldResult r = unfold_mesh(mesh, o);
      ASSERT_EQ(r.status, Outcome::Found) << height << " mm, seed " << seed;
      EXPECT_EQ(certify_path(r.net, FoldPath::Linear).verdict.status, PathVerdict::Status::Free);
      expect_every_piece_fits(r, o);
      EXPECT_GT(r.one_piece_scale, 0);
      // Split only when the whole net does not fit, and then the one-piece size is below the asked one.
      EXPECT_EQ(r.fit_pieces > 0, r.one_piece_scale < o.print.scale) << height << " mm, seed " << seed;
      EXPECT_EQ(r.pieces, 1 + r.fit_pieces);
      // The layout at the same size and paper has nothing left to split.
      const LayoutResult layout = layout_net(r.net, lo);
      EXPECT_EQ(layout.pieces_split, 0) << height << " mm, seed " << seed;
    }
  }
}

TEST(PrintFit, SearchingForThePageNeedsNoMorePiecesThanSplittingAfterwards) {
  const TriangleMesh mesh = bunny128();
  if (mesh.num_faces() == 0) GTEST_SKIP() << "bunny-128 not present";
  const LayoutOptions lo = a4_at(200);  // too large for one A4 piece: the pieces count
  int with_page = 0, afterwards = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const UnfoldOptions o = fitted(mesh, lo, seed);
    with_page += unfold_mesh(mesh, o).pieces;
    UnfoldOptions blind = o;
    blind.print = PrintFit{};
    afterwards += static_cast<int>(layout_net(unfold_mesh(mesh, blind).net, lo).pieces.size());
  }
  EXPECT_LE(with_page, afterwards) << "pieces over 4 seeds: searched for the page " << with_page
                                   << ", split afterwards " << afterwards;
  std::printf("pieces over 4 seeds: searched for the page %d, split afterwards %d\n", with_page, afterwards);
}

// Merging split pieces (merge_pieces.hpp, issue 16): bunny-128 printed 200 mm tall on A4 is split
// into 9-10 pieces; merged, 7-8 that still each fit and fold (4 seeds: 38 pieces split only,
// 29 merged), and never more on any seed.
TEST(PrintFit, MergingSplitPiecesLeavesFewerPiecesThatStillFitAndFold) {
  const TriangleMesh mesh = bunny128();
  if (mesh.num_faces() == 0) GTEST_SKIP() << "bunny-128 not present";
  const LayoutOptions lo = a4_at(200);
  int merged_pieces = 0, split_pieces = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    UnfoldOptions o = fitted(mesh, lo, seed);
    const UnfoldResult merged = unfold_mesh(mesh, o);
    o.print.merge_moves = 0;
    const UnfoldResult split = unfold_mesh(mesh, o);
    ASSERT_EQ(merged.status, Outcome::Found) << "seed " << seed;
    EXPECT_EQ(certify_path(merged.net, FoldPath::Linear).verdict.status, PathVerdict::Status::Free);
    expect_every_piece_fits(merged, fitted(mesh, lo, seed));
    EXPECT_EQ(merged.pieces, 1 + merged.fit_pieces);
    EXPECT_LE(merged.pieces, split.pieces) << "seed " << seed;
    EXPECT_LE(merged.narrow_slits, split.narrow_slits) << "seed " << seed;
    merged_pieces += merged.pieces;
    split_pieces += split.pieces;
    std::printf("seed %llu: merged %d pieces, split only %d\n", static_cast<unsigned long long>(seed), merged.pieces,
                split.pieces);
  }
  EXPECT_LT(merged_pieces, split_pieces);
  std::printf("pieces over 4 seeds: merged %d, split only %d\n", merged_pieces, split_pieces);
}

// Narrow slits weighed inside the search, then a search in one more piece (issue 16): on a smooth
// organ printed small, where few vertices can take a leaf's tab, the nets leave fewer narrow
// slits than widening them after the search alone, stay certified and fit the page, with at
// most one more piece each.
TEST(PrintFit, WeighingSlitsInTheSearchLeavesFewerNarrowSlits) {
  const std::string path = std::string(FOLDKIT_SOURCE_DIR) + "/examples/organs/liver.obj";
  const TriangleMesh mesh = prepare_closed_mesh(load_mesh(path), path);
  const LayoutOptions lo = a4_at(60);
  int weighed = 0, after_only = 0;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    UnfoldOptions o = fitted(mesh, lo, seed);
    o.print.slit_search_nets = 600;
    const UnfoldResult r = unfold_mesh(mesh, o);
    ASSERT_EQ(r.status, Outcome::Found) << "seed " << seed;
    EXPECT_EQ(certify_path(r.net, FoldPath::Linear).verdict.status, PathVerdict::Status::Free);
    expect_every_piece_fits(r, o);
    UnfoldOptions before = o;
    before.print.slit_weight = 0;
    before.print.slit_extra_pieces = 0;
    const UnfoldResult b = unfold_mesh(mesh, before);
    ASSERT_EQ(b.status, Outcome::Found) << "seed " << seed;
    EXPECT_LE(r.pieces, b.pieces + 1) << "seed " << seed;
    weighed += r.narrow_slits;
    after_only += b.narrow_slits;
  }
  EXPECT_LT(weighed, after_only) << "narrow slits over 2 seeds: weighed in the search " << weighed
                                 << ", widened afterwards only " << after_only;
  std::printf("narrow slits over 2 seeds: weighed in the search %d, widened afterwards only %d\n", weighed, after_only);
}

}  // namespace
}  // namespace foldkit
