// Restarts that keep progress (issue 19): a stalled worker restarts from its best tree so far
// with a few random swaps (UnfoldOptions::restart_kick_swaps), every fresh_restart_every-th
// restart from a fresh start tree. With restarts made frequent (a short stall limit), fresh
// restarts throw the progress away and need more nets; kicked restarts keep it. Statistical
// over seeds (deterministic: one worker, a count budget); every net found is certified again.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

#include "foldkit/unfold/unfold.hpp"
#include "search_tests.hpp"
#include "shared_model.hpp"

namespace foldkit {
namespace {

struct Tally {
  int found = 0;
  std::int64_t nets = 0;  // all seeds; a seed not found counts the whole budget
};

// `stall_moves` 0: the default.
Tally search(const TriangleMesh& mesh, int kick_swaps, int seeds, std::int64_t budget, bool aimed = false,
             int stall_moves = 30) {
  Tally t;
  for (int s = 1; s <= seeds; ++s) {
    UnfoldOptions o = test::budgeted_search(static_cast<std::uint64_t>(s), budget);
    if (stall_moves > 0) o.stall_moves = stall_moves;
    o.restart_kick_swaps = kick_swaps;
    o.restart_kick_min_faces = 0;  // the default leaves meshes under 500 faces as they were
    o.restart_kick_aimed = aimed;
    o.restart_kick_aimed_min_faces = 0;  // the default aims them from 1,500 faces on
    const UnfoldResult r = unfold_mesh(mesh, o);
    t.nets += r.evaluations;
    if (r.status != Outcome::Found) continue;
    ++t.found;
    EXPECT_EQ(certify_path(r.net, o.path).verdict.status, PathVerdict::Status::Free) << "seed " << s;
  }
  return t;
}

TEST(UnfoldRestarts, KickedRestartsFromTheBestTreeNeedFewerNetsThanFreshOnes) {
  const std::optional<TriangleMesh> organ = test::simplified_shared_model("organs/kidney_left.obj", 300);
  if (!organ) GTEST_SKIP() << "organs/kidney_left.obj not present";
  const TriangleMesh& mesh = *organ;
  const Tally fresh = search(mesh, 0, 8, 6000);
  const Tally kicked = search(mesh, 8, 8, 6000, false);
  std::printf("fresh restarts: %d of 8 found, %lld nets; kicked: %d of 8, %lld nets\n", fresh.found,
              static_cast<long long>(fresh.nets), kicked.found, static_cast<long long>(kicked.nets));
  EXPECT_GE(kicked.found, fresh.found);
  EXPECT_GE(kicked.found, 7);
  EXPECT_LT(2 * kicked.nets, fresh.nets);
}

// Kicks aimed at the best tree's colliding pairs (UnfoldOptions::restart_kick_aimed) against
// kicks on random creases: the same seeds and budget, at 500 faces (where kicks begin; the default
// aims them from 1,500 faces, too slow for a test) with the default stall limit.
TEST(UnfoldRestarts, KicksAimedAtTheCollidingPairsNeedFewerNetsThanRandomOnes) {
  const std::optional<TriangleMesh> organ = test::simplified_shared_model("organs/kidney_left.obj", 500);
  if (!organ) GTEST_SKIP() << "organs/kidney_left.obj not present";
  const Tally random = search(*organ, 8, 8, 20000, false, 0);
  const Tally aimed = search(*organ, 8, 8, 20000, true, 0);
  std::printf("random kicks: %d of 8 found, %lld nets; aimed: %d of 8, %lld nets\n", random.found,
              static_cast<long long>(random.nets), aimed.found, static_cast<long long>(aimed.nets));
  EXPECT_GE(aimed.found, random.found);
  EXPECT_LT(aimed.nets, random.nets);
}

}  // namespace
}  // namespace foldkit
