#include "foldkit/fold/certify_path.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "foldkit/fold/corner_arcs.hpp"
#include "foldkit/net/flat_overlap.hpp"

namespace foldkit {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

enum class PairKind : std::uint8_t { General, TouchAtEnd, Wedge };

struct Pair {
  int a, b;
  int c;  // lowest common ancestor
  PairKind kind;
  int va = -1, vb = -1;  // corner index of the shared net vertex in a and b (Wedge)
};

class Certifier {
 public:
  Certifier(const Net& net, const ArticulatedNet& an, FoldPath path, const CertifyOptions& o)
      : net_(net), an_(an), path_(path), o_(o) {
    tol_ = o.contact_tolerance_relative * an.size;
    margin_ = o.rounding_margin_relative * an.size;
    n_ = an.num_faces;
    theta_sum_.resize(n_);
    lambda_sum_.resize(n_);
    world_.resize(n_);
    needed_.assign(n_, 0);
    omega_.resize(n_);
    v0_.resize(n_);
    if (path == FoldPath::Uniform && an.max_abs_theta > 0) {
      for (int f = 0; f < n_; ++f)
        if (an.parent[f] >= 0) stop_times_.push_back(std::abs(an.theta[f]) / an.max_abs_theta);
      std::sort(stop_times_.begin(), stop_times_.end());
    }
    axis_point_.resize(n_);
    axis_dir_.resize(n_);
    centre_.resize(n_);
    radius_.resize(n_);
    arc_u_.resize(n_);
    arc_w_.resize(n_);
    for (int f = 0; f < n_; ++f) {
      const Triangle3& t = an.rest[f];
      for (int k = 0; k < 3; ++k) corner_arc(t, k, o.wedge_shrink_rad, arc_u_[f][k], arc_w_[f][k]);
      centre_[f] = (1.0 / 3.0) * (t[0] + t[1] + t[2]);
      radius_[f] = std::max({norm(t[0] - centre_[f]), norm(t[1] - centre_[f]), norm(t[2] - centre_[f])});
    }
    speed_.resize(n_);
  }

  CertifyResult run() {
    const auto start = std::chrono::steady_clock::now();
    CertifyResult res;
    FlatOverlapOptions fo;
    res.flat_overlaps = flat_overlaps(net_, fo);
    if (!res.flat_overlaps.empty()) {
      for (const auto& [a, b] : res.flat_overlaps) res.collisions.push_back({a, b, 0.0});
      res.verdict.status = PathVerdict::Status::Collides;
      res.verdict.face_a = res.flat_overlaps.front().first;
      res.verdict.face_b = res.flat_overlaps.front().second;
      res.verdict.time = 0;
      res.verdict.colliding_pairs = static_cast<int>(res.flat_overlaps.size());
      res.verdict.note = "flat layout overlaps";
      if (o_.stop_at_first_collision) {
        finish(res, start);
        return res;
      }
      for (const auto& [a, b] : res.flat_overlaps) colliding_.push_back(key(a, b));
      std::sort(colliding_.begin(), colliding_.end());
    }
    sweep_path();
    res.pair_tests = pair_tests_;
    for (const Collision& c : collisions_) res.collisions.push_back(c);
    if (!res.collisions.empty()) {
      res.verdict.status = PathVerdict::Status::Collides;
      // Earliest collision first.
      const auto first = std::min_element(res.collisions.begin(), res.collisions.end(),
                                          [](const Collision& x, const Collision& y) { return x.time < y.time; });
      res.verdict.face_a = first->face_a;
      res.verdict.face_b = first->face_b;
      res.verdict.time = first->time;
      res.verdict.colliding_pairs = static_cast<int>(res.collisions.size());
      if (res.verdict.note.empty() && !unknown_note_.empty()) res.verdict.note = unknown_note_;
    } else if (!unknown_note_.empty()) {
      res.verdict.status = PathVerdict::Status::Unknown;
      res.verdict.stopped = unknown_outcome_;
      res.verdict.note = unknown_note_;
      res.verdict.face_a = unknown_pair_.first;
      res.verdict.face_b = unknown_pair_.second;
      res.verdict.time = unknown_time_;
    } else {
      res.verdict.status = PathVerdict::Status::Free;
    }
    finish(res, start);
    return res;
  }

