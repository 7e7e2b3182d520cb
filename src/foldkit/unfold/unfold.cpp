#include "foldkit/unfold/unfold.hpp"

#include <algorithm>
#include <set>
#include <iterator>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>
#include <random>
#include <thread>
#include <tuple>
#include <unordered_set>

#include "foldkit/layout/best_rotation.hpp"
#include "foldkit/layout/split_to_fit.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/flat_overlap.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "foldkit/unfold/crease_forest.hpp"
#include "foldkit/unfold/leafless_halves.hpp"
#include "foldkit/unfold/merge_pieces.hpp"
#include "foldkit/unfold/reshape_halves.hpp"
#include "foldkit/unfold/net_quality.hpp"
#include "foldkit/unfold/swap_sides.hpp"

namespace foldkit {

namespace {

using Clock = std::chrono::steady_clock;

// With a print size, a slit must take a tab of print.slit_tab_mm on paper.
SlitOptions slit_options(const UnfoldOptions& o) {
  SlitOptions so = o.slits;
  if (so.tab_height <= 0 && o.print.scale > 0 && o.print.slit_tab_mm > 0)
    so.tab_height = o.print.slit_tab_mm / o.print.scale;
  return so;
}

// How far a net is from fitting the page: the pieces it needs once split to fit, then how much
// its largest piece overshoots (printed size over the largest size at which it fits; <= 1 fits).
struct PageFit {
  int pieces = 1;
  double overshoot = 0;
  bool better_than(const PageFit& o) const {
    return pieces != o.pieces ? pieces < o.pieces : overshoot < o.overshoot * (1 - 1e-3);
  }
};

// Lower is better. Flat overlaps dominate; then colliding pairs along the path.
struct Evaluation {
  double score = std::numeric_limits<double>::infinity();
  std::vector<std::pair<int, int>> conflicts;  // pairs to re-route around
  bool certified_free = false;
  PathVerdict verdict;
  int colliding_pairs = 0;
  // Stopped counting once the net was known to score above the caller's bound: `score` and
  // `colliding_pairs` are then lower bounds (still above the bound) and `conflicts` partial.
  bool truncated = false;
  // Screening sample indices where this net collided, most collisions first: a neighbouring
  // net (one swap away) is screened there first, so a worse one is rejected after few poses.
  std::vector<int> hot_samples;
  // For incremental screening of its neighbours: the tree, and (when `sampled_exact`) every
  // pair the screening found colliding, with the uniform path's top hinge angle it posed with.
  std::vector<int> parent;
  std::vector<Collision> sampled;
  bool sampled_exact = false;
  double max_abs_theta = 0;
  // Its flat overlaps, all of them when `flat_exact` (for the flat check of its neighbours).
  std::vector<std::pair<int, int>> flat;
  bool flat_exact = false;
  // Its flat layout before the pieces are placed side by side (build_net's `unshifted`): a
  // neighbour's layout is this one with only the moved side unfolded again.
  std::vector<FlatTriangle> unshifted;
  // Narrow slits of the net when the search weighs them (Search::slit_aware): included in
  // `score`, print.slit_weight each.
  int narrow = 0;
  // Screened with the dense end (Search::end_refined; with screening_end_pairs > 0 only once
  // the worker's net had that few pairs): compared, and screened incrementally, only with nets
  // screened the same way.
  bool dense_end = false;
  bool done() const { return certified_free && narrow == 0; }
};

class Search {
 public:
  Search(const TriangleMesh& mesh, const UnfoldOptions& o, const ProgressCallback& progress)
      : mesh_(mesh), topo_(build_topology(mesh)), slits_(mesh, topo_, slit_options(o)), o_(o), progress_(progress),
        cancel_(o.stop.cancel) {
    start_ = Clock::now();
    // With pieces allowed, keep half of the time for splitting the best net.
    const Clock::time_point end = o.stop.deadline_from(start_);
    deadline_ = end == Clock::time_point::max() || o.max_pieces <= 1 ? end : start_ + (end - start_) / 2;
  }

  UnfoldResult run() {
    run_workers();
    UnfoldResult res;
    if (found_) {
      res.narrow_slits_found = slits_.count_narrow(CreaseForest(topo_, best_parent_).creases());
      const auto post_search = Clock::now();
      widen_slits();
      // The pieces the net found first takes on the page: what more pieces are weighed against.
      const int base_pieces = slit_aware() ? page_fit(build_net(mesh_, topo_, best_parent_)).pieces : 0;
      search_in_more_pieces(base_pieces);
      try_leafless_halves(base_pieces);
      fit_to_page();
      polish(post_search);
      res.status = Outcome::Found;
    } else {
      const bool timed_out = Clock::now() >= deadline_;
      res.status = cancelled() && !timed_out && !out_of_evaluations() ? Outcome::Cancelled : Outcome::OutOfBudget;
      res.out_of_time = timed_out && !out_of_evaluations();
    }
    res.evaluations = searched_;  // the searches' nets, not the re-cuts after them
    res.restarts = restarts_.load();
    res.certified_checks = certified_checks_.load();
    res.screening_misses = screening_misses_.load();
    if (best_parent_.empty()) {  // nothing evaluated (cancelled at once): a plain BFS net
      best_parent_ = spanning_tree(mesh_, topo_, {});
      best_seed_ = o_.seed;
    }
    res.net = build_net(mesh_, topo_, best_parent_);
    res.winning_seed = best_seed_;
    if (!found_ && o_.max_pieces > 1) split_best_into_pieces(res.net);
    if (fitting()) split_to_fit_page(res);
    if (fitting()) merge_for_page(res);
    // The verdict written into the net is always a fresh certified check of the final net.
    CertifyOptions co = o_.certify;
    co.stop.cancel = nullptr;
    co.stop_at_first_collision = false;
    co.max_colliding_pairs = 1000;
    const CertifyResult cr = certify_path(res.net, o_.path, co);
    res.verdict = cr.verdict;
    res.best_colliding_pairs = cr.verdict.colliding_pairs;
    if (res.status == Outcome::Found && cr.verdict.status != PathVerdict::Status::Free)
      res.status = Outcome::NotFound;  // cannot happen unless options differ; never claim
    if (res.status != Outcome::Found && cr.verdict.status == PathVerdict::Status::Free) {
      res.status = Outcome::Found;  // pieces made it free
      res.split_into_pieces = true;
    }
    res.pieces = static_cast<int>(res.net.roots().size());
    res.narrow_slits = slits_.count_narrow(CreaseForest(topo_, res.net.parent).creases());
    if (!found_) res.narrow_slits_found = res.narrow_slits;
    res.seconds = elapsed();
    return res;
  }

 private:
  // One search: the workers on their threads, until one finds a net (certified, and with slits
  // weighed without narrow slits) or a budget ends; then the certified net with the fewest
  // narrow slits when none had none.
  void run_workers() {
    const int jobs = std::max(1, o_.jobs);
    const std::int64_t before = evaluations_.load();
    std::vector<std::thread> threads;
    for (int j = 1; j < jobs; ++j) threads.emplace_back([this, j] { worker(o_.seed + j); });
    worker(o_.seed);
    for (auto& t : threads) t.join();
    searched_ += evaluations_.load() - before;
    if (!found_ && !best_certified_parent_.empty()) {
      found_ = true;
      best_parent_ = best_certified_parent_;
      best_seed_ = best_certified_seed_;
    }
  }

