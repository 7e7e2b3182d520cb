// foldkit learn MODEL [--path linear|uniform] [--unfolders K] [--iterations I] [--population P]
//   [--generations G] [--seed S] [--time-limit SEC] [--jobs J] [--init PARAMS.json]
//   [--transfer-from-faces N] -o NET.json [--params-out PARAMS.json]
// The paper's learning loop: CMA-ES over the hypothesis fitness of the enhanced genetic
// unfolder, scored by the certified path check. Exit 0 with a foldable net, 3 otherwise.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/learn/learn_unfolder.hpp"
#include "foldkit/learn/net_features.hpp"
#include "foldkit/net/net_file.hpp"
#include "model_input.hpp"

namespace foldkit::cli {
namespace {

struct LearnArgs {
  ModelPrepArgs prep;
  std::string model, out, params_out, init, path = to_string(LearnOptions{}.path), unit = "auto";
  LearnOptions o;  // the flags bind to its fields: their defaults are the library's
};

nlohmann::json stage_json(const LearnStage& s) {
  nlohmann::json h = nlohmann::json::array();
  for (const auto& r : s.history)
    h.push_back({{"iteration", r.iteration},
                 {"best_score", r.best_score},
                 {"mean_score", r.mean_score},
                 {"valid_nets", r.valid_nets},
                 {"foldable_nets", r.foldable_nets},
                 {"seconds", r.seconds},
                 {"sigma", r.sigma}});
  nlohmann::json bp = nlohmann::json::array(), mp = nlohmann::json::array();
  for (int k = 0; k < kNumFitnessFeatures; ++k)
    bp.push_back(s.best_params.target[k]), mp.push_back(s.mean_params.target[k]);
  return {{"mesh", s.mesh_label},
          {"faces", s.faces},
          {"status", to_string(s.status)},
          {"best_score", s.best_score},
          {"best_iteration", s.best_iteration},
          {"best_unfolder", s.best_unfolder},
          {"best_unfolder_seed", s.best_seed},
          {"best_target", bp},
          {"mean_target", mp},
          {"evaluator_calls", s.evaluator_calls},
          {"evaluator_seconds", s.evaluator_seconds},
          {"seconds", s.seconds},
          {"history", h}};
}

// The command's flags, bound to the fields of `a`.
void add_learn_options(CLI::App* cmd, LearnArgs& a) {
  cmd->add_option("MODEL", a.model, "Model file (OBJ, OFF, PLY, STL, glTF, GLB)")->required();
  cmd->add_option("-o,--output", a.out, "Net file to write (the best net found)")->required();
  cmd->add_option("--params-out", a.params_out, "Write the learned fitness parameters (JSON)");
  cmd->add_option("--init", a.init, "Start from these parameters (a --params-out file)");
  cmd->add_option("--path", a.path, "Folding path the evaluator checks: linear or uniform")
      ->check(CLI::IsMember({"linear", "uniform"}))
      ->capture_default_str();
  cmd->add_option("--unfolders", a.o.unfolders, "Enhanced unfolders per iteration (CMA-ES population)")
      ->capture_default_str();
  cmd->add_option("--iterations", a.o.iterations, "CMA-ES iterations per stage")->capture_default_str();
  cmd->add_option("--population", a.o.genetic.population, "Genetic unfolder population")->capture_default_str();
  cmd->add_option("--generations", a.o.genetic.generations,
                  "Genetic unfolder generations (-1: 200 under 50 faces, else 300)")
      ->capture_default_str();
  cmd->add_option("--seed", a.o.seed, "Seed of every random choice")->capture_default_str();
  cmd->add_option("--time-limit", a.o.stop.seconds, "Stop after this many seconds (0: no limit)")
      ->capture_default_str();
  cmd->add_option("--jobs", a.o.threads, "Unfolders run in parallel (0: all cores)")->capture_default_str();
  cmd->add_option("--transfer-from-faces", a.o.transfer_from_faces,
                  "Learn on the model simplified to N faces first (transfer learning)");
  cmd->add_option("--sigma", a.o.initial_sigma, "Initial CMA-ES step size")->capture_default_str();
  cmd->add_option("--unit", a.unit,
                  "What one model unit is: auto (m for glTF/GLB, mm for the other formats), mm, cm, m, in")
      ->capture_default_str();
  add_model_prep_options(cmd, a.prep);
}

// The best net, labelled with where it came from, its fitness features in its quality record.
Net learned_net(const LearnArgs& a, const LearnResult& r) {
  Net net = r.full.best_net;
  net.source = a.model;
  net.generator =
      "learn --path " + a.path +
      (a.o.transfer_from_faces > 0 ? " --transfer-from-faces " + std::to_string(a.o.transfer_from_faces) : "");
  net.seed = a.o.seed;
  const MeshTopology topo = build_topology(net.mesh, a.model);
  const NetFeatures f = compute_net_features(net, topo);
  for (int k = 0; k < kNumFitnessFeatures; ++k) net.quality[fitness_feature_name(k)] = f.fitness[k];
  net.quality["cut_length_mm"] = f.cut_length_mm;
  net.quality["learn_seconds"] = r.seconds;
  return net;
}

// The run's settings and stages, for the net file's extras and the --params-out file.
nlohmann::json learn_json(const LearnArgs& a, const LearnResult& r) {
  nlohmann::json learn = {{"seed", a.o.seed},
                          {"path", a.path},
                          {"unfolders", a.o.unfolders},
                          {"iterations", a.o.iterations},
                          {"population", a.o.genetic.population},
                          {"generations", a.o.genetic.generations},
                          {"seconds", r.seconds},
                          {"full", stage_json(r.full)}};
  if (r.transfer) learn["transfer"] = stage_json(*r.transfer);
  return learn;
}

void print_learn_summary(const LearnArgs& a, const LearnResult& r, const PathVerdict& v) {
  const LearnStage& s = r.full;
  if (r.transfer)
    std::printf("transfer stage (%d faces): %s, best score %.3f after %zu iterations, %.1f s\n", r.transfer->faces,
                to_string(r.transfer->status), r.transfer->best_score, r.transfer->history.size(), r.transfer->seconds);
  std::printf(
      "%s: %s path %s, score %.3f, %d colliding pairs; %s after %zu iterations (%lld evaluator calls), %.1f s\n",
      a.out.c_str(), a.path.c_str(), to_string(v.status), s.best_score, v.colliding_pairs, to_string(s.status),
      s.history.size(), static_cast<long long>(s.evaluator_calls), r.seconds);
}

void run_learn(const LearnArgs& a, CommandContext& ctx) {
  TriangleMesh mesh = load_closed_model(a.model, a.unit, a.prep);
  LearnOptions o = a.o;
  o.path = fold_path_from_string(a.path);
  o.stop.cancel = ctx.cancel;
  if (!a.init.empty()) o.init = params_from_json(read_file(a.init), a.init);
  const LearnResult r = learn_unfolder(mesh, o, stderr_progress(ctx));
  const LearnStage& s = r.full;
  if (s.best_score < 0) {  // a normal outcome of a too-small budget, not an input error
    std::fprintf(stderr, "%s: no net was produced within the budget (time limit too short?)\n", a.model.c_str());
    ctx.exit_code = kCollides;
    return;
  }
  Net net = learned_net(a, r);
  const nlohmann::json learn = learn_json(a, r);
  nlohmann::json extras = nlohmann::json::parse(net.extras_json.empty() ? "{}" : net.extras_json);
  extras["learn"] = learn;
  net.extras_json = extras.dump();
  write_net_file(a.out, net);
  if (!a.params_out.empty()) {
    nlohmann::json meta = {{"model", a.model}, {"faces", mesh.num_faces()}, {"learn", learn}};
    write_file_atomic(a.params_out, params_to_json(s.best_params, meta.dump()));
  }
  const PathVerdict& v = net.verdicts.at(a.path);
  print_learn_summary(a, r, v);
  if (v.status != PathVerdict::Status::Free) ctx.exit_code = kCollides;
  if (ctx.cancel && ctx.cancel->requested()) ctx.exit_code = kInterrupted;
}

CommandRegistrar reg(46, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<LearnArgs>();
  auto* cmd = app.add_subcommand(
      "learn", "Learn a hypothesis fitness with CMA-ES until a net folds linearly/uniformly (Hao, Kim & Lien 2018)");
  add_learn_options(cmd, *a);
  cmd->callback([a, &ctx]() { run_learn(*a, ctx); });
});

}  // namespace
}  // namespace foldkit::cli