  // Dense sampling with the same pair semantics: t = k / samples, k = 1..samples-1, plus the
  // exact flat check at t = 0. Proves nothing between samples (the baseline and the oracle's
  // cheap twin).
  CertifyResult run_sampled(int samples, const SampleOrder& order) {
    const auto start = std::chrono::steady_clock::now();
    CertifyResult res;
    if (!order.flat_known_free) res.flat_overlaps = flat_overlaps(net_, FlatOverlapOptions{});
    for (const auto& [a, b] : res.flat_overlaps) {
      res.collisions.push_back({a, b, 0.0});
      colliding_.push_back(key(a, b));
    }
    if (order.group && static_cast<int>(order.group->size()) == n_) {
      group_ = order.group->data();
      mark_outside_largest_side();
    }
    std::sort(colliding_.begin(), colliding_.end());
    if (group_)
      for (const Collision& c : order.known)
        if (!already_colliding(c.face_a, c.face_b)) {  // each pair once (a flat overlap may be known too)
          res.collisions.push_back(c);
          colliding_.insert(std::upper_bound(colliding_.begin(), colliding_.end(), key(c.face_a, c.face_b)),
                            key(c.face_a, c.face_b));
        }
    // The caller's sample indices first, then the others in time order; each once.
    std::vector<int> ks;
    std::vector<char> taken(static_cast<size_t>(std::max(samples, 1)), 0);
    for (int k : order.first)
      if (k >= 1 && k < samples && !taken[k] && order.tests(k)) taken[k] = 1, ks.push_back(k);
    for (int k = 1; k < samples; ++k)
      if (!taken[k] && order.tests(k)) ks.push_back(k);
    const size_t cap = static_cast<size_t>(std::max(1, o_.max_colliding_pairs));
    auto full = [&] { return res.collisions.size() >= cap || (!res.collisions.empty() && o_.stop_at_first_collision); };
    std::vector<int> candidates;
    for (int k : ks) {
      if (full()) break;
      const double t = static_cast<double>(k) / samples;
      prepare(t, t);
      candidates.clear();
      broad_phase(0.0, kInfinity, candidates, static_cast<size_t>(-1));
      ++intervals_;
      for (int i : candidates) {
        const Pair& p = pairs_[i].p;
        if (already_colliding(p.a, p.b)) continue;
        double safe = 0;
        if (test(p, 0.0, safe) == Outcome::Collides) {
          record(p, t);
          res.collisions.push_back(collisions_.back());
          if (full()) break;
        }
      }
    }
    res.pair_tests = pair_tests_;
    res.verdict.status = res.collisions.empty() ? PathVerdict::Status::Free : PathVerdict::Status::Collides;
    if (!res.collisions.empty()) {
      res.verdict.face_a = res.collisions.front().face_a;
      res.verdict.face_b = res.collisions.front().face_b;
      res.verdict.time = res.collisions.front().time;
      res.verdict.colliding_pairs = static_cast<int>(res.collisions.size());
    }
    res.verdict.note = "sampled (" + std::to_string(samples) + " samples): not a proof";
    finish(res, start);
    return res;
  }

 private:
  struct BoxF {
    float lo[3], hi[3];
  };

  static std::uint64_t key(int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
  }

