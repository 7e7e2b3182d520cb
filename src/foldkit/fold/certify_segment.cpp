#include "foldkit/fold/certify_segment.hpp"

#include "foldkit/fold/corner_arcs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foldkit {

namespace {

// A pair's proof that never runs out.
constexpr double kDone = std::numeric_limits<double>::infinity();

Vec3 rotate(const Rigid& m, Vec3 p) {
  return {m.R[0] * p.x + m.R[1] * p.y + m.R[2] * p.z, m.R[3] * p.x + m.R[4] * p.y + m.R[5] * p.z,
          m.R[6] * p.x + m.R[7] * p.y + m.R[8] * p.z};
}

}  // namespace

const char* to_string(SegmentVerdict::Status s) {
  switch (s) {
    case SegmentVerdict::Status::Free: return "free";
    case SegmentVerdict::Status::Collides: return "collides";
    case SegmentVerdict::Status::Unknown: return "unknown";
  }
  return "?";
}

SegmentCertifier::SegmentCertifier(const Net& net, const SegmentCertifyOptions& o)
    : o_(o), an_(make_articulated_net(net, 0.0)) {
  const double shrink_mm = o.shrink_relative * an_.size;
  an_ = make_articulated_net(net, shrink_mm);
  tol_ = o.contact_tolerance_relative * an_.size;
  const int n = an_.num_faces;
  hinge_of_face_.assign(n, -1);
  for (int f = 0; f < n; ++f)
    if (an_.parent[f] >= 0) {
      hinge_of_face_[f] = static_cast<int>(hinge_face_.size());
      hinge_face_.push_back(f);
    }
  centre_.resize(n);
  radius_.resize(n);
  for (int f = 0; f < n; ++f) {
    const Triangle3& t = an_.shrunk[f];
    centre_[f] = (1.0 / 3.0) * (t[0] + t[1] + t[2]);
    radius_[f] = std::max({norm(t[0] - centre_[f]), norm(t[1] - centre_[f]), norm(t[2] - centre_[f])});
  }
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (an_.parent[a] == b || an_.parent[b] == a || an_.piece[a] != an_.piece[b]) continue;
      Pair p{a, b, an_.lca(a, b), -1, 0, 0, {}, {}, {}, {}};  // every member named: -Wmissing-field-initializers
      for (int i = 0; i < 3 && p.shared_vertex < 0; ++i)
        for (int j = 0; j < 3; ++j)
          if (an_.net_vertex[a][i] == an_.net_vertex[b][j]) {
            // Every hinge between a and b turns about an axis through this vertex.
            p.shared_vertex = i;
            const Vec3 va = an_.rest[a][i], vb = an_.rest[b][j];
            for (int k = 0; k < 3; ++k) {
              p.lever_a = std::max(p.lever_a, norm(an_.rest[a][k] - va));
              p.lever_b = std::max(p.lever_b, norm(an_.rest[b][k] - vb));
            }
            // A shrunk face lies inside its corner sector narrowed by asin(shrink / r) (r the
            // farthest corner), so arcs narrowed that much and disjoint prove the pair apart.
            const double eps = 0.999 * std::asin(std::min(1.0, shrink_mm / std::max(p.lever_a, p.lever_b)));
            corner_arc(an_.rest[a], i, eps, p.ua, p.wa);
            corner_arc(an_.rest[b], j, eps, p.ub, p.wb);
            break;
          }
      pairs_.push_back(p);
    }
}

void SegmentCertifier::pose(const double* q0, const double* dq, double s, std::vector<Rigid>& rigid,
                            std::vector<Triangle3>& out) const {
  an_.pose_with(
      [&](int f) {
        const int h = hinge_of_face_[f];
        return q0[h] + s * dq[h] - an_.theta[f];
      },
      rigid);
  out.resize(an_.num_faces);
  for (int f = 0; f < an_.num_faces; ++f) out[f] = transform(rigid[f], an_.shrunk[f]);
}

// dq: each hinge's rate along the segment; W(f): summed hinge rates from the root down to f;
// U(f): the same weighted by chain length.
inline void SegmentCertifier::hinge_rate_sums(const double* q0, const double* q1, std::vector<double>& dq,
                                              std::vector<double>& W, std::vector<double>& U) const {
  const int n = an_.num_faces, h = num_hinges();
  dq.resize(h);
  for (int i = 0; i < h; ++i) dq[i] = q1[i] - q0[i];
  W.assign(n, 0);
  U.assign(n, 0);
  for (int f : an_.order) {
    const int p = an_.parent[f];
    if (p < 0) continue;
    const double w = std::abs(dq[hinge_of_face_[f]]);
    W[f] = W[p] + w;
    U[f] = U[p] + w * an_.chain_length[f];
  }
}