  // With slits weighed and narrow slits left after widening: searches for nets of one more
  // piece, then two more, up to print.slit_extra_pieces. More pieces let the cut edges close
  // cycles, so that no vertex need be a leaf of them (on a smooth surface few vertices can take
  // a leaf's tab). A search's net is kept when it leaves fewer narrow slits and needs at most k
  // more pieces, once split to fit the page, than the net found first; the pieces fold on their
  // own, certified like one net.
  void search_in_more_pieces(int base_pieces) {
    if (!slit_aware() || cancelled()) return;
    for (int k = 1; k <= o_.print.slit_extra_pieces && !cancelled(); ++k) {
      const std::vector<int> before = best_parent_;
      const std::uint64_t before_seed = best_seed_;
      const int narrow = slits_.count_narrow(CreaseForest(topo_, before).creases());
      if (narrow == 0) return;
      found_ = false;
      best_score_ = std::numeric_limits<double>::infinity();
      best_certified_parent_.clear();
      best_certified_narrow_ = narrow;  // only a net with fewer is of use
      certified_at_ = -1;
      search_start_ = evaluations_.load();
      extra_pieces_ = k;
      run_workers();
      extra_pieces_ = 0;
      if (found_) widen_slits();
      if (!found_ || slits_.count_narrow(CreaseForest(topo_, best_parent_).creases()) >= narrow ||
          page_fit(build_net(mesh_, topo_, best_parent_)).pieces > base_pieces + k) {
        found_ = true;
        best_parent_ = before;
        best_seed_ = before_seed;
      }
    }
  }