  void finish(CertifyResult& res, std::chrono::steady_clock::time_point start) {
    res.verdict.intervals = intervals_;
    res.verdict.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  bool done() const {
    if (!unknown_note_.empty()) return true;
    if (o_.stop_at_first_collision && !collisions_.empty() && stop_now_) return true;
    return static_cast<int>(collisions_.size()) >= o_.max_colliding_pairs;
  }

  bool already_colliding(int a, int b) const {
    if (colliding_.empty()) return false;
    return std::binary_search(colliding_.begin(), colliding_.end(), key(a, b));
  }

  // Pose, per-face speed prefix sums on [t0, t1] at the midpoint.
  // `pairs` (optional): only these pairs will be tested, so only their faces and ancestors
  // need a pose (deep in the bisection few pairs are left open).
  void prepare(double t0, double t1, const std::vector<int>* pairs = nullptr) {
    const double tm = 0.5 * (t0 + t1);
    const bool subset = pairs && pairs->size() * 4 < static_cast<size_t>(n_);
    if (subset) {
      ++epoch_;
      for (int i : *pairs)
        for (int f : {pairs_[i].p.a, pairs_[i].p.b})
          for (int g = f; g >= 0 && needed_[g] != epoch_; g = an_.parent[g]) needed_[g] = epoch_;
    }
    // Joint rates are constant on the interval unless a uniform-path hinge stops inside it;
    // only then does the first-order (velocity) bound below apply.
    rates_constant_ = true;
    taylor_reach_ = kInfinity;
    if (path_ == FoldPath::Uniform) {
      auto it = std::upper_bound(stop_times_.begin(), stop_times_.end(), t0);
      rates_constant_ = it == stop_times_.end() || *it >= t1;
      // Constant-rate (Taylor) bounds hold up to the next hinge stop.
      if (it != stop_times_.end()) taylor_reach_ = *it - tm;
    }
    for (int f : an_.order) {
      if (subset && needed_[f] != epoch_) continue;
      const int p = an_.parent[f];
      if (p < 0) world_[f] = Rigid{};
      else an_.compose_hinge(f, (an_.progress(path_, f, tm) - 1.0) * an_.theta[f], world_);
      if (p < 0) {
        theta_sum_[f] = 0;
        lambda_sum_[f] = 0;
        omega_[f] = Vec3{};
        v0_[f] = Vec3{};
      } else {
        const double w = an_.rate(path_, f, t0, t1);
        theta_sum_[f] = theta_sum_[p] + w;
        lambda_sum_[f] = lambda_sum_[p] + w * an_.chain_length[f];
      }
      // Speed of F's points relative to its piece root.
      speed_[f] = (an_.chain_length[f] + an_.reach[f]) * theta_sum_[f] - lambda_sum_[f];
      // The hinge to the parent, posed (fixed in the parent's frame).
      if (p >= 0) {
        const Rigid& m = world_[p];
        const Vec3 d = an_.axis_dir[f];
        axis_point_[f] = m.apply(an_.axis_point[f]);
        axis_dir_[f] = Vec3{m.R[0] * d.x + m.R[1] * d.y + m.R[2] * d.z, m.R[3] * d.x + m.R[4] * d.y + m.R[5] * d.z,
                            m.R[6] * d.x + m.R[7] * d.y + m.R[8] * d.z};
        // Twist (angular velocity, velocity at the origin) relative to the root: velocities of
        // the hinge chain add up. The hinge angle is (s - 1) theta, so its rate is theta * ds/dt.
        const double signed_rate = an_.theta[f] >= 0 ? an_.rate(path_, f, t0, t1) : -an_.rate(path_, f, t0, t1);
        omega_[f] = omega_[p] + signed_rate * axis_dir_[f];
        v0_[f] = v0_[p] - signed_rate * cross(axis_dir_[f], axis_point_[f]);
      }
    }
  }

  // Displacement bound of f's points relative to ancestor `anc` within r of the midpoint when
  // the joint rates are constant: |v(tm)| r + (Theta V) r^2, with v the exact velocity of f's
  // corners at the midpoint (twist difference) and 2 Theta V a bound on their acceleration.
  // Adds |v(tm)| to `lin` and Theta V to `quad`.
  void taylor_terms(int f, int anc, const Triangle3& posed, double& lin, double& quad) const {
    const Vec3 w = omega_[f] - omega_[anc], c = v0_[f] - v0_[anc];
    double v = 0;
    for (const Vec3& q : posed) v = std::max(v, norm(cross(w, q) + c));
    lin += v;
    quad += (theta_sum_[f] - theta_sum_[anc]) * relative_speed(f, anc);
  }

  // Speed bound of face f's points relative to ancestor `anc` within r of the midpoint:
  // sum over hinges j in (anc, f] of rate_j * (distance of f's corners from axis j at the
  // midpoint + how far they can move relative to that axis in r) = b + a r. Adds b and a.
  // Returns false when the chain is too long to be worth it (use the chain bound).
  bool lever_speed(int f, int anc, double& b, double& a) const {
    if (an_.depth[f] - an_.depth[anc] > 48) return false;
    const Triangle3 t = transform(world_[f], an_.rest[f]);
    for (int j = f; j != anc; j = an_.parent[j]) {
      const double w = theta_sum_[j] - theta_sum_[an_.parent[j]];
      if (w <= 0) continue;
      const Vec3 p = axis_point_[j], e = axis_dir_[j];
      double r = 0;
      for (const Vec3& q : t) r = std::max(r, norm(cross(q - p, e)));
      b += w * r;
      a += w * relative_speed(f, j);
    }
    return true;
  }

  // Largest r with a r^2 + b r <= c (a, b >= 0, c > 0): how far from the midpoint a distance
  // c is proven to last under a quadratic displacement bound.
  static double proven_radius(double a, double b, double c) {
    if (c <= 0) return 0;
    const double disc = b * b + 4 * a * c;
    const double den = b + std::sqrt(disc);
    return den > 0 ? (1 - 1e-12) * 2 * c / den : kInfinity;
  }

  double relative_speed(int f, int anc) const {
    return (an_.chain_length[f] + an_.reach[f]) * (theta_sum_[f] - theta_sum_[anc]) -
           (lambda_sum_[f] - lambda_sum_[anc]);
  }

  bool classify(int a, int b, Pair& p) const {
    if (an_.piece[a] != an_.piece[b]) return false;
    if (an_.parent[a] == b || an_.parent[b] == a) return false;  // hinge neighbours meet only at +-pi
    p.a = a;
    p.b = b;
    p.c = an_.lca(a, b);
    p.kind = PairKind::General;
    const Face& fa = net_.mesh.faces[a];
    const Face& fb = net_.mesh.faces[b];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (an_.net_vertex[a][i] == an_.net_vertex[b][j]) {
          p.kind = PairKind::Wedge;
          p.va = i;
          p.vb = j;
          return true;
        }
        if (fa[i] == fb[j]) p.kind = PairKind::TouchAtEnd;
      }
    return true;
  }

  enum class Outcome { Free, Open, Collides };

