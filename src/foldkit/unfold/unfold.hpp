// foldkit's own search for nets whose folding path the certified checker proves free.
//
// Each worker starts from the best of a few steepest-edge / random-weight trees, then applies
// edge swaps that re-route the tree around the face pairs that collide (flat overlaps first,
// then collisions on the path, counted by a cheap sampled pass), accepting moves that do not
// make the count worse, restarting when stuck. A net with no sampled collision is certified;
// only a certified-free net ends the search. Workers run on separate threads with seeds
// seed, seed+1, ...; the first certified net wins. Its narrow slits (cut-tree leaves where a
// glue tab has no room) are then widened by swaps that keep it certified, and last it is
// polished for compactness.
#pragma once

#include <cstdint>
#include <string>

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"
#include "foldkit/net/net.hpp"
#include "foldkit/progress.hpp"
#include "foldkit/stop.hpp"
#include "foldkit/unfold/slit_leaves.hpp"

namespace foldkit {

// The size a net will be printed at (layout's print_scale and print_box give these for a paper
// and a height, width or scale). With a scale, the search looks for nets whose pieces each fit
// the page's printable box, and judges slits by a tab of a given height on paper.
struct PrintFit {
  double scale = 0;              // printed mm per model unit; 0: the print size is not known
  double box_width_mm = 0;       // the box the faces of each piece must fit, any rotation
  double box_height_mm = 0;      // (layout's print_box: paper minus margins, title band and tabs)
  double rotation_step_deg = 5;  // rotations tried, as the layout tries them
  // A slit is narrow when a tab this tall on paper has no room in its wedge (replaces
  // SlitOptions::tab_height when that is 0). The layout prints tabs down to 1 mm.
  double slit_tab_mm = 2;
  // After widening slits: swaps that keep the net certified free, add no narrow slit and bring
  // it closer to fitting (fewer pieces once split to fit, then a smaller overshoot), for at most
  // this long, stopping after fit_attempts swaps in a row that do not. A net that still does not
  // fit is then split into subtrees that each fit (each folds: it folds as it did in the net).
  double fit_seconds = 1;
  int fit_attempts = 300;
  // Inside the search (issue 16): each narrow slit counts this many colliding pairs, so moves
  // that close a slit are taken like moves that remove a collision, and a certified net ends
  // the search only when it has no narrow slit. 0: slits are widened only after the search.
  double slit_weight = 1;
  // ... once a certified net is found, the search goes on for one without narrow slits for at
  // most this many more nets (or as many as the first one took, when more), then keeps the
  // certified net with the fewest.
  std::int64_t slit_search_nets = 1500;
  // Narrow slits left after that: searches for nets of one more piece, then two more, up to
  // this many (more pieces let the cut edges close cycles, so no vertex need be a leaf of them),
  // each kept when it leaves fewer narrow slits and needs at most k more pieces once split to
  // fit the page. 0: never. (2 made the stomach slit-free in 3 pieces, but left the heart,
  // liver and sphere as they were at twice the time.)
  int slit_extra_pieces = 1;
  // Narrow slits still left after that: up to this many random two-piece nets cut along one
  // cycle through every vertex (leafless_halves.hpp: no cut edge ends at a leaf, so no slit at
  // all), the first certified one taken when it needs at most slit_extra_pieces more pieces once
  // split to fit the page than the net found. 0: never.
  std::int64_t leafless_nets = 1500;
  // Each such net first takes up to this many ear moves (reshape_halves.hpp) that bring its
  // halves closer to fitting the page as two pieces with no flat overlap, stopping after an
  // eighth of them in a row that do not. 0: taken as grown. (On the organ kit's heart, 3,000
  // left three pieces where 20,000 reach two.)
  int reshape_moves = 20000;
  // The first this many such nets are each tried reshaped first; when the net taken needs more
  // than two pieces, nets in fewer are sought among them.
  std::int64_t reshaped_nets = 4;
  // A net split into pieces to fit the page is then offered fewer pieces (merge_pieces.hpp): two
  // neighbouring pieces joined, then up to merge_moves swaps that move faces across the pieces'
  // borders (stopping after a quarter of them in a row that do not help) until every piece fits
  // with no flat overlap and no narrow slit more; kept when certified, then tried again for one
  // piece fewer still. The merge_joins neighbouring pairs whose union overshoots least are tried
  // in turn. A count, not a time: the same seed gives the same net. 0: never.
  int merge_moves = 4000;
  int merge_joins = 3;
};

struct UnfoldOptions {
  FoldPath path = FoldPath::Linear;
  std::uint64_t seed = 1;
  // stop.seconds: the time limit (the best net so far is returned when it runs out); stop.budget
  // > 0: also stop after this many nets evaluated (all workers). With jobs = 1 and no polishing
  // a count budget makes the result depend only on the seed, not on the machine's speed.
  // stop.cancel: Ctrl-C (status Cancelled, the best net so far).
  Stop stop = Stop::limits(60);
  int jobs = 2;                // worker threads
  int start_candidates = 8;    // trees tried for each (re)start
  int screening_samples = 24;  // samples of the cheap collision count used as fitness
  int stall_moves = 300;       // restart after this many moves without improvement
  // Near the folded end (issue 19): on meshes of at least screening_end_min_faces faces the
  // screening also samples t in [screening_end_from, 1) screening_end_refine times as densely
  // (there, on a 2,000-face bunny, faces that meet at t = 1 across a cut pass through each other
  // for a hundredth of the path, between two of the 24 samples; 0 or 1: no extra samples).
  int screening_end_refine = 8;
  double screening_end_from = 0.875;
  int screening_end_min_faces = 1500;
  // > 0: only once a worker's net has at most this many sampled pairs (screened without the
  // dense end) is it, and every net after it until the next restart, screened with it; 0: every
  // net. (Session 12, one worker, heart_left_ventricle@2000 seeds 1-3 within 150,000 nets: 1/3
  // found with the dense end on every net, 3/3 from 2 pairs on, 2/3 without it.)
  int screening_end_pairs = 2;
  // A restart (issue 19) begins from the worker's best tree so far with this many random swaps
  // (CreaseForest::swap_random), except every fresh_restart_every-th, which begins from a fresh
  // start tree. 0: every restart is fresh. Only on meshes of at least restart_kick_min_faces
  // faces: below it restarts are rare and a fresh start is cheap, and the nets stay as they were
  // (the organ kit's models, 100-260 faces, keep their nets to the byte).
  int restart_kick_swaps = 8;
  int fresh_restart_every = 2;
  int restart_kick_min_faces = 500;
  // On meshes of at least restart_kick_aimed_min_faces faces, each kick's swap is one the search
  // itself would make on the best tree's colliding pairs (a crease on the tree path between the
  // faces of a random one of them, swapped for a random reconnecting edge) rather than one on a
  // random crease anywhere: the kick shakes the tree where it collides and leaves the rest, which
  // already folds, as it was; a best tree with no colliding pair left is kicked at random.
  // (Session 11, one worker at 2,000 faces, docs/benchmarks.md: the stomach took 2.9x and the
  // kidney 1.4x less CPU, the heart 2x more; at 500 and 1,000 faces better on some models and
  // worse on others, the bunny's 1,000-face median 2.4x worse, hence the floor.)
  bool restart_kick_aimed = true;
  int restart_kick_aimed_min_faces = 1500;
  // After success, first: swaps that keep the net certified free and turn its narrow slits
  // (cut-tree leaves with no room for a glue tab, slit_leaves.hpp) into wide ones, for at
  // most this long (0: keep the slits the search left, and let polishing add more).
  double slit_seconds = 0.5;
  int slit_tries = 12;           // ... trying at most this many swaps per slit and round
  int slit_sideways_moves = 12;  // ... and at most this many swaps in a row that only move a narrow slit elsewhere
  SlitOptions slits;             // the tab a slit must take
  // Then: swaps that keep the net free, add no narrow slit and raise its hull-area ratio, until
  // this long after the search ended (the time widening took counts).
  double polish_seconds = 1.0;
  int polish_attempts = 200;  // ... stopping after this many swaps in a row that do not
  int max_pieces = 1;         // > 1: when no single net is found, split the best one into at most this many pieces
  CertifyOptions certify;     // the certified check's tolerances
  PrintFit print;             // the printed size: nets whose pieces fit the page
};

struct UnfoldResult {
  // Found: a certified net; OutOfBudget: the time limit or stop.budget ended the search first;
  // Cancelled: stop.cancel did. Otherwise `net` is the best net found (fewest collisions).
  Outcome status = Outcome::NotFound;
  Net net;              // the certified net, or the best one found (fewest collisions)
  PathVerdict verdict;  // certified verdict of `net` on options.path
  double seconds = 0;
  std::int64_t evaluations = 0;  // nets evaluated, all workers
  std::int64_t restarts = 0;
  // Nets that reached the certified check (no sampled collision) in the searches, and of them
  // those the check found colliding (a collision every screening sample missed).
  std::int64_t certified_checks = 0;
  std::int64_t screening_misses = 0;
  std::uint64_t winning_seed = 0;  // worker seed that produced `net` (reproduce with --jobs 1)
  int best_colliding_pairs = 0;    // of `net` (0 when found)
  int pieces = 1;
  int generations = 0;             // unfolder.hpp's Genetic method: generations run
  int narrow_slits = 0;            // of `net`: cut-tree leaves too narrow for a tab (slit_leaves.hpp)
  int narrow_slits_found = 0;      // ... of the net the search found, before the slits were widened
  bool split_into_pieces = false;  // no single net was found; `net` is the best one cut into pieces
  bool out_of_time = false;        // OutOfBudget: the time limit, not stop.budget, ended it (not reproducible)
  // With options.print: the largest scale (printed mm per model unit) at which every piece of
  // the net, before it was split to fit, fits the box (the whole net, when it is one piece), and
  // the pieces that splitting to fit added (0 when the net fits as it is).
  double one_piece_scale = 0;
  int fit_pieces = 0;
};

// `mesh` must be a closed 2-manifold (several components become several pieces).
// (unfolder.hpp's unfold() runs this or the genetic unfolder behind one call.)
UnfoldResult unfold_mesh(const TriangleMesh& mesh, const UnfoldOptions& options, const ProgressCallback& progress = {});

}  // namespace foldkit