  // Narrow slits left after the searches: two-piece nets whose cut edges are one cycle through
  // every vertex have no slit at all (leafless_halves.hpp). Their halves take no swap (each
  // half's faces form a tree already), so a candidate is tried as it is, split where it must be
  // (split_leafless); the first print.reshaped_nets are first tried reshaped towards two pieces
  // that fit the page (reshaped; compact halves fold into one another more often, so the halves
  // as grown are tried next). The first that is certified and needs at most slit_extra_pieces
  // more pieces than the net found first replaces it; when it needs more than two, nets in fewer
  // pieces are sought among the rest of those first print.reshaped_nets.
  void try_leafless_halves(int base_pieces) {
    if (!slit_aware() || cancelled() || o_.print.leafless_nets <= 0) return;
    if (!can_cut_into_leafless_halves(mesh_)) return;
    if (slits_.count_narrow(CreaseForest(topo_, best_parent_).creases()) == 0) return;
    int most_pieces = base_pieces + o_.print.slit_extra_pieces;
    std::mt19937_64 rng(best_seed_ ^ 0x9e3779b97f4a7c15ULL);
    bool taken = false;
    for (std::int64_t i = 0; i < o_.print.leafless_nets && !cancelled(); ++i) {
      // A count, not a time: the same seed gives the same net on any machine.
      const bool reshaping = i < o_.print.reshaped_nets;
      if (taken && !reshaping) return;
      const std::vector<int> grown = leafless_halves(mesh_, topo_, rng);
      if (grown.empty()) continue;  // every growth stranded a vertex
      std::vector<std::vector<int>> tries;
      if (reshaping) tries.push_back(reshaped(grown, rng));
      tries.push_back(grown);
      for (const std::vector<int>& halves : tries) {
        const std::vector<int> split = split_leafless(halves, most_pieces);
        // Bound 0: a sampled collision rejects it at the first one found.
        if (split.empty() || !evaluate(split, 0).certified_free) continue;
        best_parent_ = split;
        taken = true;
        const int pieces = static_cast<int>(std::count(split.begin(), split.end(), -1));
        if (pieces <= 2) return;  // as few as halves can be
        most_pieces = pieces - 1;
        break;
      }
    }
  }
  // The halves after ear moves (reshape_halves.hpp) towards two pieces that each fit the page
  // and hold no flat overlap. The cost is each half's overshoot of the page (1 when it fits) plus
  // a quarter for each flat overlap (an overlap costs a cut, as an overshoot does), so 2 is the
  // goal.
  std::vector<int> reshaped(const std::vector<int>& halves, std::mt19937_64& rng) const {
    if (o_.print.reshape_moves <= 0) return halves;
    const auto cost = [&](const std::vector<int>& forest) {
      const Net net = build_net(mesh_, topo_, forest, 10.0, &fold_angles_);
      double c = 0.25 * static_cast<double>(flat_overlaps(net).size());
      for (const std::vector<int>& faces : faces_by_piece(net)) {
        const double fit_scale =
            max_scale_rotation(flat_points(net, faces), box_w(), box_h(), o_.print.rotation_step_deg).scale;
        c += std::max(1.0, o_.print.scale / fit_scale);
      }
      return c;
    };
    ReshapeOptions ro;
    ro.max_moves = o_.print.reshape_moves;
    ro.stall_moves = std::max(1, o_.print.reshape_moves / 8);
    ro.goal = 2;
    ro.stop.cancel = cancel_;
    ro.stop.deadline = deadline_;
    return reshape_halves(mesh_, topo_, halves, cost, rng, ro);
  }
  // The halves split into subtrees that each fit the page and hold no flat overlap (both hold
  // for any part of a set that passes, as split_to_fit needs); empty when that takes more than
  // `most_pieces`. The cuts are creases whose ends already lie on the cycle: no leaf is made.
  std::vector<int> split_leafless(const std::vector<int>& halves, int most_pieces) const {
    const Net net = build_net(mesh_, topo_, halves);
    std::vector<std::vector<int>> overlapping(net.num_faces());
    for (const auto& [a, b] : flat_overlaps(net)) overlapping[a].push_back(b), overlapping[b].push_back(a);
    std::vector<char> in_set(net.num_faces(), 0);
    const auto overlap_free = [&](const std::vector<int>& faces) {
      for (int f : faces) in_set[f] = 1;
      const bool free = std::none_of(faces.begin(), faces.end(), [&](int f) {
        return std::any_of(overlapping[f].begin(), overlapping[f].end(), [&](int g) { return in_set[g] != 0; });
      });
      for (int f : faces) in_set[f] = 0;
      return free;
    };
    // Overlaps first (cheap), so that the page's fit is measured only for pieces that may stay.
    int apart_cuts = 0, fit_cuts = 0;
    const std::vector<int> apart = split_to_fit(halves, overlap_free, &apart_cuts);
    if (2 + apart_cuts > most_pieces) return {};
    const std::vector<int> fitted = split_to_fit(
        apart, [&](const std::vector<int>& faces) { return fits_page(net, faces); }, &fit_cuts);
    return 2 + apart_cuts + fit_cuts > most_pieces ? std::vector<int>{} : fitted;
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  bool cancelled() const { return (cancel_ && cancel_->cancelled()) || Clock::now() >= deadline_; }
  bool out_of_evaluations() const { return o_.stop.out_of_budget(evaluations_.load()); }
  bool stop() const { return found_.load() || cancelled() || out_of_evaluations() || out_of_slit_search(); }
  // With slits weighed, a certified net was found and the search for one without narrow slits
  // has had its nets.
  bool out_of_slit_search() const {
    const std::int64_t at = certified_at_.load(), n = evaluations_.load() - search_start_;
    if (extra_pieces_ > 0 && n >= 2 * o_.print.slit_search_nets) return true;  // a search in more pieces, found or not
    return at >= 0 && n >= at + std::max(at, o_.print.slit_search_nets);
  }
  // Narrow slits are part of the search's score only with a print size (they are judged by a
  // tab on paper) and while slits are to be widened at all.
  bool slit_aware() const { return fitting() && o_.print.slit_weight > 0 && o_.slit_seconds > 0; }

  // evaluate() with the net's narrow slits in its score when the search weighs them. `swapped`:
  // the net's forest when the caller has it, one swap from `near`'s (its creases and the faces
  // that swap moved are then not found again). A net whose slits alone exceed `bound` is not
  // evaluated (score: a lower bound).
  Evaluation evaluate_with_slits(const std::vector<int>& parent, double bound, const Evaluation* near,
                                 const CreaseForest* swapped = nullptr, bool dense_end = false) {
    const std::vector<int>* moved = swapped && swapped->num_roots() == 1 ? &swapped->moved() : nullptr;
    if (!slit_aware()) return evaluate(parent, bound, near, moved, dense_end);
    const int narrow =
        swapped ? slits_.count_narrow(swapped->creases()) : slits_.count_narrow(CreaseForest(topo_, parent).creases());
    const double slit_score = o_.print.slit_weight * narrow;
    Evaluation ev;
    if (slit_score > bound) {
      ev.score = slit_score;
      ev.truncated = true;
    } else {
      ev = evaluate(parent, bound - slit_score, near, moved, dense_end);
      ev.score += slit_score;
    }
    ev.narrow = narrow;
    return ev;
  }

  // `bound`: the caller only needs the exact score when it is <= bound (a move is taken when it
  // does not make the score worse; a start tree when it beats the best so far). Beyond it the
  // flat and sampled counts stop early (issue 19: most moves of a search at 1,000 faces are
  // rejected, and a rejection needs only bound + 1 pairs). The certified check is never cut.
  // `near`: the evaluation of a net one swap away, whose collision times are screened first.
  // `moved`: when known, the faces that swap moved, of a forest of one tree (CreaseForest::moved).
  Evaluation evaluate(const std::vector<int>& parent, double bound = std::numeric_limits<double>::infinity(),
                      const Evaluation* near = nullptr, const std::vector<int>* moved = nullptr,
                      bool dense_end = false) {
    ++evaluations_;
    Evaluation ev;
    ev.parent = parent;
    ev.dense_end = end_refined() && (dense_end || o_.screening_end_pairs <= 0);
    // One swap from `near`: only the moved side is unfolded again, and the net is built only
    // when the layout has no flat overlap (most moves at 1,000 faces end at one).
    const std::vector<int> side = near && near->flat_exact && near->unshifted.size() == parent.size()
                                      ? swap_sides_of(near->parent, parent, moved)
                                      : std::vector<int>{};
    std::optional<Net> built;
    std::vector<FlatTriangle> moved_flat;
    if (side.empty()) {
      built.emplace(build_net(mesh_, topo_, parent, 10.0, &fold_angles_, &ev.unshifted));
    } else {
      ev.unshifted = near->unshifted;
      moved_flat = relayout_after_swap(mesh_, topo_, parent, side, ev.unshifted);
    }
    if (score_flat_overlaps(built ? &*built : nullptr, built ? built->flat : moved_flat, side, bound, near, ev))
      return ev;
    if (!built) built.emplace(build_net(mesh_, topo_, parent, 10.0, &fold_angles_));
    const Net& net = *built;
    CertifyOptions co = o_.certify;
    co.stop.cancel = cancel_;
    const ArticulatedNet an = articulated_net_for(net, co);
    if (score_sampled_collisions(net, an, parent, bound, near, co, ev)) return ev;
    certify_unsampled(net, an, co, ev);
    return ev;
  }

  // swap_sides(before, after); with `moved` (the faces the swap moved, of one tree) without
  // walking the tree: side 1 is the faces moved, side 0 every other.
  static std::vector<int> swap_sides_of(const std::vector<int>& before, const std::vector<int>& after,
                                        const std::vector<int>* moved) {
    if (!moved || moved->empty()) return swap_sides(before, after);
    std::vector<int> side(after.size(), 0);
    for (int f : *moved) side[f] = 1;
    return side;
  }

  // evaluate()'s first step: the net's flat overlaps into ev; true when there are any (ev is
  // then scored).
  // `net` (null when not built) for a full check, `flat` its layout, `side` swap_sides from near.
  bool score_flat_overlaps(const Net* net, const std::vector<FlatTriangle>& flat, const std::vector<int>& side,
                           double bound, const Evaluation* near, Evaluation& ev) {
    // Flat overlaps score 1000 k + 500: k <= (bound - 500) / 1000 may still be taken. Counted
    // in full otherwise: a cap (it was 200) makes every start tree of a 2,000-face mesh, with
    // more overlaps than that, score the same, and the search a random walk.
    const double flat_room = std::floor((bound - 500) / 1000);
    const bool flat_capped = flat_room < 1e8;
    FlatOverlapOptions fo;
    fo.max_pairs = flat_capped ? std::max(1, static_cast<int>(flat_room) + 1) : std::numeric_limits<int>::max();
    const std::vector<std::pair<int, int>> overlaps = flat_overlaps_near(net, flat, side, near, fo);
    ev.flat = overlaps;
    ev.flat_exact = !(flat_capped && static_cast<int>(overlaps.size()) >= fo.max_pairs);
    if (overlaps.empty()) return false;
    ev.score = 1000.0 * static_cast<double>(overlaps.size()) + 500;
    ev.conflicts = overlaps;
    ev.colliding_pairs = static_cast<int>(overlaps.size());
    ev.truncated = flat_capped && static_cast<int>(overlaps.size()) >= fo.max_pairs;
    return true;
  }

  // The net's flat overlaps, at most fo.max_pairs. One swap from `near`, whose flat overlaps are
  // known: only the pairs across the swap's two sides can have changed (swap_sides.hpp), near's
  // pairs within a side still overlap.
  // `side`: swap_sides(near->parent, the net's tree), empty when it is not one swap away; the
  // net is then built (`net`).
  std::vector<std::pair<int, int>> flat_overlaps_near(const Net* net, const std::vector<FlatTriangle>& flat,
                                                      const std::vector<int>& side, const Evaluation* near,
                                                      const FlatOverlapOptions& fo) const {
    std::vector<std::pair<int, int>> overlaps;
    if (side.empty()) {
      overlaps = flat_overlaps(*net, fo);
    } else {
      for (const auto& [a, b] : near->flat)
        if (side[a] == side[b]) overlaps.emplace_back(a, b);
      if (static_cast<int>(overlaps.size()) < fo.max_pairs) {
        FlatOverlapOptions across = fo;
        across.max_pairs = fo.max_pairs - static_cast<int>(overlaps.size());
        for (const auto& ab : flat_overlaps_across(flat, side, across)) overlaps.push_back(ab);
        std::sort(overlaps.begin(), overlaps.end());
      } else {
        overlaps.resize(fo.max_pairs);
      }
    }
    return overlaps;
  }

  // evaluate()'s second step, the screening: collisions at sampled poses of the path into ev;
  // true when there are any (ev is then scored).
  bool score_sampled_collisions(const Net& net, const ArticulatedNet& an, const std::vector<int>& parent, double bound,
                                const Evaluation* near, CertifyOptions& co, Evaluation& ev) {
    co.stop_at_first_collision = false;
    // Sampled collisions score their count: bound + 1 of them settle a rejection.
    const bool capped = bound < 1e9;
    co.max_colliding_pairs = capped ? static_cast<int>(std::floor(bound)) + 1 : std::numeric_limits<int>::max();
    SampleOrder order;
    order.flat_known_free = true;  // just tested above, with the same options
    const bool same_grid = near && near->dense_end == ev.dense_end;
    if (same_grid) order.first = near->hot_samples;
    // Incremental screening of a neighbour (certify_path.hpp SampleOrder): only pairs across
    // the swap are posed and tested; the neighbour's collisions within one side still count.
    std::vector<int> group;
    if (same_grid && near->sampled_exact && near->parent.size() == parent.size() &&
        (o_.path == FoldPath::Linear || near->max_abs_theta == an.max_abs_theta)) {
      group = screening_groups(mesh_, vertex_faces_, near->parent, an);
      order.group = &group;
      for (const Collision& c : near->sampled)
        if (group[c.face_a] >= 0 && group[c.face_a] == group[c.face_b]) order.known.push_back(c);
    }
    const int samples = screening_grid(ev.dense_end);
    if (ev.dense_end) {
      order.coarse_step = o_.screening_end_refine;
      order.dense_from = static_cast<int>(std::ceil(o_.screening_end_from * samples));
    }
    const CertifyResult sampled = sample_path(net, an, o_.path, samples, co, order);
    ev.max_abs_theta = an.max_abs_theta;
    ev.sampled = sampled.collisions;
    if (sampled.collisions.empty()) {
      ev.sampled_exact = true;  // no sampled collision at all
      return false;
    }
    for (const Collision& c : sampled.collisions) ev.conflicts.emplace_back(c.face_a, c.face_b);
    // Canonical order: the sampling order must not steer the search's random picks.
    std::sort(ev.conflicts.begin(), ev.conflicts.end());
    ev.colliding_pairs = static_cast<int>(sampled.collisions.size());
    ev.score = static_cast<double>(ev.colliding_pairs);
    ev.truncated = capped && ev.colliding_pairs >= co.max_colliding_pairs;
    ev.sampled_exact = !ev.truncated;
    rank_hot_samples(sampled.collisions, samples, ev.hot_samples);
    return true;
  }

  // The screening samples t = k / screening_grid(): screening_samples of them, or on meshes of at
  // least screening_end_min_faces faces screening_end_refine times as many, of which only every
  // screening_end_refine-th is tested before t = screening_end_from (SampleOrder::coarse_step).
  bool end_refined() const { return o_.screening_end_refine > 1 && mesh_.num_faces() >= o_.screening_end_min_faces; }
  int screening_grid(bool dense_end) const {
    return dense_end ? o_.screening_samples * o_.screening_end_refine : o_.screening_samples;
  }

  // Appends the sample indices of `collisions` to `hot`, those with the most collisions first.
  void rank_hot_samples(const std::vector<Collision>& collisions, int samples, std::vector<int>& hot) const {
    std::vector<std::pair<int, int>> hits;  // (collisions, sample index)
    for (const Collision& c : collisions) {
      const int k = static_cast<int>(std::lround(c.time * samples));
      auto it = std::find_if(hits.begin(), hits.end(), [&](const auto& h) { return h.second == k; });
      if (it == hits.end()) hits.emplace_back(1, k);
      else ++it->first;
    }
    std::sort(hits.begin(), hits.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    for (const auto& h : hits) hot.push_back(h.second);
  }

  // evaluate()'s last step, for a net no sampled pose collides in: the certified check, which
  // stops at the first collision.
  void certify_unsampled(const Net& net, const ArticulatedNet& an, CertifyOptions& co, Evaluation& ev) {
    co.stop_at_first_collision = true;
    co.max_colliding_pairs = std::numeric_limits<int>::max();
    const CertifyResult cert = certify_path(net, an, o_.path, co);
    ev.verdict = cert.verdict;
    ++certified_checks_;
    if (cert.verdict.status == PathVerdict::Status::Free) {
      ev.certified_free = true;
      ev.score = 0;
      return;
    }
    ++screening_misses_;
    // Sampling missed it: a thin collision between samples (or an uncertifiable contact).
    if (cert.verdict.face_a >= 0) ev.conflicts.emplace_back(cert.verdict.face_a, cert.verdict.face_b);
    ev.colliding_pairs = 1;
    ev.score = 0.5;
  }

  // The best of a few candidate trees, and its evaluation (exact: only candidates that beat the
  // best so far are counted in full).
  std::vector<int> start_tree(std::mt19937_64& rng, std::uint64_t worker_seed, Evaluation& best_ev) {
    std::vector<int> best;
    double best_score = std::numeric_limits<double>::infinity();
    for (int i = 0; i < std::max(1, o_.start_candidates) && !stop(); ++i) {
      SpanningTreeOptions so;
      so.seed = rng();
      so.kind = (i % 4 == 3) ? TreeKind::Random : TreeKind::SteepestEdge;
      std::vector<int> parent = spanning_tree(mesh_, topo_, so);
      for (int k = 0; k < extra_pieces_; ++k) cut_in_halves(parent, rng);
      // Taken only when strictly better: a score equal to the best needs no exact count.
      Evaluation ev = evaluate_with_slits(parent, std::nextafter(best_score, -1.0), best.empty() ? nullptr : &best_ev);
      consider(parent, ev, worker_seed);
      if (ev.score < best_score) best_score = ev.score, best = parent, best_ev = std::move(ev);
      if (best_ev.done()) break;
    }
    return best;
  }

  // Keeps the best net over all workers; the first certified one ends the search.
  void consider(const std::vector<int>& parent, const Evaluation& ev, std::uint64_t seed) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (found_) return;
    if (o_.max_pieces > 1 && !ev.truncated) remember(parent, ev.score);
    if (ev.score < best_score_) {
      best_score_ = ev.score;
      best_parent_ = parent;
      best_seed_ = seed;
      best_pairs_ = ev.colliding_pairs;
    }
    if (ev.certified_free && slit_aware() && ev.narrow < best_certified_narrow_) {
      best_certified_narrow_ = ev.narrow;
      best_certified_parent_ = parent;
      best_certified_seed_ = seed;
      if (certified_at_ < 0) certified_at_ = evaluations_.load() - search_start_;
    }
    if (ev.done()) found_ = true;
    const auto now = Clock::now();
    if (progress_ && (found_ || now - last_report_ > std::chrono::milliseconds(500))) {
      last_report_ = now;
      char msg[200];
      std::snprintf(msg, sizeof msg, "nets %lld, restarts %lld, best %s %d, %.1f s",
                    static_cast<long long>(evaluations_.load()), static_cast<long long>(restarts_.load()),
                    best_score_ >= 500 ? "flat overlaps" : "colliding pairs", best_pairs_, elapsed());
      double frac = o_.stop.seconds > 0 ? std::min(1.0, elapsed() / o_.stop.seconds) : -1;
      if (o_.stop.budget > 0)
        frac = std::max(frac, std::min(1.0, static_cast<double>(evaluations_.load()) / o_.stop.budget));
      progress_(ProgressEvent{"unfold", found_ ? 1.0 : frac, msg});
    }
  }

  // A worker's best tree so far (over its restarts), its score and the pairs it collides in.
  struct WorkerBest {
    std::vector<int> parent;
    double score = std::numeric_limits<double>::infinity();
    std::vector<std::pair<int, int>> conflicts;
    void keep(const std::vector<int>& tree, const Evaluation& ev) {
      parent = tree, score = ev.score, conflicts = ev.conflicts;
    }
  };

  // The tree a (re)start begins from, evaluated into `cur`: a fresh start_tree, or (issue 19:
  // restart_kick_swaps > 0, except every fresh_restart_every-th restart) the worker's best tree
  // so far with that many random swaps, so that a stalled worker keeps its progress. With
  // restart_kick_aimed each swap is one the search would make on that tree's colliding pairs.
  std::vector<int> restart_tree(std::mt19937_64& rng, std::uint64_t seed, std::int64_t restart, const WorkerBest& best,
                                Evaluation& cur) {
    const int every = std::max(1, o_.fresh_restart_every);
    if (!kicks() || best.parent.empty() || restart % every == 0) return start_tree(rng, seed, cur);
    CreaseForest forest(topo_, best.parent);
    const std::vector<int> creases = crease_edges(forest);
    if (creases.empty()) return start_tree(rng, seed, cur);
    std::uniform_int_distribution<size_t> pick(0, creases.size() - 1);
    const bool aimed = o_.restart_kick_aimed && mesh_.num_faces() >= o_.restart_kick_aimed_min_faces;
    for (int k = 0; k < o_.restart_kick_swaps; ++k) {
      if (aimed && !best.conflicts.empty()) swap_on_conflict(forest, best.conflicts, rng);
      else forest.swap_random(creases[pick(rng)], rng);
    }
    cur = evaluate_with_slits(forest.parent(), std::numeric_limits<double>::infinity(), nullptr);
    consider(forest.parent(), cur, seed);
    return forest.parent();
  }

  // With screening_end_pairs > 0: once the worker's net (screened without the dense end) has at
  // most that many sampled pairs and no flat overlap, it is screened again with it, and so are
  // its descendants until the next restart. True when it switched.
  bool switch_to_dense_end(const CreaseForest& forest, Evaluation& cur, std::uint64_t seed) {
    if (cur.dense_end || !end_refined() || cur.score >= 500 || cur.score > o_.screening_end_pairs) return false;
    cur = evaluate_with_slits(forest.parent(), std::numeric_limits<double>::infinity(), nullptr, nullptr, true);
    consider(forest.parent(), cur, seed);
    return true;
  }

  bool kicks() const { return o_.restart_kick_swaps > 0 && mesh_.num_faces() >= o_.restart_kick_min_faces; }

  void worker(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    WorkerBest best;
    for (std::int64_t restart = 0; !stop(); ++restart) {
      ++restarts_;
      Evaluation cur;
      std::vector<int> start = restart_tree(rng, seed, restart, best, cur);
      if (start.empty() || stop()) return;
      CreaseForest forest(topo_, start);
      int stall = 0;
      double best_here = cur.score;
      while (!stop() && !cur.done() && stall < o_.stall_moves) {
        if (switch_to_dense_end(forest, cur, seed)) best_here = cur.score, stall = 0;
        // A collision to re-route around, or (with slits weighed: when none is left, else one
        // move in four) a narrow slit to widen.
        const bool widen = cur.narrow > 0 && (cur.conflicts.empty() || rng() % 4 == 0);
        if (cur.conflicts.empty() && !widen) break;
        CreaseForest next = forest;
        if (!(widen ? swap_at_narrow_slit(next, rng) : swap_on_conflict(next, cur.conflicts, rng))) {
          ++stall;
          continue;
        }
        // Taken when not worse than `cur`: beyond cur.score only "worse" matters.
        Evaluation ev = evaluate_with_slits(next.parent(), cur.score, &cur, &next, cur.dense_end);
        consider(next.parent(), ev, seed);
        if (ev.score <= cur.score) {
          forest = std::move(next);
          cur = std::move(ev);
        }
        if (cur.score < best_here) {
          best_here = cur.score;
          stall = 0;
        } else {
          ++stall;
        }
        if (kicks() && (best.parent.empty() || cur.score < best.score)) best.keep(forest.parent(), cur);
      }
      if (kicks() && (best.parent.empty() || cur.score <= best.score)) best.keep(forest.parent(), cur);
    }
  }

  // Cuts the crease above a face whose subtree holds 40-60 % of the faces of its tree (the
  // closest to half when none does), at random among them: two pieces of about equal size.
  void cut_in_halves(std::vector<int>& parent, std::mt19937_64& rng) const {
    const int n = static_cast<int>(parent.size());
    std::vector<int> size(n, 1), order;
    order.reserve(n);
    std::vector<std::vector<int>> children(n);
    for (int f = 0; f < n; ++f)
      if (parent[f] >= 0) children[parent[f]].push_back(f);
    for (int f = 0; f < n; ++f)
      if (parent[f] < 0) order.push_back(f);
    for (size_t i = 0; i < order.size(); ++i)
      for (int c : children[order[i]]) order.push_back(c);
    for (int i = n - 1; i >= 0; --i)
      if (parent[order[i]] >= 0) size[parent[order[i]]] += size[order[i]];
    std::vector<int> root_of(n);
    for (int f : order) root_of[f] = parent[f] < 0 ? f : root_of[parent[f]];
    std::vector<int> near_half;
    int closest = -1;
    double closest_gap = 1e9;
    for (int f = 0; f < n; ++f) {
      if (parent[f] < 0) continue;
      const double share = static_cast<double>(size[f]) / size[root_of[f]];
      if (share >= 0.4 && share <= 0.6) near_half.push_back(f);
      if (std::abs(share - 0.5) < closest_gap) closest_gap = std::abs(share - 0.5), closest = f;
    }
    const int cut = near_half.empty() ? closest : near_half[rng() % near_half.size()];
    if (cut >= 0) parent[cut] = -1;
  }

  // A swap on the tree path between the faces of a random pair of `conflicts`.
  static bool swap_on_conflict(CreaseForest& forest, const std::vector<std::pair<int, int>>& conflicts,
                               std::mt19937_64& rng) {
    std::uniform_int_distribution<size_t> pick_pair(0, conflicts.size() - 1);
    const auto [a, b] = conflicts[pick_pair(rng)];
    const std::vector<int> path = forest.path_edges(a, b);
    if (path.empty()) return false;
    std::uniform_int_distribution<size_t> pick_edge(0, path.size() - 1);
    return forest.swap_random(path[pick_edge(rng)], rng);
  }
  // The swaps that widen `slit`: cut one more edge at its leaf vertex (a crease there, so the
  // vertex is no leaf) and close a cut edge on the cycle this makes; `delta` is the change of
  // the narrow-slit count (SlitCounter::swap_delta).
  struct SlitMove {
    int delta, open, close;
  };
  std::vector<SlitMove> slit_moves(const CreaseForest& forest, const Slit& slit) const {
    std::vector<SlitMove> moves;
    for (int e : slits_.edges_at(slit.vertex)) {
      if (!forest.is_crease(e)) continue;
      for (int c : forest.reconnecting_edges(e)) moves.push_back({slits_.swap_delta(forest.creases(), e, c), e, c});
    }
    return moves;
  }
  // One of slit_moves at a random narrow slit, at random among those that leave fewer narrow
  // slits when there are any.
  bool swap_at_narrow_slit(CreaseForest& forest, std::mt19937_64& rng) const {
    const std::vector<Slit> narrow = slits_.narrow_slits(forest.creases());
    if (narrow.empty()) return false;
    std::vector<SlitMove> moves = slit_moves(forest, narrow[rng() % narrow.size()]);
    std::vector<SlitMove> better;
    std::copy_if(moves.begin(), moves.end(), std::back_inserter(better), [](const SlitMove& m) { return m.delta < 0; });
    if (!better.empty()) moves = std::move(better);
    if (moves.empty()) return false;
    const SlitMove& m = moves[rng() % moves.size()];
    forest.swap(m.open, m.close);
    return true;
  }

  // Narrow slits made wide, one swap at a time: for a leaf of the cut tree with no room for a
  // tab, cut one more edge at it (it becomes a path vertex) and close a cut edge on the cycle
  // that this makes. Swaps that leave fewer narrow slits (swap_delta) come first, most first;
  // when none of them keeps the net certified free, a swap that moves a narrow slit elsewhere
  // (delta 0, to a cut tree not seen before) lets the next round look from there.
  void widen_slits() {
    if (o_.slit_seconds <= 0) return;
    const auto until = std::min(
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.slit_seconds)),
        deadline_);
    auto out_of_time = [&] { return Clock::now() >= until || (cancel_ && cancel_->cancelled()); };
    std::mt19937_64 rng(best_seed_ ^ 0x2545f4914f6cdd1dULL);
    CreaseForest forest(topo_, best_parent_);
    int best_narrow = slits_.count_narrow(forest.creases()), sideways = 0;
    std::vector<int> best = best_parent_;
    std::unordered_set<std::uint64_t> seen{hash_creases(forest.creases())};
    struct Move {
      int delta, open, close;
      std::uint64_t order;
    };
    std::vector<Move> moves;
    // Tries the moves of `slit` with delta in [lo, hi], fewest narrow slits first; true when
    // one kept the net certified free and was taken.
    auto try_moves = [&](const Slit& slit, int lo, int hi, int max_tries) {
      moves.clear();
      for (const SlitMove& m : slit_moves(forest, slit))
        if (m.delta >= lo && m.delta <= hi) moves.push_back({m.delta, m.open, m.close, rng()});
      std::sort(moves.begin(), moves.end(), [](const Move& a, const Move& b) {
        return a.delta != b.delta ? a.delta < b.delta : a.order < b.order;
      });
      int tries = 0;
      for (const Move& m : moves) {
        if (tries >= max_tries || out_of_time()) break;
        CreaseForest next = forest;
        next.swap(m.open, m.close);
        if (!seen.insert(hash_creases(next.creases())).second) continue;
        ++tries;
        // Only "certified free or not" matters: counting stops at the first overlap or collision.
        if (!evaluate(next.parent(), 0).certified_free) continue;
        forest = std::move(next);
        return true;
      }
      return false;
    };
    while (!out_of_time()) {
      std::vector<Slit> narrow = slits_.narrow_slits(forest.creases());
      if (narrow.empty()) break;
      std::shuffle(narrow.begin(), narrow.end(), rng);
      bool moved = false;
      for (const Slit& slit : narrow)
        if ((moved = try_moves(slit, std::numeric_limits<int>::min(), -1, o_.slit_tries))) break;
      if (!moved && sideways < o_.slit_sideways_moves)
        for (const Slit& slit : narrow)
          if ((moved = try_moves(slit, 0, 0, 2))) {
            ++sideways;
            break;
          }
      if (!moved) break;
      const int now = slits_.count_narrow(forest.creases());
      if (now < best_narrow) best_narrow = now, best = forest.parent(), sideways = 0;
    }
    best_parent_ = best;
  }