  // Tests a pair on [tm - h, tm + h]. When Free, `safe` is how far from the midpoint the pair
  // is proven apart (>= h; every speed bound here holds from the interval's start to t = 1,
  // since hinge rates never grow along either path), so later intervals can skip the pair.
  Outcome test(const Pair& p, double h, double& safe) {
    ++pair_tests_;
    safe = 0;
    if (p.kind == PairKind::Wedge) {
      if (h == 0) return wedges_cross(p) ? Outcome::Collides : Outcome::Free;
      Vec3 u1, w1, u2, w2;
      posed_arc(p.a, p.va, u1, w1);
      posed_arc(p.b, p.vb, u2, w2);
      const double gap = arc_gap(u1, w1, u2, w2) - 1e-12;
      if (gap <= 0) return Outcome::Collides;
      const double omega = (theta_sum_[p.a] - theta_sum_[p.c]) + (theta_sum_[p.b] - theta_sum_[p.c]);
      safe = proven_radius(0, omega, gap);
      if (rates_constant_) {
        // Relative rotation angle within r of the midpoint: |w_rel(tm)| r + Theta^2 r^2 / 2.
        safe = std::max(
            safe, std::min(taylor_reach_, proven_radius(0.5 * omega * omega, norm(omega_[p.a] - omega_[p.b]), gap)));
      }
      return safe > h ? Outcome::Free : Outcome::Open;
    }
    const double v = relative_speed(p.a, p.c) + relative_speed(p.b, p.c);
    // Bounding spheres first: most candidate pairs are settled without a triangle distance.
    const double centres = norm(world_[p.a].apply(centre_[p.a]) - world_[p.b].apply(centre_[p.b]));
    const double sphere_gap = centres - radius_[p.a] - radius_[p.b] - margin_ - tol_;
    if (sphere_gap > v * h) {
      safe = proven_radius(0, v, sphere_gap);
      return Outcome::Free;
    }
    const auto& ta = p.kind == PairKind::TouchAtEnd ? an_.shrunk[p.a] : an_.rest[p.a];
    const auto& tb = p.kind == PairKind::TouchAtEnd ? an_.shrunk[p.b] : an_.rest[p.b];
    const Triangle3 wa = transform(world_[p.a], ta), wb = transform(world_[p.b], tb);
    if (h == 0) return triangles_intersect(wa, wb) ? Outcome::Collides : Outcome::Free;
    const double d = triangle_distance(wa, wb) - margin_;
    if (d <= tol_) return Outcome::Collides;
    const double c = d - tol_;
    safe = proven_radius(0, v, c);
    if (rates_constant_) {
      // Velocities at the corners of the triangles measured (the shrunk ones for pairs that
      // touch at the end): the fastest point of a triangle is a corner.
      double va = 0, aa = 0, vb = 0, ab = 0;
      taylor_terms(p.a, p.c, wa, va, aa);
      taylor_terms(p.b, p.c, wb, vb, ab);
      safe = std::max(safe, std::min(taylor_reach_, proven_radius(aa + ab, va + vb, c)));
    }
    if (safe > h) return Outcome::Free;
    // The chain bound is loose for faces far apart in the tree; bound each hinge's lever arm
    // by the face's actual distance from that hinge's axis instead.
    double lb = 0, la = 0;
    if (lever_speed(p.a, p.c, lb, la) && lever_speed(p.b, p.c, lb, la)) safe = std::max(safe, proven_radius(la, lb, c));
    return safe > h ? Outcome::Free : Outcome::Open;
  }

  // Sampling only needs a yes/no: do the shortened corner arcs cross? (no trigonometry)
  bool wedges_cross(const Pair& p) const {
    Vec3 u1, w1, u2, w2;
    posed_arc(p.a, p.va, u1, w1);
    posed_arc(p.b, p.vb, u2, w2);
    const int c = arcs_cross(u1, w1, u2, w2);
    return c < 0 ? arc_gap(u1, w1, u2, w2) <= 0 : c == 1;
  }

  // Shortened corner arcs are fixed in each face's frame: rotate them, don't recompute them.
  void posed_arc(int f, int k, Vec3& u, Vec3& w) const {
    const Rigid& m = world_[f];
    auto rot = [&](Vec3 d) {
      return Vec3{m.R[0] * d.x + m.R[1] * d.y + m.R[2] * d.z, m.R[3] * d.x + m.R[4] * d.y + m.R[5] * d.z,
                  m.R[6] * d.x + m.R[7] * d.y + m.R[8] * d.z};
    };
    u = rot(arc_u_[f][k]);
    w = rot(arc_w_[f][k]);
  }

  void record(const Pair& p, double tm) {
    collisions_.push_back({std::min(p.a, p.b), std::max(p.a, p.b), tm});
    colliding_.insert(std::upper_bound(colliding_.begin(), colliding_.end(), key(p.a, p.b)), key(p.a, p.b));
  }

  // The pair table: every pair the broad phase has met, classified once per check. Open
  // addressing with linear probing; a slot holds what the broad phase needs (how long the pair
  // is proven apart, whether it counts towards the candidate limit) so that a lookup touches
  // one cache line. Hinge neighbours and pairs across pieces are filtered before any lookup.
  struct Slot {
    std::uint64_t key = 0;   // pair key + 1, 0 when empty
    float safe_until = 0;    // PairEntry::safe_until rounded down; +inf: never collides
    std::int32_t info = -1;  // (index into pairs_) * 2 + (1 if a General pair), -1 if never tested
  };

  struct PairEntry {
    Pair p;
    double safe_until = -1;  // proven apart from the interval where it was tested up to here
    size_t slot = 0;         // its slot in slots_
  };

  static size_t slot_of(std::uint64_t k, size_t mask) {
    return static_cast<size_t>((k * 0x9E3779B97F4A7C15ull) >> 20) & mask;
  }

  // Rounded towards -inf: the broad phase may skip a pair only when it is really proven apart.
  // std::nextafter(f, -inf) by the bits (a libm call was 2 % of a search at 1,000 faces).
  static float float_below(double x) {
    const float f = static_cast<float>(x);
    if (!(static_cast<double>(f) > x)) return f;
    if (f == 0) return -std::numeric_limits<float>::denorm_min();
    const auto bits = std::bit_cast<std::uint32_t>(f);
    return std::bit_cast<float>(f > 0 ? bits - 1 : bits + 1);
  }

