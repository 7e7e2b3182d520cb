// The unfolders behind one call (issue 18 item 3): foldkit's certified search (unfold.hpp) and
// the founding paper's genetic unfolder (learn/genetic_unfolder.hpp), chosen by a method, with
// one set of common options (UnfoldOptions: seed, jobs, stop, path, print fit, ...), one Stop
// (options.common.stop) and one result (UnfoldResult, its status an Outcome). The kit, `foldkit
// unfold`, `foldkit make` and the Python module call this.
#pragma once

#include <string>

#include "foldkit/learn/genetic_unfolder.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"
#include "foldkit/progress.hpp"
#include "foldkit/stop.hpp"
#include "foldkit/unfold/unfold.hpp"

namespace foldkit {

enum class UnfoldMethod {
  Search,   // a net whose folding along common.path is certified free (unfold_mesh)
  Genetic,  // any overlap-free net (genetic_unfold, stopping at the first valid one): a baseline
};
const char* to_string(UnfoldMethod m);                         // "search", "genetic"
UnfoldMethod unfold_method_from_string(const std::string& s);  // throws UsageError for another word

struct UnfolderOptions {
  UnfoldMethod method = UnfoldMethod::Search;
  // Both methods: seed, jobs (Genetic: evaluation threads, 0 all cores, 1 serial) and stop
  // (stop.budget counts nets evaluated by either). Search: everything else here too.
  UnfoldOptions common;
  // Genetic only: population, generations, rates. Its seed, threads and stop are common's;
  // stop_when_valid is set.
  GeneticOptions genetic;
};

// Search: unfold_mesh(mesh, common, progress). Genetic: status Found with an overlap-free net
// (NotFound when the generations ran out, Cancelled / OutOfBudget when common.stop ended it;
// `net` is then the best net), verdict NotChecked, best_colliding_pairs the flat overlaps,
// generations the generations run, winning_seed common.seed.
UnfoldResult unfold(const TriangleMesh& mesh, const UnfolderOptions& options, const ProgressCallback& progress = {});

}  // namespace foldkit
