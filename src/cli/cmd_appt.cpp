// foldkit appt MODEL [--nets 40] [--plans 10] [--seed S] [--params PARAMS.json]
// Average path planning time of arbitrary valid nets vs optimised nets (the paper's Table 2).
// Without --params the targets are learned first with a bounded `learn` run.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/learn/learn_unfolder.hpp"
#include "foldkit/learn/measure_appt.hpp"
#include "model_input.hpp"

namespace foldkit::cli {
namespace {

struct ApptArgs {
  ModelPrepArgs prep;
  std::string model, params, unit = "auto", path = "linear";
  // The measurement's flags bind to ApptOptions (its defaults, and its genetic and plan
  // options'); the bounded learning run without --params has appt's own, smaller settings.
  ApptOptions o;
  int learn_unfolders = 8, learn_iterations = 10;
  std::string motion_check = "certified";
  double learn_time = 120;
  bool json = false;
};

nlohmann::json row_json(const ApptRow& r) {
  return {{"kind", r.kind},
          {"nets", r.nets},
          {"unfold_failures", r.unfold_failures},
          {"plans", r.plans},
          {"timeouts", r.timeouts},
          {"straight_line", r.straight_line},
          {"appt_s", r.appt_s},
          {"mean_foldability", r.mean_foldability},
          {"unfold_seconds", r.unfold_seconds}};
}

// The command's flags, bound to the fields of `a`.
void add_appt_options(CLI::App* cmd, ApptArgs& a) {
  cmd->add_option("MODEL", a.model, "Model file")->required();
  cmd->add_option("--nets", a.o.nets, "Nets per kind")->capture_default_str();
  cmd->add_option("--plans", a.o.plans, "Plans per net")->capture_default_str();
  cmd->add_option("--seed", a.o.seed, "Seed")->capture_default_str();
  cmd->add_option("--params", a.params, "Learned fitness parameters for the optimised nets (learn --params-out)");
  cmd->add_option("--path", a.path, "Path the learning optimises when --params is not given")
      ->check(CLI::IsMember({"linear", "uniform"}))
      ->capture_default_str();
  cmd->add_option("--learn-unfolders", a.learn_unfolders, "Without --params: unfolders per learning iteration")
      ->capture_default_str();
  cmd->add_option("--learn-iterations", a.learn_iterations, "Without --params: learning iterations")
      ->capture_default_str();
  cmd->add_option("--learn-time-limit", a.learn_time, "Without --params: learning time limit (s)")
      ->capture_default_str();
  cmd->add_option("--population", a.o.genetic.population, "Genetic unfolder population")->capture_default_str();
  cmd->add_option("--generations", a.o.genetic.generations,
                  "Genetic unfolder generations (-1: 200 under 50 faces, else 300)")
      ->capture_default_str();
  cmd->add_option("--plan-time-limit", a.o.plan.stop.seconds, "Time limit per plan (s); timeouts count at the limit")
      ->capture_default_str();
  cmd->add_option("--motion-check", a.motion_check,
                  "Planner motion validator: certified (every segment proven free) or sampled")
      ->check(CLI::IsMember({"certified", "sampled"}))
      ->capture_default_str();
  cmd->add_option("--resolution", a.o.plan.resolution_rad, "Sampled motion check: step (rad)")->capture_default_str();
  cmd->add_option("--jobs", a.o.genetic.threads, "Threads of the genetic unfolders (0: all cores); planning is serial")
      ->capture_default_str();
  cmd->add_option("--unit", a.unit,
                  "What one model unit is: auto (m for glTF/GLB, mm for the other formats), mm, cm, m, in")
      ->capture_default_str();
  cmd->add_flag("--json", a.json, "Print the result as JSON");
  add_model_prep_options(cmd, a.prep);
}

// Without --params: the optimised nets' targets from a bounded learning run on the model, with
// appt's own settings. Returns where the targets came from, for the report.
std::string learn_targets(const TriangleMesh& mesh, const ApptArgs& a, ApptOptions& o, CommandContext& ctx) {
  LearnOptions lo;
  lo.path = fold_path_from_string(a.path);
  lo.unfolders = a.learn_unfolders;
  lo.iterations = a.learn_iterations;
  lo.stop.seconds = a.learn_time;
  lo.genetic = o.genetic;
  lo.seed = a.o.seed;
  lo.stop.cancel = ctx.cancel;
  lo.threads = a.o.genetic.threads;
  const LearnResult lr = learn_unfolder(mesh, lo, stderr_progress(ctx));
  o.optimised = lr.full.best_params;
  return std::string("learned here (") + to_string(lr.full.status) + ", " + std::to_string(lr.full.history.size()) +
         " iterations, " + std::to_string(lr.seconds) + " s)";
}

nlohmann::json appt_json(const TriangleMesh& mesh, const ApptArgs& a, const ApptOptions& o, const ApptResult& r,
                         const std::string& params_source) {
  nlohmann::json target = nlohmann::json::array();
  for (double t : o.optimised.target) target.push_back(t);
  return {{"model", a.model},
          {"faces", mesh.num_faces()},
          {"dof", r.dof},
          {"seed", a.o.seed},
          {"nets", a.o.nets},
          {"plans", a.o.plans},
          {"plan_time_limit_s", a.o.plan.stop.seconds},
          {"motion_check", a.motion_check},
          {"params", params_source},
          {"target", target},
          {"arbitrary", row_json(r.arbitrary)},
          {"optimised", row_json(r.optimised)},
          {"speedup", r.speedup}};
}

// The result as text: the paper's table row and the counts behind it.
void print_appt_table(const TriangleMesh& mesh, const ApptArgs& a, const ApptResult& r,
                      const std::string& params_source) {
  std::printf(
      "APPT of %s (%d faces), %d nets x %d plans, planner RRTConnect (%s motion check), limit %.1f s per plan\n",
      mesh.name.c_str(), mesh.num_faces(), a.o.nets, a.o.plans, a.motion_check.c_str(), a.o.plan.stop.seconds);
  std::printf("| model | DoF | arbitrary APPT (s) | optimised APPT (s) | speed-up |\n|---|---|---|---|---|\n");
  std::printf("| %s | %d | %.4f | %.4f | %.1fx |\n", mesh.name.c_str(), r.dof, r.arbitrary.appt_s, r.optimised.appt_s,
              r.speedup);
  for (const ApptRow* row : {&r.arbitrary, &r.optimised})
    std::printf("  %-9s: %d nets (%d unfolder failures), %d plans, %d straight-line, %d timeouts, mean f* %.3f\n",
                row->kind.c_str(), row->nets, row->unfold_failures, row->plans, row->straight_line, row->timeouts,
                row->mean_foldability);
  std::printf("  optimised targets from %s\n", params_source.c_str());
}

void run_appt(const ApptArgs& a, CommandContext& ctx) {
  TriangleMesh mesh = load_closed_model(a.model, a.unit, a.prep);
  ApptOptions o = a.o;
  o.plan.motion_check = motion_check_from_string(a.motion_check);
  o.stop.cancel = ctx.cancel;
  std::string params_source = a.params;
  if (!a.params.empty()) {
    o.optimised = params_from_json(read_file(a.params), a.params);
  } else {
    params_source = learn_targets(mesh, a, o, ctx);
  }
  const ApptResult r = measure_appt(mesh, o, stderr_progress(ctx));
  if (a.json) {
    std::cout << appt_json(mesh, a, o, r, params_source).dump(2) << "\n";
  } else {
    print_appt_table(mesh, a, r, params_source);
  }
  if (r.outcome == Outcome::Cancelled) ctx.exit_code = kInterrupted;
}

CommandRegistrar reg(48, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<ApptArgs>();
  auto* cmd =
      app.add_subcommand("appt", "Average path planning time: arbitrary vs optimised nets (the paper's Table 2)");
  add_appt_options(cmd, *a);
  cmd->callback([a, &ctx]() { run_appt(*a, ctx); });
});

}  // namespace
}  // namespace foldkit::cli
