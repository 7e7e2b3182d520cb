// foldkit simulate NET.json [--control uniform|linear] [--thickness MM] [--density G_PER_CM3]
//                  [--steps N] [--solver exact|iterative] ... -o OUT
// Folds the net as Bullet multibodies (one per piece) on motor-driven revolute joints and writes OUT.svg / OUT.png
// (hinge angles over the steps), OUT.gltf (the motion) and OUT.json (summary). Exit 0 when the
// net reached its folded state with no contact, 3 otherwise.
#include <cstdio>

#include "command_registry.hpp"
#include "length_option.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/simulate/plot_hinge_angles.hpp"
#include "foldkit/simulate/simulate_net.hpp"
#include "foldkit/simulate/simulation_gltf.hpp"
#include "foldkit/simulate/simulation_summary.hpp"

namespace foldkit::cli {
namespace {

struct SimulateArgs {
  std::string net, out, control = "uniform", solver = "exact";
  SimulateOptions o;
};

// OUT may be given with one of the output extensions; the base name is what is left.
std::string output_base(std::string out) {
  for (const char* ext : {".json", ".svg", ".png", ".gltf"}) {
    const std::string e = ext;
    if (out.size() > e.size() && out.compare(out.size() - e.size(), e.size(), e) == 0)
      return out.substr(0, out.size() - e.size());
  }
  return out;
}

CommandRegistrar reg(80, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<SimulateArgs>();
  auto* cmd =
      app.add_subcommand("simulate", "Simulate folding a net with rigid bodies and motor-driven hinges (Bullet)");
  cmd->add_option("NET", a->net, "Net file (JSON)")->required();
  cmd->add_option("-o,--output", a->out, "Output base: writes OUT.svg, OUT.png, OUT.gltf, OUT.json")->required();
  cmd->add_option("--control", a->control, "uniform (same speed, stop at target) or linear (all finish together)")
      ->check(CLI::IsMember({"uniform", "linear"}))
      ->capture_default_str();
  add_length_option(cmd, "--thickness", a->o.thickness_mm, "Paper thickness")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--density", a->o.density_g_per_cm3, "Paper density (g/cm^3)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--steps", a->o.steps, "Simulation steps")->check(CLI::Range(1, 10'000'000))->capture_default_str();
  cmd->add_option("--tolerance", a->o.angle_tolerance_deg, "Angle tolerance for 'reached' (degrees)")
      ->capture_default_str();
  cmd->add_option("--substeps", a->o.substeps, "Bullet steps per simulation step")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--solver", a->solver, "exact (Dantzig LCP over all joint rows) or iterative (sequential impulse)")
      ->check(CLI::IsMember({"exact", "iterative"}))
      ->capture_default_str();
  cmd->add_option("--limit-slack", a->o.limit_slack_deg, "Joint limits this many degrees outside [0, target]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--iterations", a->o.solver_iterations, "Iterative solver: iterations per Bullet step")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--motor-strength", a->o.motor_strength,
                  "Largest motor impulse per Bullet step, x (subtree inertia about the hinge) x (fastest speed)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_length_option(cmd, "--contact-depth", a->o.contact_depth_mm,
                    "Overlap that counts as contact (default: thickness/2)");
  add_length_option(
      cmd, "--ignore-radius", a->o.ignore_radius_mm,
      "Radius round shared vertices/edges where contact is ignored (default: max(5 thickness, 1% diagonal))");
  cmd->add_flag("--gravity", a->o.gravity, "Turn on gravity (-z)");
  cmd->add_flag("!--no-smooth", a->o.smooth_start_stop, "Constant hinge speed from the first step (no easing)");
  cmd->callback([a, &ctx]() {
    const Net net = read_net_file(a->net);
    SimulateOptions o = a->o;
    o.control = fold_path_from_string(a->control);
    o.solver = sim_solver_from_string(a->solver);
    o.stop.cancel = ctx.cancel;
    o.progress = stderr_progress(ctx);
    const SimulationResult r = simulate_net(net, o);
    const std::string base = output_base(a->out);
    HingePlotOptions po;
    po.title = (net.mesh.name.empty() ? a->net : net.mesh.name) + ": " + a->control + " control, " +
               std::to_string(r.hinge_face.size()) + " hinges";
    plot_hinge_angles(r, base + ".svg", base + ".png", po);
    write_simulation_gltf(base + ".gltf", net, r);
    write_file_atomic(base + ".json", simulation_summary_json(a->net, net, o, r));
    std::printf("%s: %s, max angle error %.3f deg, ", a->net.c_str(),
                r.reached_folded ? "reached folded state" : "did not reach folded state", r.max_angle_error_deg);
    if (r.first_contact)
      std::printf("first contact faces %d-%d at step %d (%zu pairs)\n", r.first_contact->face_a,
                  r.first_contact->face_b, r.first_contact->step, r.contacts.size());
    else std::printf("no contact\n");
    std::printf("wrote %s.{svg,png,gltf,json}\n", base.c_str());
    if (r.status == Outcome::Cancelled) ctx.exit_code = kInterrupted;
    else if (!r.reached_folded || r.first_contact) ctx.exit_code = kCollides;
  });
});

}  // namespace
}  // namespace foldkit::cli