  // The slot of pair (a, b) with key k (= key(a, b) + 1), inserted and classified if new.
  const Slot& find_or_insert(std::uint64_t k, int a, int b) {
    if (2 * (slots_used_ + 1) > slots_.size()) grow_pair_slots();
    const size_t mask = slots_.size() - 1;
    size_t i = slot_of(k, mask);
    while (slots_[i].key != 0) {
      if (slots_[i].key == k) return slots_[i];
      i = (i + 1) & mask;
    }
    Slot& s = slots_[i];
    s.key = k;
    ++slots_used_;
    PairEntry e;
    if (!classify(a, b, e.p)) {
      s.safe_until = std::numeric_limits<float>::infinity();
      return s;
    }
    e.slot = i;
    s.safe_until = float_below(e.safe_until);
    s.info = static_cast<std::int32_t>(2 * pairs_.size() + (e.p.kind == PairKind::General ? 1 : 0));
    pairs_.push_back(e);
    return s;
  }

  void set_safe_until(PairEntry& e, double t) {
    if (t <= e.safe_until) return;
    e.safe_until = t;
    slots_[e.slot].safe_until = float_below(t);
  }

  void grow_pair_slots() {
    size_t size = std::max<size_t>(1024, 2 * slots_.size());
    while (size < 4 * (slots_used_ + 1)) size *= 2;
    std::vector<Slot> grown(size);
    const size_t mask = size - 1;
    for (const Slot& s : slots_) {
      if (s.key == 0) continue;
      size_t i = slot_of(s.key, mask);
      while (grown[i].key != 0) i = (i + 1) & mask;
      grown[i] = s;
      if (s.info >= 0) pairs_[static_cast<size_t>(s.info >> 1)].slot = i;
    }
    slots_.swap(grown);
  }

  // Broad phase over all faces on [t0,t1] (h = half its length): boxes inflated by each face's
  // speed bound. Pairs already proven apart up to `t1` are left out. Returns false when there
  // are too many candidates (the caller takes a shorter interval).
  bool broad_phase(double h, double t1, std::vector<int>& out, size_t limit) {
    double lo_c[3] = {kInfinity, kInfinity, kInfinity}, hi_c[3] = {-kInfinity, -kInfinity, -kInfinity};
    bound_face_boxes(h, lo_c, hi_c);
    fill_sweep(lo_c, hi_c);
    return sweep_pairs(t1, out, limit);
  }

  // boxes_: each face's box over the interval, as floats rounded outwards; lo_c / hi_c: the
  // range of the box centres along each axis.
  void bound_face_boxes(double h, double (&lo_c)[3], double (&hi_c)[3]) {
    boxes_.resize(n_);
    for (int f = 0; f < n_; ++f) {
      double lo[3] = {kInfinity, kInfinity, kInfinity}, hi[3] = {-kInfinity, -kInfinity, -kInfinity};
      swept_bounds(f, h, lo, hi);
      const double r = tol_ + margin_;
      BoxF& B = boxes_[f];
      for (int k = 0; k < 3; ++k) {
        // Floats for a cache-friendly sweep, rounded outwards so no box shrinks.
        B.lo[k] = float_below(lo[k] - r);
        B.hi[k] = -float_below(-(hi[k] + r));
      }
      for (int k = 0; k < 3; ++k) {
        const double c = 0.5 * (B.lo[k] + B.hi[k]);
        lo_c[k] = std::min(lo_c[k], c);
        hi_c[k] = std::max(hi_c[k], c);
      }
    }
  }

