// Denser screening near the folded end (issue 19, UnfoldOptions::screening_end_refine): on a
// 2,000-face bunny the search's last colliding pairs were faces that meet at t = 1 across a cut
// and pass through each other between two of the 24 samples, so the screening saw none of them
// and every clean-screened neighbour failed the certified check.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <random>
#include <set>

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "foldkit/unfold/unfold.hpp"
#include "search_tests.hpp"
#include "shared_model.hpp"

namespace foldkit {
namespace {

using test::pairs_of;

// SampleOrder::coarse_step / dense_from test exactly the coarse grid's samples plus every sample
// of the fine grid from dense_from on: the pairs found are those of the 24 coarse samples and of
// the dense end together, all of them pairs the full fine grid finds too.
TEST(UnfoldEndScreening, SamplesTheCoarseGridAndTheDenseEndExactly) {
  const TriangleMesh mesh = make_icosphere(2);
  const MeshTopology topo = build_topology(mesh);
  CertifyOptions co;
  co.stop_at_first_collision = false;
  int more_than_coarse = 0, trials = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Net net = test::random_tree_net(mesh, topo, seed);
    const ArticulatedNet an = articulated_net_for(net, co);
    SampleOrder order;
    order.flat_known_free = true;  // flat overlaps are not what is compared here
    const auto coarse = pairs_of(sample_path(net, an, FoldPath::Linear, 24, co, order));
    const auto fine = pairs_of(sample_path(net, an, FoldPath::Linear, 192, co, order));
    order.coarse_step = 192;  // no coarse sample: the dense end alone
    order.dense_from = 168;   // t >= 0.875
    const auto end = pairs_of(sample_path(net, an, FoldPath::Linear, 192, co, order));
    order.coarse_step = 8;
    const auto both = pairs_of(sample_path(net, an, FoldPath::Linear, 192, co, order));
    std::set<std::pair<int, int>> expected = coarse;
    expected.insert(end.begin(), end.end());
    EXPECT_EQ(both, expected) << "seed " << seed;
    for (const auto& p : both) EXPECT_TRUE(fine.count(p)) << "seed " << seed;
    ++trials;
    if (both.size() > coarse.size()) ++more_than_coarse;
  }
  std::printf("%d of %d random nets: the dense end finds pairs the 24 samples miss\n", more_than_coarse, trials);
  EXPECT_GT(more_than_coarse, 0);
}

struct Tally {
  int found = 0;
  std::int64_t nets = 0, checks = 0, misses = 0;
};

// `from_pairs`: UnfoldOptions::screening_end_pairs.
Tally search(const TriangleMesh& mesh, int refine, int seeds, std::int64_t budget, int from_pairs = 0) {
  Tally t;
  for (int s = 1; s <= seeds; ++s) {
    UnfoldOptions o = test::budgeted_search(static_cast<std::uint64_t>(s), budget);
    o.screening_end_refine = refine;
    o.screening_end_pairs = from_pairs;
    o.screening_end_min_faces = 0;  // the default refines from 1,500 faces on, too slow for a test
    const UnfoldResult r = unfold_mesh(mesh, o);
    t.nets += r.evaluations;
    t.checks += r.certified_checks;
    t.misses += r.screening_misses;
    if (r.status != Outcome::Found) continue;
    ++t.found;
    EXPECT_EQ(certify_path(r.net, o.path).verdict.status, PathVerdict::Status::Free) << "seed " << s;
  }
  return t;
}

// Over seeds of one search each way, the denser end screening leaves fewer collisions for the
// certified check to find (it sees them itself), and finds no fewer nets: on every net, and (the
// default) once a net has at most 2 sampled pairs.
void expect_fewer_misses(const Tally& coarse, const Tally& dense) {
  EXPECT_GE(dense.found, coarse.found);
  EXPECT_LT(dense.misses * coarse.checks, coarse.misses * dense.checks);  // a smaller share of misses
}

TEST(UnfoldEndScreening, DenserEndSamplesLeaveTheCertifiedCheckFewerMisses) {
  const std::optional<TriangleMesh> model = test::simplified_shared_model("classic/bunny-3674.obj", 500);
  if (!model) GTEST_SKIP() << "classic/bunny-3674.obj not present";
  const Tally coarse = search(*model, 1, 6, 20000);
  const Tally dense = search(*model, 8, 6, 20000, 0);
  const Tally late = search(*model, 8, 6, 20000, UnfoldOptions{}.screening_end_pairs);
  std::printf(
      "24 samples: %d of 6 found, %lld nets, %lld of %lld certified checks collided; dense end: %d, %lld, "
      "%lld of %lld\n",
      coarse.found, static_cast<long long>(coarse.nets), static_cast<long long>(coarse.misses),
      static_cast<long long>(coarse.checks), dense.found, static_cast<long long>(dense.nets),
      static_cast<long long>(dense.misses), static_cast<long long>(dense.checks));
  std::printf("dense end from %d pairs: %d found, %lld nets, %lld of %lld\n", UnfoldOptions{}.screening_end_pairs,
              late.found, static_cast<long long>(late.nets), static_cast<long long>(late.misses),
              static_cast<long long>(late.checks));
  expect_fewer_misses(coarse, dense);
  expect_fewer_misses(coarse, late);
}

// Below screening_end_min_faces the search is the one without extra samples, net for net.
TEST(UnfoldEndScreening, BelowTheFloorTheSearchIsUnchanged) {
  const TriangleMesh mesh = make_icosphere(2);
  UnfoldOptions o;
  o.jobs = 1;
  o.stop = Stop::limits(60, 3000);
  o.polish_seconds = 0;
  o.slit_seconds = 0;
  o.screening_end_refine = 1;
  const UnfoldResult off = unfold_mesh(mesh, o);
  o.screening_end_refine = 8;  // the default floor (1,500 faces) is far above 320
  const UnfoldResult on = unfold_mesh(mesh, o);
  EXPECT_EQ(off.net.parent, on.net.parent);
  EXPECT_EQ(off.evaluations, on.evaluations);
}

}  // namespace
}  // namespace foldkit
