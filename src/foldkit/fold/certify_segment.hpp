// Certified collision check of one straight segment in hinge-angle space, the motion validator
// of the planner (plan_folding.hpp): q(s) = q0 + s (q1 - q0), s in [0,1], every hinge turning
// at its own constant rate. certify_path proves the two fixed paths (linear, uniform) from the
// flat to the folded state; a planner's segments join arbitrary configurations, so this proves
// any such segment free by conservative advancement with the same articulated speed bounds
// (Schwarzer, Saha & Latombe 2005; docs/foldability.md):
//  - a point x of face a moves, relative to the frame of the lowest common ancestor c of a and b,
//    no faster than sum over the hinges g between c and a of |dq_g| * |x - m_g| (m_g a point of
//    g's hinge), and |x - m_g| <= chain length from m_g to m_a + reach of a; for faces that share
//    a net vertex V every hinge between them passes through V, so |x - V| bounds the lever;
//  - each pair of faces is proven apart up to s + (distance - tolerance) / (v_a + v_b) and
//    re-tested only then (pairs remember how long they are proven apart);
//  - faces that share a net vertex V are first tested by their corner arcs on a sphere round V
//    (as certify_path's wedge test): hinges through V turn directions from V at most at the
//    summed hinge rate, so an angular gap g stays open for g / rate. The arcs are shortened by
//    asin(shrink / corner distance) at both ends, so disjoint arcs imply disjoint shrunk faces;
//    without this such pairs, a shrink apart, would need ~1e4 distance steps per segment.
// Collision semantics are those of ConfigurationChecker: faces shrunk inwards, hinge neighbours
// and faces of different pieces never tested. A pair closer than the contact tolerance counts
// as colliding (conservative); a check that needs more pair tests than its budget is Unknown.
#pragma once

#include <cstdint>
#include <vector>

#include "foldkit/fold/articulated_net.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

struct SegmentCertifyOptions {
  double shrink_relative = 1e-4;             // inward face offset, fraction of the bbox diagonal
  double contact_tolerance_relative = 1e-6;  // closer than this (fraction of the diagonal) collides
  std::int64_t max_pair_tests = 2'000'000;   // Unknown beyond this many tests + poses per segment
};

struct SegmentVerdict {
  enum class Status { Free, Collides, Unknown };
  Status status = Status::Unknown;
  double s = 0;  // where the collision was seen (or where the budget ran out)
  int face_a = -1, face_b = -1;
  std::int64_t pair_tests = 0;  // narrow-phase (triangle distance) tests
  std::int64_t steps = 0;       // poses computed
};
const char* to_string(SegmentVerdict::Status s);

// Built once per net, then certifies any number of segments (thread-compatible: certify() is
// const and keeps its scratch space per thread). Configurations have one angle per hinge; hinge i
// turns the i-th non-root face in face order (as ConfigurationChecker), 0 = flat.
class SegmentCertifier {
 public:
  explicit SegmentCertifier(const Net& net, const SegmentCertifyOptions& options = {});
  int num_hinges() const { return static_cast<int>(hinge_face_.size()); }
  const std::vector<int>& hinge_faces() const { return hinge_face_; }
  SegmentVerdict certify(const double* q0, const double* q1) const;

 private:
  struct Pair {
    int a, b, c;                      // faces and their lowest common ancestor
    int shared_vertex = -1;           // corner index in a of a net vertex shared with b, else -1
    double lever_a = 0, lever_b = 0;  // |x - V| bounds when they share net vertex V
    Vec3 ua, wa, ub, wb;              // shortened corner arcs at V (unit, rest frame)
  };
  void pose(const double* q0, const double* dq, double s, std::vector<Rigid>& rigid, std::vector<Triangle3>& out) const;
  void hinge_rate_sums(const double* q0, const double* q1, std::vector<double>& dq, std::vector<double>& W,
                       std::vector<double>& U) const;
  void pair_speed_bounds(const std::vector<double>& W, const std::vector<double>& U, std::vector<double>& rate,
                         std::vector<double>& turn) const;
  bool prove_apart(const Pair& p, double s, const std::vector<Rigid>& rigid, const std::vector<Triangle3>& tri,
                   double rate, double turn, double& proven, SegmentVerdict& v) const;
  SegmentCertifyOptions o_;
  ArticulatedNet an_;
  std::vector<int> hinge_face_, hinge_of_face_;
  std::vector<Pair> pairs_;
  std::vector<double> radius_;  // of each shrunk face about its centroid
  std::vector<Vec3> centre_;    // centroid of each shrunk face (rest frame)
  double tol_ = 0;
};

}  // namespace foldkit