  std::vector<int> crease_edges(const CreaseForest& forest) const {
    std::vector<int> creases;
    for (int e = 0; e < topo_.num_edges(); ++e)
      if (forest.is_crease(e)) creases.push_back(e);
    return creases;
  }
  // A random swap of one of `creases` in `forest`; false when it made none, or (while slits are
  // widened) it left more than `narrow` narrow slits.
  bool swap_keeping_slits(CreaseForest& forest, const std::vector<int>& creases, int narrow,
                          std::mt19937_64& rng) const {
    std::uniform_int_distribution<size_t> pick(0, creases.size() - 1);
    if (!forest.swap_random(creases[pick(rng)], rng)) return false;
    return o_.slit_seconds <= 0 || slits_.count_narrow(forest.creases()) <= narrow;
  }
  // A re-cut net is kept only when it is still overlap-free and certified free on the path.
  bool still_certified(const Net& net) const {
    if (!flat_overlaps(net).empty()) return false;
    CertifyOptions co = o_.certify;
    return certify_path(net, o_.path, co).verdict.status == PathVerdict::Status::Free;
  }

  bool fitting() const { return o_.print.scale > 0 && o_.print.box_width_mm > 1 && o_.print.box_height_mm > 1; }

  std::vector<Vec2> flat_points(const Net& net, const std::vector<int>& faces) const {
    std::vector<Vec2> pts;
    pts.reserve(3 * faces.size());
    for (int f : faces)
      for (const Vec2& p : net.flat[f]) pts.push_back(p);
    return pts;
  }
  // The box less half a millimetre each way: a piece split off to fit is as large as fits, and
  // the layout must still find it fitting after the net file's rounding.
  double box_w() const { return o_.print.box_width_mm - 0.5; }
  double box_h() const { return o_.print.box_height_mm - 0.5; }
  bool fits_page(const Net& net, const std::vector<int>& faces) const {
    return fit_rotation(flat_points(net, faces), o_.print.scale, box_w(), box_h(), o_.print.rotation_step_deg).fits;
  }
  // The largest scale at which every piece of `net` fits the box.
  double one_piece_scale(const Net& net) const {
    double s = std::numeric_limits<double>::infinity();
    for (const std::vector<int>& faces : faces_by_piece(net))
      s = std::min(s, max_scale_rotation(flat_points(net, faces), box_w(), box_h(), o_.print.rotation_step_deg).scale);
    return s;
  }
  // The faces of each piece, in the order of net.roots().
  static std::vector<std::vector<int>> faces_by_piece(const Net& net) {
    std::vector<std::vector<int>> pieces(net.roots().size());
    const std::vector<int> piece = net.piece_of_face();
    for (int f = 0; f < net.num_faces(); ++f) pieces[piece[f]].push_back(f);
    return pieces;
  }
  PageFit page_fit(const Net& net) const {
    PageFit fit;
    fit.overshoot = o_.print.scale / one_piece_scale(net);
    fit.pieces = static_cast<int>(net.roots().size());
    if (fit.overshoot > 1) {
      int cuts = 0;
      split_to_fit(
          net.parent, [&](const std::vector<int>& faces) { return fits_page(net, faces); }, &cuts);
      fit.pieces += cuts;
    }
    return fit;
  }