// For each pair: rate, how fast its faces can approach each other (per unit of s), and turn,
// how fast directions from a shared vertex V can turn.
inline void SegmentCertifier::pair_speed_bounds(const std::vector<double>& W, const std::vector<double>& U,
                                                std::vector<double>& rate, std::vector<double>& turn) const {
  auto speed = [&](const Pair& p) {
    auto one = [&](int x, double lever) {
      const double dw = W[x] - W[p.c];
      double s = (an_.chain_length[x] + an_.reach[x]) * dw - (U[x] - U[p.c]);
      if (p.shared_vertex >= 0) s = std::min(s, lever * dw);
      return std::max(0.0, s);
    };
    return one(p.a, p.lever_a) + one(p.b, p.lever_b);
  };
  for (size_t i = 0; i < pairs_.size(); ++i) {
    const Pair& p = pairs_[i];
    rate[i] = speed(p);
    turn[i] = (W[p.a] - W[p.c]) + (W[p.b] - W[p.c]);  // bound on how fast directions from V turn
  }
}

// Tests pair p in the pose at s (rigid, tri): `proven` becomes the s up to which it is proven
// apart; false, with the collision in v, when it is within the contact tolerance.
inline bool SegmentCertifier::prove_apart(const Pair& p, double s, const std::vector<Rigid>& rigid,
                                          const std::vector<Triangle3>& tri, double rate, double turn, double& proven,
                                          SegmentVerdict& v) const {
  if (p.shared_vertex >= 0) {
    const double gap =
        arc_gap(rotate(rigid[p.a], p.ua), rotate(rigid[p.a], p.wa), rotate(rigid[p.b], p.ub), rotate(rigid[p.b], p.wb));
    if (gap > 1e-9) {
      proven = turn > 0 ? s + (gap - 0.5e-9) / turn : kDone;
      return true;
    }
  }
  // Bounding spheres first; the triangle distance only when they are close.
  const Vec3 ca = (1.0 / 3.0) * (tri[p.a][0] + tri[p.a][1] + tri[p.a][2]);
  const Vec3 cb = (1.0 / 3.0) * (tri[p.b][0] + tri[p.b][1] + tri[p.b][2]);
  double d = norm(ca - cb) - radius_[p.a] - radius_[p.b];
  if (d <= std::max(tol_, 0.25 * (radius_[p.a] + radius_[p.b]))) {
    d = triangle_distance(tri[p.a], tri[p.b]);
    ++v.pair_tests;
  }
  if (d <= tol_) {
    v.status = SegmentVerdict::Status::Collides;
    v.s = s;
    v.face_a = p.a;
    v.face_b = p.b;
    return false;
  }
  proven = rate > 0 ? s + (d - 0.5 * tol_) / rate : kDone;
  return true;
}

SegmentVerdict SegmentCertifier::certify(const double* q0, const double* q1) const {
  SegmentVerdict v;
  thread_local std::vector<double> dq, W, U, proven;
  thread_local std::vector<Triangle3> tri;
  thread_local std::vector<Rigid> rigid;
  hinge_rate_sums(q0, q1, dq, W, U);
  std::vector<double> rate(pairs_.size()), turn(pairs_.size());
  pair_speed_bounds(W, U, rate, turn);

  proven.assign(pairs_.size(), 0.0);
  double s = 0, previous = 0;
  while (true) {
    pose(q0, dq.data(), s, rigid, tri);
    ++v.steps;
    // Test every pair whose proof ends before s + window (early re-tests are sound) so that
    // pairs expiring at nearly the same time share one pose.
    const double window = 0.5 * (s - previous);
    double next = kDone;
    for (size_t i = 0; i < pairs_.size(); ++i) {
      if (proven[i] <= s + window && !prove_apart(pairs_[i], s, rigid, tri, rate[i], turn[i], proven[i], v)) return v;
      next = std::min(next, proven[i]);
    }
    if (next >= 1.0) break;
    if (v.pair_tests + v.steps > o_.max_pair_tests) {
      v.status = SegmentVerdict::Status::Unknown;
      v.s = s;
      return v;
    }
    previous = s;
    s = next;
  }
  v.status = SegmentVerdict::Status::Free;
  v.s = 1;
  return v;
}

}  // namespace foldkit
