// foldkit plan NET.json [-o OUT.json] [--time-limit SEC] [--motion-check certified|sampled]
//   [--resolution RAD] [--seed S]
// Continuous folding with OMPL (RRTConnect over hinge angles): writes the keyframes into the
// net file's extras ("plan": {"hinge_faces": [...], "keyframes": [[...], ...], ...}) — in place
// unless -o is given. Exit 0 when a path was found, 3 when not.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "foldkit/learn/plan_folding.hpp"
#include "foldkit/net/net_file.hpp"

namespace foldkit::cli {
namespace {

struct PlanArgs {
  std::string net, out;
  PlanOptions o;
  std::string motion_check = "certified";
};

CommandRegistrar reg(47, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<PlanArgs>();
  auto* cmd = app.add_subcommand(
      "plan", "Plan a collision-free folding motion (OMPL RRTConnect) and the foldability f* = T_check/T_plan");
  cmd->add_option("NET", a->net, "Net file (JSON)")->required();
  cmd->add_option("-o,--output", a->out, "Net file to write (default: update NET in place)");
  cmd->add_option("--time-limit", a->o.stop.seconds, "Planner time limit (s)")->capture_default_str();
  cmd->add_option("--motion-check", a->motion_check,
                  "Motion validator: certified (every segment proven free) or sampled")
      ->check(CLI::IsMember({"certified", "sampled"}))
      ->capture_default_str();
  cmd->add_option("--resolution", a->o.resolution_rad, "Sampled motion check: step (rad, L2 over hinge angles)")
      ->capture_default_str();
  cmd->add_option("--seed", a->o.seed, "OMPL random seed")->capture_default_str();
  cmd->add_flag("!--no-straight-line", a->o.try_straight_line, "Do not try the straight (linear) path first");
  cmd->callback([a, &ctx]() {
    Net net = read_net_file(a->net);
    PlanOptions o = a->o;
    o.motion_check = motion_check_from_string(a->motion_check);
    o.stop.cancel = ctx.cancel;
    const PlanResult r = plan_folding(net, o);
    nlohmann::json extras = nlohmann::json::parse(net.extras_json.empty() ? "{}" : net.extras_json);
    extras["plan"] = {{"status", to_string(r.status)},
                      {"planner", "RRTConnect"},
                      {"seed", o.seed},
                      {"validation", a->motion_check},
                      {"plan_seconds", r.plan_seconds},
                      {"check_seconds", r.check_seconds},
                      {"foldability", r.foldability},
                      {"validity_checks", r.validity_checks},
                      {"segments_checked", r.segments_checked},
                      {"segments_unknown", r.segments_unknown},
                      {"hinge_faces", r.hinge_faces},
                      {"keyframes", r.keyframes}};
    if (o.motion_check == PlanOptions::MotionCheck::Sampled) extras["plan"]["resolution_rad"] = o.resolution_rad;
    if (!r.note.empty()) extras["plan"]["note"] = r.note;
    net.extras_json = extras.dump();
    const std::string out = a->out.empty() ? a->net : a->out;
    write_net_file(out, net);
    std::printf("%s: %s, %zu keyframes, T_plan %.4f s, T_check %.4f s, f* = %.4f%s%s\n", out.c_str(),
                to_string(r.status), r.keyframes.size(), r.plan_seconds, r.check_seconds, r.foldability,
                r.note.empty() ? "" : " — ", r.note.c_str());
    if (!r.solved()) ctx.exit_code = kCollides;
  });
});

}  // namespace
}  // namespace foldkit::cli
