// Certified collision checks of a whole folding path t in [0,1] (linear or uniform). A net is
// called free only when every t is proven free: exact 2D overlap test of the flat state, then
// conservative advancement with articulated speed bounds (Schwarzer, Saha & Latombe 2005), with
// wedge tests for faces that share a net vertex. See docs/foldability.md.
#pragma once

#include <cstdint>
#include <vector>

#include "foldkit/fold/articulated_net.hpp"
#include "foldkit/net/net.hpp"
#include "foldkit/progress.hpp"
#include "foldkit/stop.hpp"

namespace foldkit {

struct CertifyOptions {
  // Faces closer than this (fraction of the mesh's bounding-box diagonal) count as colliding.
  double contact_tolerance_relative = 1e-6;
  // Faces that meet only at t = 1 (they share a mesh vertex or edge across a cut) are tested
  // shrunk inwards by this fraction of the diagonal (at most a quarter of their inradius), so
  // that closing the model is not a collision. Penetrations shallower than this are not seen.
  double face_shrink_relative = 1e-4;
  // Faces around one net vertex are tested by their corner arcs on a sphere round the vertex;
  // arcs are shortened by this angle at both ends (the fan closes exactly at t = 1).
  double wedge_shrink_rad = 1e-3;
  // Floating-point margin subtracted from every distance (fraction of the diagonal).
  double rounding_margin_relative = 1e-10;
  // Stop at the first collision (fast rejection). When false, keep going and count every
  // colliding pair (up to max_colliding_pairs) — the search uses the count as a fitness.
  bool stop_at_first_collision = true;
  int max_colliding_pairs = 1 << 30;
  // Resolution limit: an interval shorter than this that still cannot be certified ends the
  // check with status Unknown (never Free).
  double min_interval = 1e-9;
  // budget: certified time intervals (Unknown, out of budget, beyond it); seconds / deadline:
  // Unknown (out of budget) past them; cancel: Unknown (cancelled). The verdict's `stopped` says which.
  Stop stop = Stop::limits(0, 50'000'000);
};

struct Collision {
  int face_a = -1, face_b = -1;
  double time = 0;  // path parameter where the checker saw them within tolerance
};

struct CertifyResult {
  PathVerdict verdict;
  std::vector<std::pair<int, int>> flat_overlaps;  // when the flat state overlaps (time 0)
  std::vector<Collision> collisions;               // distinct pairs, in order found
  std::int64_t pair_tests = 0;                     // narrow-phase distance/wedge tests
};

CertifyResult certify_path(const Net& net, FoldPath path, const CertifyOptions& options = {});
// The articulated net with the face shrink of `options` applied.
ArticulatedNet articulated_net_for(const Net& net, const CertifyOptions& options);

// Baseline: the same collision semantics checked only at t = k / samples (not a proof).
CertifyResult sample_path(const Net& net, FoldPath path, int samples, const CertifyOptions& options = {});
CertifyResult sample_path(const Net& net, const ArticulatedNet& an, FoldPath path, int samples,
                          const CertifyOptions& options);
// Same, reusing a precomputed articulated net (its shrink must match options).
CertifyResult certify_path(const Net& net, const ArticulatedNet& an, FoldPath path, const CertifyOptions& options);

// How a screening search samples (issue 19). A search that only needs to know whether a net is
// worse than its current one stops at options.max_colliding_pairs (which sampling honours:
// the count it returns is then a lower bound) and tests first the sample times where the
// current net collided, where a neighbouring net most likely collides too.
//
// Incremental screening: a net one swap away from a net already sampled keeps, on either side
// of the swapped creases, the same relative poses at every t (the tree path between two faces
// of one side is unchanged, and a hinge's angle does not depend on its direction), so a pair of
// faces of one side collides at a sample exactly when it did before (up to rounding: the pose
// is only computed from another root). With `group` set (per face: the side, or -1 for faces
// round the swapped creases, whose net vertices and pair kinds may change), only pairs across
// sides or with a -1 face are tested, and `known` (the earlier net's sampled collisions within
// one side, which the caller vouches for) count as found. Screening only: certify_path never
// takes this shortcut.
struct SampleOrder {
  std::vector<int> first;                   // sample indices k (t = k / samples) to test first, in this order
  bool flat_known_free = false;             // the caller has already found no flat overlap: skip that test
  const std::vector<int>* group = nullptr;  // per face; null: test every pair
  std::vector<Collision> known;             // with `group`: collisions within one side, taken as found
  // Only some of the samples (issue 19, the endgame at 2,000 faces): k is tested when it is a
  // multiple of coarse_step or k >= dense_from, i.e. every coarse_step-th sample up to dense_from
  // and every sample from there to t = 1. 1: every k.
  int coarse_step = 1;
  int dense_from = 0;
  bool tests(int k) const { return coarse_step <= 1 || k % coarse_step == 0 || k >= dense_from; }
};
CertifyResult sample_path(const Net& net, const ArticulatedNet& an, FoldPath path, int samples,
                          const CertifyOptions& options, const SampleOrder& order);

// The sides of SampleOrder::group between the same mesh's net with tree `before` (parent per
// face) and `an`: components of the creases the two trees share; faces round a vertex of a
// crease in only one of them get -1. (On the uniform path the caller must also check that the
// top hinge angle is the same: every hinge's timing depends on it.)
std::vector<int> screening_groups(const TriangleMesh& mesh, const std::vector<std::vector<int>>& vertex_faces,
                                  const std::vector<int>& before, const ArticulatedNet& an);
// vertex -> the faces round it, for screening_groups.
std::vector<std::vector<int>> faces_around_vertices(const TriangleMesh& mesh);

}  // namespace foldkit