  // Widens lo / hi to hold face f everywhere on the interval (h its half length).
  void swept_bounds(int f, double h, double (&lo)[3], double (&hi)[3]) const {
    const Triangle3 t = transform(world_[f], an_.rest[f]);
    if (h == 0) {
      // A sample: every bound below is then x -/+ 0, the corners themselves (the same values,
      // without the velocities, which were most of a screening's box work).
      for (const Vec3& q : t) {
        const double x[3] = {q.x, q.y, q.z};
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], x[k]);
          hi[k] = std::max(hi[k], x[k]);
        }
      }
      return;
    }
    const double chain = speed_[f] * h;
    if (rates_constant_) {
      // Swept along each axis corner by corner: a corner's coordinate stays within |v_k| h +
      // quad h^2 of its midpoint value (v its exact velocity, quad the acceleration term of
      // the Taylor bound), and within the chain bound. A rigid motion keeps every point of
      // the face a fixed blend of its corners, so the corners' hull holds the whole face.
      // Twists, rate sums and speed bounds are relative to the piece's root, which stays fixed.
      const Vec3 w = omega_[f], c = v0_[f];
      const double quad = theta_sum_[f] * speed_[f] * h * h;
      for (const Vec3& q : t) {
        const Vec3 v = cross(w, q) + c;
        const double d[3] = {std::min(chain, std::abs(v.x) * h + quad), std::min(chain, std::abs(v.y) * h + quad),
                             std::min(chain, std::abs(v.z) * h + quad)};
        const double x[3] = {q.x, q.y, q.z};
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], x[k] - d[k]);
          hi[k] = std::max(hi[k], x[k] + d[k]);
        }
      }
    } else {
      for (const Vec3& q : t) {
        const double x[3] = {q.x, q.y, q.z};
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], x[k] - chain);
          hi[k] = std::max(hi[k], x[k] + chain);
        }
      }
    }
  }

  // sweep_: the boxes sorted along the axis the boxes spread most on (folding flattens and
  // stretches the net along different axes over time).
  void fill_sweep(const double (&lo_c)[3], const double (&hi_c)[3]) {
    int ax = 0;
    for (int k = 1; k < 3; ++k)
      if (hi_c[k] - lo_c[k] > hi_c[ax] - lo_c[ax]) ax = k;
    // Test the next widest axis first: it rejects more of the pairs that overlap along ax.
    int ay = (ax + 1) % 3, az = (ax + 2) % 3;
    if (hi_c[az] - lo_c[az] > hi_c[ay] - lo_c[ay]) std::swap(ay, az);
    // Copied in sweep order with the sweep axis first: the inner loop reads memory in order.
    sweep_.clear();
    const BoxF reach = outside_reach();
    for (int f = 0; f < n_; ++f) {
      const BoxF& B = boxes_[f];
      // Incremental screening: a face of the largest side whose box misses every outside
      // face's box meets no pair to test (the sweep tests only pairs with an outside face).
      if (group_ && !outside_[f] && !boxes_meet(B, reach)) continue;
      sweep_.push_back({B.lo[ax], B.hi[ax], B.lo[ay], B.hi[ay], B.lo[az], B.hi[az], f});
    }
    std::sort(sweep_.begin(), sweep_.end(), [](const SweepBox& a, const SweepBox& b) { return a.x0 < b.x0; });
  }

  // With group_: the box round the boxes of the faces outside the largest side.
  BoxF outside_reach() const {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    BoxF reach{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
    if (!group_) return reach;
    for (int f = 0; f < n_; ++f)
      if (outside_[f])
        for (int k = 0; k < 3; ++k) {
          reach.lo[k] = std::min(reach.lo[k], boxes_[f].lo[k]);
          reach.hi[k] = std::max(reach.hi[k], boxes_[f].hi[k]);
        }
    return reach;
  }
  // Closed boxes meet, as the sweep tests them.
  static bool boxes_meet(const BoxF& a, const BoxF& b) {
    for (int k = 0; k < 3; ++k)
      if (a.lo[k] > b.hi[k] || b.lo[k] > a.hi[k]) return false;
    return true;
  }

  // Incremental screening: outside_[f] = 1 unless f is in the side with the most faces. A
  // pair within that side is never tested (group_), so every tested pair has an outside face.
  void mark_outside_largest_side() {
    std::vector<int> count(n_, 0);
    int largest = -1;
    for (int f = 0; f < n_; ++f) {
      const int g = group_[f];
      if (g < 0 || g >= n_) continue;
      ++count[g];
      if (largest < 0 || count[g] > count[largest]) largest = g;
    }
    outside_.assign(n_, 1);
    for (int f = 0; f < n_; ++f)
      if (largest >= 0 && group_[f] == largest) outside_[f] = 0;
  }

  // outside_at_: the positions in sweep_ of the faces outside the largest side, in order; a
  // face of that side then sweeps only over these instead of over every box after it (the
  // pairs within the side, most of the sweep's work at 1,000 faces, are skipped anyway). The
  // pairs found, and their order, are the same as the full sweep's.
  void index_outside_faces() {
    outside_at_.clear();
    for (int i = 0; i < static_cast<int>(sweep_.size()); ++i)
      if (outside_[sweep_[i].face]) outside_at_.push_back(i);
  }

  // The sweep over sweep_: the pairs whose boxes overlap and that are not proven apart up to
  // t1 go to `out`; false when more than `limit` general pairs do.
  bool sweep_pairs(double t1, std::vector<int>& out, size_t limit) {
    // Box overlaps go through a short queue: each one's table slot is prefetched when it is
    // found and looked up a few overlaps later, so the cache misses of the (large) pair table
    // overlap with the sweep instead of stalling it.
    if (slots_.empty()) grow_pair_slots();
    size_t general = 0;
    constexpr int kQueue = 8;
    struct Queued {
      std::uint64_t k;
      int a, b;
    };
    Queued queue[kQueue];
    int queued = 0, next = 0;
    // False when the candidate limit is exceeded.
    auto look_up = [&](const Queued& q) {
      const Slot& s = find_or_insert(q.k, q.a, q.b);
      if (static_cast<double>(s.safe_until) >= t1 || already_colliding(q.a, q.b)) return true;
      out.push_back(s.info >> 1);
      // Faces around shared mesh vertices are candidates at every scale: only the other
      // pairs tell whether a smaller interval would prune better.
      return (s.info & 1) == 0 || ++general <= limit;
    };
    // One box overlap along the sweep axis, A before B; false when the limit is exceeded.
    auto visit = [&](const SweepBox& A, const SweepBox& B) {
      if (B.y0 > A.y1 || A.y0 > B.y1 || B.z0 > A.z1 || A.z0 > B.z1) return true;
      const int a = A.face, b = B.face;
      // Incremental screening: pairs within one side are known already.
      if (group_ && group_[a] >= 0 && group_[a] == group_[b]) return true;
      // Hinge neighbours meet only at +-pi and other pieces never: no table lookup.
      if (an_.parent[a] == b || an_.parent[b] == a || an_.piece[a] != an_.piece[b]) return true;
      const Queued q{key(a, b) + 1, a, b};
      __builtin_prefetch(&slots_[slot_of(q.k, slots_.size() - 1)]);
      if (queued < kQueue) {
        queue[queued++] = q;
        return true;
      }
      if (!look_up(queue[next])) return false;
      queue[next] = q;
      next = (next + 1) % kQueue;
      return true;
    };
    if (group_) index_outside_faces();
    const int m = static_cast<int>(sweep_.size());
    size_t after = 0;  // with group_: the first entry of outside_at_ past i
    for (int i = 0; i < m; ++i) {
      const SweepBox& A = sweep_[i];
      if (group_ && !outside_[A.face]) {
        while (after < outside_at_.size() && outside_at_[after] <= i) ++after;
        for (size_t k = after; k < outside_at_.size(); ++k) {
          const SweepBox& B = sweep_[outside_at_[k]];
          if (B.x0 > A.x1) break;
          if (!visit(A, B)) return false;
        }
        continue;
      }
      for (int j = i + 1; j < m; ++j) {
        const SweepBox& B = sweep_[j];
        if (B.x0 > A.x1) break;
        if (!visit(A, B)) return false;
      }
    }
    for (int k = 0; k < queued; ++k)
      if (!look_up(queue[(next + k) % kQueue])) return false;
    return true;
  }

  // The whole path, left to right, in intervals whose length adapts to how many candidate
  // pairs the broad phase finds: halve it when there are too many, double it again when few.
  void sweep_path() {
    // About one general candidate per face: measured over the bench check nets (1/2, 1, 2 and
    // 4 per face), fewer makes too many broad phases on big nets, more too deep a bisection.
    const size_t limit = static_cast<size_t>(n_) + 64;
    const double min_step = 1.0 / 4096;
    double t = 0, step = 0.5;
    int hold = 0;  // successes to wait after a failure before trying a longer step again
    std::vector<int> candidates;
    while (t < 1 && !done()) {
      if (!take_interval(t, true)) return;
      const double t1 = std::min(1.0, t + step);
      prepare(t, t1);
      candidates.clear();
      // At the shortest step every candidate is taken, however many (the list must be complete).
      if (!broad_phase(0.5 * (t1 - t), t1, candidates, step > min_step ? limit : static_cast<size_t>(-1))) {
        step *= 0.5;
        hold = 4;
        continue;
      }
      certify(t, t1, candidates);
      if (o_.stop_at_first_collision && !collisions_.empty()) {
        stop_now_ = true;
        return;
      }
      // Grow only after a run of easy intervals: doubling straight after a failure would fail
      // again and waste a broad phase every other step.
      if (hold > 0) --hold;
      else if (candidates.size() * 4 < limit) step = std::min(0.5, 2 * step);
      t = t1;
    }
  }

  // Certifies `work` on [t0,t1], the interval already prepared; open pairs go down by bisection.
  void certify(double t0, double t1, const std::vector<int>& work) {
    const double h = 0.5 * (t1 - t0), tm = 0.5 * (t0 + t1);
    std::vector<int> open;
    bool hit = false;
    for (int i : work) {
      PairEntry& e = pairs_[i];
      if (e.safe_until >= t1 || already_colliding(e.p.a, e.p.b)) continue;
      double safe = 0;
      switch (test(e.p, h, safe)) {
        case Outcome::Free: set_safe_until(e, tm + safe); break;
        case Outcome::Open: open.push_back(i); break;
        case Outcome::Collides:
          record(e.p, tm);
          hit = true;
          break;
      }
      if (static_cast<int>(collisions_.size()) >= o_.max_colliding_pairs) return;
    }
    if (open.empty()) return;
    if (h < o_.min_interval) {
      const Pair& p = pairs_[open.front()].p;
      set_unknown("pair could not be certified at the resolution limit", p.a, p.b, tm);
      return;
    }
    // Left half first so that collisions are found in time order; after a hit in stop-first
    // mode only the left half can hold an earlier one.
    interval(t0, tm, open);
    if (o_.stop_at_first_collision && (hit || !collisions_.empty())) {
      stop_now_ = true;
      return;
    }
    interval(tm, t1, open);
  }

  // Certifies the still-open `pairs` on [t0,t1] (only their faces and ancestors are posed).
  void interval(double t0, double t1, const std::vector<int>& pairs) {
    if (done()) return;
    // Deep in the bisection intervals are cheap: poll the cancel token every 64th only.
    if (!take_interval(t0, (intervals_ & 63) == 0)) return;
    prepare(t0, t1, &pairs);
    certify(t0, t1, pairs);
  }

  // Counts one more interval starting at t; false (verdict Unknown) when the check is
  // cancelled or past its time limit (polled only if `poll_cancel`) or the interval budget
  // (options.stop.budget) is spent.
  bool take_interval(double t, bool poll_cancel) {
    if (poll_cancel && o_.stop.cancelled()) {
      set_unknown("cancelled", -1, -1, t, foldkit::Outcome::Cancelled);
      return false;
    }
    if (poll_cancel && timed_ && std::chrono::steady_clock::now() >= deadline_) {
      set_unknown("time limit reached", -1, -1, t, foldkit::Outcome::OutOfBudget);
      return false;
    }
    ++intervals_;
    if (o_.stop.out_of_budget(intervals_ - 1)) {
      set_unknown("interval limit reached", -1, -1, t, foldkit::Outcome::OutOfBudget);
      return false;
    }
    return true;
  }

  void set_unknown(const char* why, int a, int b, double t, foldkit::Outcome outcome = foldkit::Outcome::NotFound) {
    if (!unknown_note_.empty()) return;
    unknown_outcome_ = outcome;
    unknown_note_ = why;
    unknown_pair_ = {a, b};
    unknown_time_ = t;
  }

  const Net& net_;
  const ArticulatedNet& an_;
  FoldPath path_;
  const CertifyOptions& o_;
  bool timed_ = o_.stop.has_time_limit();
  std::chrono::steady_clock::time_point deadline_ = o_.stop.deadline_from(std::chrono::steady_clock::now());
  foldkit::Outcome unknown_outcome_ = foldkit::Outcome::NotFound;
  int n_ = 0;
  double tol_ = 0, margin_ = 0;
  std::vector<double> theta_sum_, lambda_sum_, speed_;
  std::vector<Rigid> world_;
  std::vector<Vec3> axis_point_, axis_dir_;  // posed hinge axes of the current interval
  std::vector<Vec3> omega_, v0_;             // twist of each face relative to its root, at the midpoint
  std::vector<double> stop_times_;           // uniform path: when each hinge stops (sorted)
  bool rates_constant_ = true;
  std::vector<std::uint32_t> needed_;  // faces posed in the current interval (== epoch_)
  std::uint32_t epoch_ = 0;
  std::vector<Vec3> centre_;  // bounding sphere of each face (local frame)
  std::vector<double> radius_;
  std::vector<std::array<Vec3, 3>> arc_u_, arc_w_;  // shortened corner arcs, local frame
  std::vector<PairEntry> pairs_;
  std::vector<Slot> slots_;
  size_t slots_used_ = 0;
  double taylor_reach_ = 0;  // how far past the midpoint the joint rates stay constant
  std::vector<BoxF> boxes_;
  struct SweepBox {
    float x0, x1, y0, y1, z0, z1;
    int face;
  };
  std::vector<SweepBox> sweep_;
  std::vector<Collision> collisions_;
  std::vector<std::uint64_t> colliding_;  // sorted keys of pairs already found colliding
  std::int64_t intervals_ = 0, pair_tests_ = 0;
  bool stop_now_ = false;
  const int* group_ = nullptr;   // run_sampled with SampleOrder::group (never in certify)
  std::vector<char> outside_;    // with group_: per face, 1 unless in the largest side
  std::vector<int> outside_at_;  // with group_: sweep_ positions of the outside faces
  std::string unknown_note_;
  std::pair<int, int> unknown_pair_{-1, -1};
  double unknown_time_ = -1;
};

}  // namespace

