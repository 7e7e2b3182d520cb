// foldkit check NET.json [--path linear|uniform|both] [--json]
// Certified verdicts for the folding paths; exit 0 when the asked paths are free, 3 when not.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "foldkit/fold/certify_path.hpp"
#include "foldkit/net/net_file.hpp"

namespace foldkit::cli {
namespace {

struct CheckArgs {
  std::string net, path = "both";
  bool json = false, all_pairs = false;
  int samples = 0;
  double tolerance = CertifyOptions{}.contact_tolerance_relative;
  double shrink = CertifyOptions{}.face_shrink_relative;
};

CommandRegistrar reg(40, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<CheckArgs>();
  auto* cmd = app.add_subcommand("check", "Certify that a net folds without collisions (linear / uniform path)");
  cmd->add_option("NET", a->net, "Net file (JSON)")->required();
  cmd->add_option("--path", a->path, "linear, uniform or both")
      ->check(CLI::IsMember({"linear", "uniform", "both"}))
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Print the verdicts as JSON");
  cmd->add_flag("--all-pairs", a->all_pairs, "Keep going after the first collision and count colliding pairs");
  cmd->add_option("--samples", a->samples, "Also run a sampled check with this many samples (not a proof)");
  cmd->add_option("--tolerance", a->tolerance, "Contact tolerance, fraction of the bounding-box diagonal")
      ->capture_default_str();
  cmd->add_option("--shrink", a->shrink, "Face shrink for faces meeting at t=1, fraction of the diagonal")
      ->capture_default_str();
  cmd->callback([a, &ctx]() {
    const Net net = read_net_file(a->net);
    CertifyOptions o;
    o.contact_tolerance_relative = a->tolerance;
    o.face_shrink_relative = a->shrink;
    o.stop_at_first_collision = !a->all_pairs;
    o.stop.cancel = ctx.cancel;
    std::vector<FoldPath> paths;
    if (a->path != "uniform") paths.push_back(FoldPath::Linear);
    if (a->path != "linear") paths.push_back(FoldPath::Uniform);
    nlohmann::json out = {{"net", a->net}, {"faces", net.num_faces()}, {"verdicts", nlohmann::json::object()}};
    bool all_free = true;
    for (FoldPath p : paths) {
      const CertifyResult r = certify_path(net, p, o);
      const PathVerdict& v = r.verdict;
      all_free = all_free && v.status == PathVerdict::Status::Free;
      nlohmann::json j = {{"status", to_string(v.status)},
                          {"seconds", v.seconds},
                          {"intervals", v.intervals},
                          {"pair_tests", r.pair_tests},
                          {"colliding_pairs", v.colliding_pairs}};
      if (v.status != PathVerdict::Status::Free && v.face_a >= 0)
        j["first_collision"] = {{"faces", {v.face_a, v.face_b}}, {"time", v.time}};
      if (!v.note.empty()) j["note"] = v.note;
      if (a->samples > 0) {
        const CertifyResult s = sample_path(net, p, a->samples, o);
        j["sampled"] = {
            {"samples", a->samples}, {"status", to_string(s.verdict.status)}, {"seconds", s.verdict.seconds}};
      }
      out["verdicts"][to_string(p)] = j;
      if (!a->json) {
        std::printf("%s path: %s", to_string(p), to_string(v.status));
        if (v.status == PathVerdict::Status::Collides)
          std::printf(" — faces %d and %d at t = %.4f%s", v.face_a, v.face_b, v.time,
                      v.time == 0 ? " (flat layout overlaps)" : "");
        if (v.status == PathVerdict::Status::Unknown) std::printf(" — %s", v.note.c_str());
        std::printf("  [%.2f ms, %lld intervals, %lld pair tests", v.seconds * 1e3, static_cast<long long>(v.intervals),
                    static_cast<long long>(r.pair_tests));
        if (a->all_pairs) std::printf(", %d colliding pairs", v.colliding_pairs);
        std::printf("]\n");
        if (a->samples > 0)
          std::printf("  sampled x%d: %s [%.2f ms]\n", a->samples,
                      out["verdicts"][to_string(p)]["sampled"]["status"].get<std::string>().c_str(),
                      out["verdicts"][to_string(p)]["sampled"]["seconds"].get<double>() * 1e3);
      }
    }
    if (a->json) std::cout << out.dump(2) << "\n";
    if (!all_free) ctx.exit_code = kCollides;
  });
});

}  // namespace
}  // namespace foldkit::cli
