#include "foldkit/unfold/unfolder.hpp"

#include "foldkit/error.hpp"
#include "foldkit/mesh/mesh_topology.hpp"

namespace foldkit {

const char* to_string(UnfoldMethod m) { return m == UnfoldMethod::Genetic ? "genetic" : "search"; }

UnfoldMethod unfold_method_from_string(const std::string& s) {
  if (s == "search") return UnfoldMethod::Search;
  if (s == "genetic") return UnfoldMethod::Genetic;
  throw UsageError("unfolder: expected search or genetic, not '" + s + "'");
}

namespace {

UnfoldResult unfold_genetic(const TriangleMesh& mesh, const UnfolderOptions& options,
                            const ProgressCallback& progress) {
  GeneticOptions go = options.genetic;
  go.seed = options.common.seed;
  go.threads = options.common.jobs;
  go.stop = options.common.stop;
  go.stop_when_valid = true;
  const MeshTopology topo = build_topology(mesh, mesh.name);
  GeneticResult g = genetic_unfold(mesh, topo, go, {}, progress);
  UnfoldResult r;
  r.status = g.outcome;
  r.net = std::move(g.net);
  r.seconds = g.seconds;
  r.evaluations = g.evaluations;
  r.winning_seed = go.seed;
  r.best_colliding_pairs = g.overlaps;
  r.generations = g.generations_run;
  return r;
}

}  // namespace

UnfoldResult unfold(const TriangleMesh& mesh, const UnfolderOptions& options, const ProgressCallback& progress) {
  if (options.method == UnfoldMethod::Genetic) return unfold_genetic(mesh, options, progress);
  return unfold_mesh(mesh, options.common, progress);
}

}  // namespace foldkit