CertifyResult certify_path(const Net& net, const ArticulatedNet& an, FoldPath path, const CertifyOptions& options) {
  Certifier c(net, an, path, options);
  return c.run();
}

ArticulatedNet articulated_net_for(const Net& net, const CertifyOptions& options) {
  ArticulatedNet an = make_articulated_net(net, 0.0);
  for (int f = 0; f < an.num_faces; ++f)
    an.shrunk[f] = shrink_triangle(an.rest[f], options.face_shrink_relative * an.size);
  return an;
}

CertifyResult certify_path(const Net& net, FoldPath path, const CertifyOptions& options) {
  return certify_path(net, articulated_net_for(net, options), path, options);
}

CertifyResult sample_path(const Net& net, const ArticulatedNet& an, FoldPath path, int samples,
                          const CertifyOptions& options) {
  return sample_path(net, an, path, samples, options, SampleOrder{});
}

CertifyResult sample_path(const Net& net, const ArticulatedNet& an, FoldPath path, int samples,
                          const CertifyOptions& options, const SampleOrder& order) {
  Certifier c(net, an, path, options);
  return c.run_sampled(samples, order);
}

CertifyResult sample_path(const Net& net, FoldPath path, int samples, const CertifyOptions& options) {
  return sample_path(net, articulated_net_for(net, options), path, samples, options);
}

