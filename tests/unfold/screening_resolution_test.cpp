// The search's screening raises its samples when the certified check finds a collision that
// every sample missed (issue 19). With one sample the screening tests nothing at all, so every
// overlap-free net reaches the certified check until the samples are raised: the search must
// still end on certified nets, and stay deterministic per seed with one worker.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/unfold/unfold.hpp"
#include "test_meshes.hpp"

namespace foldkit {
namespace {

UnfoldOptions coarse_screening(std::uint64_t seed) {
  UnfoldOptions o;
  o.seed = seed;
  o.jobs = 1;
  o.screening_samples = 1;
  o.slit_seconds = 0;
  o.polish_seconds = 0;
  return o;
}

bool certified_free(const Net& net) {
  return certify_path(net, FoldPath::Linear).verdict.status == PathVerdict::Status::Free;
}

TEST(ScreeningResolution, Bunny128FromOneSampleFindsCertifiedNetsInFourOfFiveSeeds) {
  const std::string path = std::string(FOLDKIT_SHARED_MODELS) + "/paper/bunny-128.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const TriangleMesh mesh = prepare_closed_mesh(load_mesh(path), path);
  int ok = 0;
  for (std::uint64_t s = 1; s <= 5; ++s) {
    const UnfoldResult r = unfold_mesh(mesh, coarse_screening(s));
    // Judged by an independent certified check, not by the search's own status.
    if (certified_free(r.net)) ++ok;
  }
  EXPECT_GE(ok, 4);
}

TEST(ScreeningResolution, RaisedSamplesKeepTheSameNetPerSeed) {
  const TriangleMesh mesh = test::l_prism_mesh();
  for (std::uint64_t s = 1; s <= 3; ++s) {
    const UnfoldResult a = unfold_mesh(mesh, coarse_screening(s));
    const UnfoldResult b = unfold_mesh(mesh, coarse_screening(s));
    ASSERT_TRUE(certified_free(a.net)) << "seed " << s;
    EXPECT_EQ(a.net.parent, b.net.parent) << "seed " << s;
    EXPECT_EQ(a.evaluations, b.evaluations) << "seed " << s;
  }
}

}  // namespace
}  // namespace foldkit
