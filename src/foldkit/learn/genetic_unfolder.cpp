#include "foldkit/learn/genetic_unfolder.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <string>

#include "foldkit/error.hpp"
#include "foldkit/learn/local_overlaps.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/flat_overlap.hpp"
#include "foldkit/net/spanning_tree.hpp"

namespace foldkit {

std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a + 0x9E3779B97F4A7C15ull * (b + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

int default_generations(int faces) { return faces < 50 ? 200 : 300; }

namespace {

struct Individual {
  std::vector<double> genome;
  double fitness = 0;
  int overlaps = 0, local = 0;
};

struct Evaluator {
  const TriangleMesh& mesh;
  const MeshTopology& topo;
  const HyperbolicVertices hv;
  const GeneticOptions& o;
  const ValidNetScore& score;

  Net decode(const std::vector<double>& g) const { return build_net(mesh, topo, tree_from_edge_weights(topo, g)); }

  void evaluate(Individual& ind) const {
    const Net net = decode(ind.genome);
    std::vector<char> crease(topo.num_edges(), 0);
    for (int e : net.parent_edge)
      if (e >= 0) crease[e] = 1;
    ind.local = count_local_overlaps(hv, crease);
    ind.overlaps = static_cast<int>(flat_overlaps(net).size());
    if (ind.overlaps == 0 && ind.local == 0) ind.fitness = score ? score(net) : 0.0;
    else ind.fitness = -(o.overlap_weight * ind.overlaps + o.local_overlap_weight * ind.local);
  }
};

template <class F>
void for_each_index(int n, int threads, tbb::task_arena* arena, const F& f) {
  if (threads == 1 || !arena) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
  arena->execute([&] { tbb::parallel_for(0, n, [&](int i) { f(i); }); });
}

void check_options(const TriangleMesh& mesh, const GeneticOptions& o) {
  if (o.population < 2) throw UsageError("genetic unfolder: population must be at least 2");
  if (o.tournament < 1) throw UsageError("genetic unfolder: tournament size must be at least 1");
  if (mesh.num_faces() < 2) throw UsageError("genetic unfolder: the mesh needs at least 2 faces");
}

bool is_valid(const Individual& ind) { return ind.overlaps == 0 && ind.local == 0; }

// The fittest individual (the first of equals).
int best_of(const std::vector<Individual>& p) {
  int b = 0;
  for (int i = 1; i < static_cast<int>(p.size()); ++i)
    if (p[i].fitness > p[b].fitness) b = i;
  return b;
}

// Generation 0: random edge weights in [0, 1), individual i seeded by i.
void random_population(std::vector<Individual>& pop, int ne, const GeneticOptions& o, tbb::task_arena* arena,
                       const Evaluator& ev) {
  for_each_index(static_cast<int>(pop.size()), o.threads, arena, [&](int i) {
    std::mt19937_64 rng(mix_seed(mix_seed(o.seed, 0), i));
    std::uniform_real_distribution<double> u(0, 1);
    pop[i].genome.resize(ne);
    for (double& w : pop[i].genome) w = u(rng);
    ev.evaluate(pop[i]);
  });
}

// Child i of generation g + 1 (seeded by both): a tournament winner of `pop`, crossed over
// with another one, mutated, evaluated.
void breed(const std::vector<Individual>& pop, int g, int i, int ne, const GeneticOptions& o, const Evaluator& ev,
           Individual& child) {
  const int n = static_cast<int>(pop.size());
  std::mt19937_64 rng(mix_seed(mix_seed(o.seed, g + 1), i));
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> gauss(0, o.mutation_sigma);
  auto tournament = [&] {
    int b = pick(rng);
    for (int k = 1; k < o.tournament; ++k) {
      const int c = pick(rng);
      if (pop[c].fitness > pop[b].fitness) b = c;
    }
    return b;
  };
  const int a = tournament();
  child.genome = pop[a].genome;
  if (u(rng) < o.crossover_rate) {
    const auto& other = pop[tournament()].genome;
    for (int e = 0; e < ne; ++e)
      if (u(rng) < 0.5) child.genome[e] = other[e];
  }
  for (int e = 0; e < ne; ++e)
    if (u(rng) < o.mutation_rate) child.genome[e] += gauss(rng);
  ev.evaluate(child);
}

}  // namespace

GeneticResult genetic_unfold(const TriangleMesh& mesh, const MeshTopology& topo, const GeneticOptions& o,
                             const ValidNetScore& valid_score, const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  const bool timed = o.stop.has_time_limit();
  const auto deadline = o.stop.deadline_from(start);
  check_options(mesh, o);
  const int generations = o.generations >= 0 ? o.generations : default_generations(mesh.num_faces());
  const int ne = topo.num_edges();
  const int n = o.population;
  Evaluator ev{mesh, topo, find_hyperbolic_vertices(mesh, topo), o, valid_score};
  std::unique_ptr<tbb::task_arena> arena;
  // A prvalue: passing the static member itself by reference (make_unique forwards) needs a
  // definition TBB does not export, which breaks linking below -O2 (the sanitizer build).
  const int threads = o.threads > 0 ? o.threads : int{tbb::task_arena::automatic};
  if (o.threads != 1) arena = std::make_unique<tbb::task_arena>(threads);

  GeneticResult res;
  std::vector<Individual> pop(n), next(n);
  random_population(pop, ne, o, arena.get(), ev);
  res.evaluations = n;
  int best = best_of(pop);
  if (is_valid(pop[best])) res.first_valid_generation = 0;
  int g = 0;
  for (; g < generations; ++g) {
    if (o.stop_when_valid && is_valid(pop[best])) break;
    if (o.stop.cancelled()) {
      res.outcome = Outcome::Cancelled;
      break;
    }
    if ((timed && std::chrono::steady_clock::now() >= deadline) || o.stop.out_of_budget(res.evaluations)) {
      res.outcome = Outcome::OutOfBudget;
      break;
    }
    next[0] = pop[best];  // elitism
    for_each_index(n - 1, o.threads, arena.get(), [&](int j) { breed(pop, g, j + 1, ne, o, ev, next[j + 1]); });
    res.evaluations += n - 1;
    std::swap(pop, next);
    best = best_of(pop);
    if (res.first_valid_generation < 0 && is_valid(pop[best])) res.first_valid_generation = g + 1;
    if (progress && (g % 10 == 0 || g + 1 == generations))
      report(progress, "unfold", double(g + 1) / std::max(1, generations),
             "generation " + std::to_string(g + 1) + ", best fitness " + std::to_string(pop[best].fitness));
  }
  res.generations_run = g;
  const Individual& b = pop[best];
  res.genome = b.genome;
  res.net = ev.decode(b.genome);
  res.fitness = b.fitness;
  res.overlaps = b.overlaps;
  res.local_overlaps = b.local;
  res.valid = is_valid(b);
  if (!res.stopped()) res.outcome = res.valid ? Outcome::Found : Outcome::NotFound;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace foldkit