  // The two faces at the ends of the piece's longest side, relative to the box, at the rotation
  // that fits it best (of the piece that overshoots most).
  std::pair<int, int> farthest_faces(const Net& net) const {
    std::pair<int, int> ends{0, 0};
    double worst = -1;
    for (const std::vector<int>& faces : faces_by_piece(net)) {
      const std::vector<Vec2> pts = flat_points(net, faces);
      const RotationFit rf = max_scale_rotation(pts, box_w(), box_h(), o_.print.rotation_step_deg);
      if (!(rf.scale > 0) || 1 / rf.scale <= worst) continue;
      worst = 1 / rf.scale;
      const double a = rf.angle_deg * M_PI / 180, c = std::cos(a), sn = std::sin(a);
      const RotationFit box = rotated_box(pts, rf.angle_deg);
      const bool along_x = box.width / box_w() >= box.height / box_h();
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int f : faces)
        for (const Vec2& p : net.flat[f]) {
          const double t = along_x ? c * p.x - sn * p.y : sn * p.x + c * p.y;
          if (t < lo) lo = t, ends.first = f;
          if (t > hi) hi = t, ends.second = f;
        }
    }
    return ends;
  }

  // Swaps that keep the net certified free, add no narrow slit and bring it closer to fitting
  // the page (PageFit). Runs only when the net found does not fit as it is.
  void fit_to_page() {
    if (!fitting() || o_.print.fit_seconds <= 0) return;
    const auto until = std::min(
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.print.fit_seconds)),
        deadline_);
    std::mt19937_64 rng(best_seed_ ^ 0xd1b54a32d192ed03ULL);
    CreaseForest forest(topo_, best_parent_);
    const Net found = build_net(mesh_, topo_, best_parent_);
    PageFit best = page_fit(found);
    if (best.overshoot <= 1) return;
    const int narrow = slits_.count_narrow(forest.creases());
    auto [far_a, far_b] = farthest_faces(found);
    std::vector<int> creases;
    int since_improvement = 0;
    while (Clock::now() < until && !(cancel_ && cancel_->cancelled()) && since_improvement++ < o_.print.fit_attempts) {
      // Mostly a crease on the tree path between the two faces that stick out furthest (the
      // swap re-routes what lies between them), sometimes any crease.
      creases = forest.path_edges(far_a, far_b);
      if (creases.empty() || rng() % 4 == 0) creases = crease_edges(forest);
      if (creases.empty()) return;
      CreaseForest next = forest;
      if (!swap_keeping_slits(next, creases, narrow, rng)) continue;
      const Net net = build_net(mesh_, topo_, next.parent());
      const PageFit fit = page_fit(net);
      if (!fit.better_than(best)) continue;
      ++evaluations_;
      if (!still_certified(net)) continue;
      forest = std::move(next);
      best = fit;
      best_parent_ = forest.parent();
      since_improvement = 0;
      if (best.overshoot <= 1) return;
      std::tie(far_a, far_b) = farthest_faces(net);
    }
  }

  // The final net, split into subtrees that each fit the box when it does not fit as it is.
  // Every subtree of a net folds as it did in the net (its faces move the same way relative to
  // one another), and the final certified check in run() confirms it.
  void split_to_fit_page(UnfoldResult& res) const {
    res.one_piece_scale = one_piece_scale(res.net);
    if (res.one_piece_scale >= o_.print.scale) return;
    int cuts = 0;
    const std::vector<int> parent = split_to_fit(
        res.net.parent, [&](const std::vector<int>& faces) { return fits_page(res.net, faces); }, &cuts);
    res.fit_pieces = cuts;
    res.net = build_net(mesh_, topo_, parent);
  }

  // A split net offered one piece fewer, then one fewer still (merge_pieces.hpp), while it is
  // certified free and every piece fits the page with no flat overlap and no narrow slit more.
  void merge_for_page(UnfoldResult& res) {
    if (o_.print.merge_moves <= 0) return;
    std::mt19937_64 rng(best_seed_ ^ 0x2545f4914f6cdd1dULL);
    const int narrow = slits_.count_narrow(CreaseForest(topo_, res.net.parent).creases());
    // A spanning forest has one tree per connected part of the mesh: no net has fewer pieces.
    const std::vector<int> one_per_part = spanning_tree(mesh_, topo_, {});
    const int parts = static_cast<int>(std::count(one_per_part.begin(), one_per_part.end(), -1));
    while (static_cast<int>(res.net.roots().size()) > parts && !(cancel_ && cancel_->cancelled())) {
      const std::vector<int> fewer = one_piece_fewer(res.net.parent, narrow, rng);
      if (fewer.empty()) return;
      res.net = build_net(mesh_, topo_, fewer);
      if (res.fit_pieces > 0) --res.fit_pieces;
    }
  }
  std::vector<int> one_piece_fewer(const std::vector<int>& forest, int narrow, std::mt19937_64& rng) {
    const int goal = static_cast<int>(std::count(forest.begin(), forest.end(), -1)) - 1;
    const auto cost = [&](const std::vector<int>& f, std::vector<int>& focus) { return merge_cost(f, narrow, &focus); };
    const auto accepted = [&](const std::vector<int>& f) {
      ++evaluations_;
      return still_certified(build_net(mesh_, topo_, f));
    };
    // The joins whose union overshoots least first: one per pair of neighbouring pieces.
    std::vector<std::pair<double, std::vector<int>>> joins;
    std::set<std::pair<int, int>> pairs;
    const std::vector<int> piece = piece_of_forest(forest);
    for (int e : edges_between_pieces(topo_, forest)) {
      const MeshEdge& me = topo_.edges[e];
      if (!pairs.insert(std::minmax(piece[me.f0], piece[me.f1])).second) continue;
      std::vector<int> joined = join_pieces(topo_, forest, me.f0, me.f1);
      if (!joined.empty()) joins.emplace_back(merge_cost(joined, narrow, nullptr), std::move(joined));
    }
    std::stable_sort(joins.begin(), joins.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    MergeClimbOptions mo;
    mo.max_moves = o_.print.merge_moves;
    mo.stall_moves = std::max(1, o_.print.merge_moves / 4);
    mo.goal = goal;
    mo.stop.cancel = cancel_;
    // The run's own end (not the search's, which kept half of the time for what follows it).
    if (const Clock::time_point end = o_.stop.deadline_from(start_); end != Clock::time_point::max())
      mo.stop.deadline = end;
    for (std::size_t i = 0; i < joins.size() && static_cast<int>(i) < o_.print.merge_joins; ++i) {
      std::vector<int> fewer = climb_to_goal(topo_, joins[i].second, cost, accepted, rng, mo);
      if (!fewer.empty()) return fewer;
    }
    return {};
  }
  // Each piece's overshoot of the page (1 when it fits), plus a quarter for each flat overlap and
  // one for each narrow slit more than `narrow`; with `focus`, the faces of the pieces that
  // overshoot or overlap.
  double merge_cost(const std::vector<int>& forest, int narrow, std::vector<int>* focus) const {
    const Net net = build_net(mesh_, topo_, forest);
    const auto overlaps = flat_overlaps(net);
    double c = 0.25 * static_cast<double>(overlaps.size());
    c += std::max(0, slits_.count_narrow(CreaseForest(topo_, forest).creases()) - narrow);
    const std::vector<int> piece = net.piece_of_face();
    std::vector<char> hot(net.roots().size(), 0);
    for (const auto& [a, b] : overlaps) hot[piece[a]] = 1;
    const std::vector<std::vector<int>> pieces = faces_by_piece(net);
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const double fit_scale =
          max_scale_rotation(flat_points(net, pieces[p]), box_w(), box_h(), o_.print.rotation_step_deg).scale;
      const double over = o_.print.scale / fit_scale;
      c += std::max(1.0, over);
      if (over > 1) hot[p] = 1;
    }
    if (focus)
      for (std::size_t p = 0; p < pieces.size(); ++p)
        if (hot[p]) focus->insert(focus->end(), pieces[p].begin(), pieces[p].end());
    return c;
  }

  static std::uint64_t hash_creases(const std::vector<char>& crease) {
    std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
    for (char c : crease) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    return h;
  }

  // Swaps that keep the net certified free, add no narrow slit and raise its hull-area ratio.
  // Its budget runs from `since` (the end of the search): widening slits spends from it too, so
  // the two together take no longer than polishing alone did.
  void polish(Clock::time_point since) {
    if (o_.polish_seconds <= 0) return;
    const auto until =
        std::min(since + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.polish_seconds)),
                 deadline_);
    std::mt19937_64 rng(best_seed_ ^ 0x9e3779b97f4a7c15ULL);
    CreaseForest forest(topo_, best_parent_);
    double best_ratio = net_quality(build_net(mesh_, topo_, best_parent_), topo_).hull_area_ratio;
    const int narrow = slits_.count_narrow(forest.creases());
    const PageFit fit = fitting() ? page_fit(build_net(mesh_, topo_, best_parent_)) : PageFit{};
    std::vector<int> creases;
    int since_improvement = 0;
    while (Clock::now() < until && !(cancel_ && cancel_->cancelled()) && since_improvement++ < o_.polish_attempts) {
      creases = crease_edges(forest);
      if (creases.empty()) return;
      CreaseForest next = forest;
      if (!swap_keeping_slits(next, creases, narrow, rng)) continue;
      const Net net = build_net(mesh_, topo_, next.parent());
      const double ratio = net_quality(net, topo_).hull_area_ratio;
      if (ratio <= best_ratio) continue;
      if (fitting()) {  // no more pieces, and a net that fits keeps fitting
        const PageFit f = page_fit(net);
        if (f.pieces > fit.pieces || (fit.overshoot <= 1 && f.overshoot > 1)) continue;
      }
      if (!still_certified(net)) continue;
      forest = std::move(next);
      since_improvement = 0;
      best_ratio = ratio;
      best_parent_ = forest.parent();
      ++evaluations_;
    }
  }

  // A few of the best distinct nets, as starting points for splitting into pieces.
  void remember(const std::vector<int>& parent, double score) {
    constexpr size_t kPool = 8;
    for (const auto& [sc, p] : pool_)
      if (p == parent) return;
    if (pool_.size() == kPool && score >= pool_.back().first) return;
    pool_.emplace_back(score, parent);
    std::stable_sort(pool_.begin(), pool_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (pool_.size() > kPool) pool_.pop_back();
  }

  // Splits each remembered net and keeps the one that needs the fewest pieces.
  void split_best_into_pieces(Net& net) {
    std::vector<std::vector<int>> starts{net.parent};
    for (const auto& [sc, p] : pool_)
      if (p != net.parent) starts.push_back(p);
    int best = std::numeric_limits<int>::max();
    Net chosen = net;
    for (const auto& p : starts) {
      if (cancel_ && cancel_->requested()) break;
      Net candidate = build_net(mesh_, topo_, p);
      split_into_pieces(candidate);
      CertifyOptions co = o_.certify;
      const bool free = certify_path(candidate, o_.path, co).verdict.status == PathVerdict::Status::Free;
      const int pieces = static_cast<int>(candidate.roots().size()) + (free ? 0 : 1000);
      if (pieces < best) best = pieces, chosen = std::move(candidate);
    }
    net = std::move(chosen);
  }

  // No single net: cut creases on the paths between colliding faces until the pieces fold
  // (faces in different pieces never collide: each piece is folded on its own).
  void split_into_pieces(Net& net) {
    std::vector<int> parent = net.parent;
    CertifyOptions co = o_.certify;
    co.stop_at_first_collision = false;
    co.max_colliding_pairs = 256;
    int pieces = static_cast<int>(net.roots().size());
    while (pieces < o_.max_pieces) {
      const Net current = build_net(mesh_, topo_, parent);
      const CertifyResult cr = certify_path(current, o_.path, co);
      if (cr.verdict.status == PathVerdict::Status::Free || cr.collisions.empty()) break;
      // The crease whose cut separates the most colliding pairs.
      CreaseForest forest(topo_, parent);
      std::vector<int> votes(mesh_.num_faces(), 0);
      for (const Collision& c : cr.collisions) {
        std::vector<int> path = forest.path_edges(c.face_a, c.face_b);
        for (int e : path) {
          const MeshEdge& me = topo_.edges[e];
          const int child = parent[me.f0] == me.f1 ? me.f0 : me.f1;
          ++votes[child];
        }
      }
      // Try the most-voted cuts and keep the one that leaves the fewest colliding pairs.
      std::vector<int> candidates;
      for (int f = 0; f < mesh_.num_faces(); ++f)
        if (votes[f] > 0) candidates.push_back(f);
      if (candidates.empty()) break;
      std::stable_sort(candidates.begin(), candidates.end(), [&](int a, int b) { return votes[a] > votes[b]; });
      if (candidates.size() > 24) candidates.resize(24);
      int cut = candidates.front(), best_pairs = std::numeric_limits<int>::max();
      for (int f : candidates) {
        if (cancel_ && cancel_->requested()) break;
        std::vector<int> trial = parent;
        trial[f] = -1;
        const CertifyResult tr = certify_path(build_net(mesh_, topo_, trial), o_.path, co);
        const int pairs = tr.verdict.status == PathVerdict::Status::Free ? 0 : std::max(1, tr.verdict.colliding_pairs);
        if (pairs < best_pairs) best_pairs = pairs, cut = f;
        if (pairs == 0) break;
      }
      parent[cut] = -1;
      ++pieces;
    }
    net = build_net(mesh_, topo_, parent);
  }

  const TriangleMesh& mesh_;
  // Incremental screening (screening_groups): the faces round each mesh vertex.
  std::vector<std::vector<int>> vertex_faces_ = faces_around_vertices(mesh_);
  MeshTopology topo_;
  std::vector<double> fold_angles_ = edge_fold_angles(mesh_, topo_);  // for build_net in evaluate
  SlitCounter slits_;
  const UnfoldOptions& o_;
  ProgressCallback progress_;
  const CancelToken* cancel_;
  Clock::time_point start_, deadline_, last_report_{};
  std::atomic<bool> found_{false};
  std::atomic<std::int64_t> evaluations_{0}, restarts_{0}, certified_checks_{0}, screening_misses_{0};
  std::mutex mutex_;
  double best_score_ = std::numeric_limits<double>::infinity();
  std::vector<int> best_parent_;
  std::vector<std::pair<double, std::vector<int>>> pool_;
  std::uint64_t best_seed_ = 0;
  int best_pairs_ = 0;
  // With slits weighed: the certified net with the fewest narrow slits, and the evaluation
  // count when the first certified net was found (-1: none yet).
  std::vector<int> best_certified_parent_;
  int best_certified_narrow_ = std::numeric_limits<int>::max();
  std::uint64_t best_certified_seed_ = 0;
  std::atomic<std::int64_t> certified_at_{-1};
  std::int64_t search_start_ = 0;  // evaluations before the current search began
  std::int64_t searched_ = 0;      // nets evaluated by the searches (run_workers), all workers
  int extra_pieces_ = 0;           // the current search's trees are cut into this many more pieces
};

}  // namespace

UnfoldResult unfold_mesh(const TriangleMesh& mesh, const UnfoldOptions& options, const ProgressCallback& progress) {
  Search search(mesh, options, progress);
  UnfoldResult res = search.run();
  const MeshTopology topo = build_topology(mesh);
  res.net.quality = net_quality(res.net, topo).as_map();
  res.net.quality["narrow_slits"] = res.narrow_slits;
  if (options.print.scale > 0) res.net.quality["fit_pieces"] = res.fit_pieces;
  res.net.seed = options.seed;
  res.net.verdicts[to_string(options.path)] = res.verdict;
  return res;
}

}  // namespace foldkit