std::vector<int> screening_groups(const TriangleMesh& mesh, const std::vector<std::vector<int>>& vertex_faces,
                                  const std::vector<int>& before, const ArticulatedNet& an) {
  const int nf = an.num_faces;
  std::vector<int> root(nf);
  for (int f = 0; f < nf; ++f) root[f] = f;
  auto find = [&](int f) {
    while (root[f] != f) f = root[f] = root[root[f]];
    return f;
  };
  const int nb = static_cast<int>(before.size());
  auto crease_before = [&](int f, int p) { return f < nb && p < nb && (before[f] == p || before[p] == f); };
  std::vector<char> near_swap(nf, 0);
  auto mark = [&](int f) {
    for (int v : mesh.faces[f])
      for (int g : vertex_faces[v]) near_swap[g] = 1;
  };
  for (int f = 0; f < nf; ++f) {
    const int p = an.parent[f];
    if (p >= 0 && crease_before(f, p)) root[find(f)] = find(p);
    else if (p >= 0) mark(f);  // a crease only the new tree has: f is one of its faces
    // A crease only the old tree has (the old one to f's old parent).
    if (f < nb && before[f] >= 0 && before[f] < nf && an.parent[f] != before[f] && an.parent[before[f]] != f) mark(f);
  }
  std::vector<int> group(nf);
  for (int f = 0; f < nf; ++f) group[f] = near_swap[f] ? -1 : find(f);
  return group;
}

std::vector<std::vector<int>> faces_around_vertices(const TriangleMesh& mesh) {
  std::vector<std::vector<int>> out(mesh.vertices.size());
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int v : mesh.faces[f]) out[v].push_back(f);
  return out;
}

}  // namespace foldkit
